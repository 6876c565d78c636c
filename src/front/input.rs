//! What the front starts from: points, loops of point ids (region on the
//! left), and the segment pieces the mesh must contain as edges.

use glam::DVec2;

use super::arrange::{walk, Arrangement};
use super::pslg::{CleanSegment, Cleaned};
use crate::geom;

/// Each point's boundary marker as Triangle assigns it: its own when
/// nonzero, else that of the first segment ending there (in input order)
/// whose marker is nonzero, else 0 (the output gives boundary vertices 1).
/// Three segments marked 2, 3 and 8 meeting at a vertex give it 2, as
/// Triangle does, whichever of them the front's loops reach first.
fn end_markers(c: &Cleaned) -> Vec<i64> {
    let mut marker = c.marker.clone();
    let mut order: Vec<&CleanSegment> = c.segments.iter().collect();
    // Stable: the pieces of one input segment keep their order.
    order.sort_by_key(|s| s.input);
    for s in order {
        for u in [s.a, s.b] {
            if marker[u] == 0 {
                marker[u] = s.marker;
            }
        }
    }
    marker
}

/// One discretized piece of an input segment.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Piece {
    pub a: u32,
    pub b: u32,
    pub marker: i64,
}

#[derive(Clone, Debug, Default)]
pub(crate) struct FrontInput {
    pub points: Vec<DVec2>,
    /// Boundary marker per point (segment points take their segment's).
    pub marker: Vec<i64>,
    pub loops: Vec<Vec<u32>>,
    /// Region (index + 1, 0: none) on the left of each loop.
    pub loop_region: Vec<u32>,
    pub pieces: Vec<Piece>,
    /// Points on no loop (interior points), which become mesh vertices.
    pub interior: Vec<u32>,
    /// χ of the domain: V − E of the front's graph plus one per outer loop,
    /// minus one per inner loop (each meshed face is a disk with holes).
    pub chi: i64,
}

impl FrontInput {
    /// The smallest angle the input forces on the mesh, in degrees: its
    /// smallest corner (measured inside the meshed face, a slit's tip
    /// excepted) when that is below `target`, else a third of `target`
    /// (the mesher's lowest ordinary level). Points inside segments are
    /// straight, so this is the smallest angle of the input graph.
    pub(crate) fn floor_degrees(&self, target: f64) -> f64 {
        let mut smallest = f64::INFINITY;
        for l in &self.loops {
            let n = l.len();
            for i in 0..n {
                let p = |k: usize| self.points[l[k % n] as usize];
                let (u, v, w) = (p(i + n - 1), p(i), p(i + 1));
                // Anticlockwise from v→w to v→u: the inside, on the loop's left.
                let corner = geom::sweep_angle(v, w, u).to_degrees();
                if corner > 0.0 {
                    smallest = smallest.min(corner);
                }
            }
        }
        if smallest < target {
            smallest
        } else {
            target / 3.0
        }
    }

    /// Closed loops numbered one after another (the outer-plus-holes domain).
    pub(crate) fn from_loops(boundary: &[Vec<DVec2>], chi: i64) -> FrontInput {
        let mut f = FrontInput {
            chi,
            ..FrontInput::default()
        };
        for l in boundary {
            let first = f.points.len() as u32;
            f.points.extend_from_slice(l);
            let ids: Vec<u32> = (first..first + l.len() as u32).collect();
            for i in 0..ids.len() {
                f.pieces.push(Piece {
                    a: ids[i],
                    b: ids[(i + 1) % ids.len()],
                    marker: 0,
                });
            }
            f.loops.push(ids);
            f.loop_region.push(0);
        }
        f.marker = vec![0; f.points.len()];
        f
    }

    /// The front of the meshed faces of `arr`, every kept segment split at
    /// the points `split(segment)` gives (from a to b, ends excluded).
    /// Points are numbered in the order the loops first reach them.
    pub(crate) fn from_arrangement(
        c: &Cleaned,
        arr: &Arrangement,
        split: &dyn Fn(usize) -> Vec<DVec2>,
    ) -> FrontInput {
        let mut f = FrontInput::default();
        let ends = end_markers(c);
        let mut id_of = vec![u32::MAX; c.points.len()];
        // Interior point ids of each segment, from a to b; None: not kept.
        let mut inner: Vec<Option<Vec<u32>>> = vec![None; c.segments.len()];
        let point = |f: &mut FrontInput, p: DVec2, marker: i64| {
            f.points.push(p);
            f.marker.push(marker);
            f.points.len() as u32 - 1
        };
        for (k, &start) in arr.cycles.iter().enumerate() {
            if !arr.meshed(k) {
                continue;
            }
            let mut ids = Vec::new();
            for d in walk(&arr.next, start) {
                let (u, _) = Arrangement::dart_ends(c, d);
                let s = c.segments[d / 2];
                if id_of[u] == u32::MAX {
                    id_of[u] = point(&mut f, c.points[u], ends[u]);
                }
                ids.push(id_of[u]);
                if inner[d / 2].is_none() {
                    let mids: Vec<u32> = split(d / 2)
                        .into_iter()
                        .map(|p| point(&mut f, p, s.marker))
                        .collect();
                    inner[d / 2] = Some(mids);
                }
                let mids = inner[d / 2].as_deref().unwrap_or(&[]);
                if d.is_multiple_of(2) {
                    ids.extend_from_slice(mids);
                } else {
                    ids.extend(mids.iter().rev());
                }
            }
            f.chi += if arr.face[k] == k { 1 } else { -1 };
            f.loops.push(ids);
            f.loop_region.push(arr.region_of(k));
        }
        // Heads of kept segments not yet numbered (each is some loop's).
        for (k, mids) in inner.iter().enumerate() {
            let Some(mids) = mids else { continue };
            let s = c.segments[k];
            let chain: Vec<u32> = std::iter::once(id_of[s.a])
                .chain(mids.iter().copied())
                .chain([id_of[s.b]])
                .collect();
            for w in chain.windows(2) {
                f.pieces.push(Piece {
                    a: w[0],
                    b: w[1],
                    marker: s.marker,
                });
            }
        }
        f.chi += f.points.len() as i64 - f.pieces.len() as i64;
        f
    }

    /// Adds interior points; each is a vertex and an inner boundary of its
    /// own, so χ is unchanged (+1 vertex, −1 boundary).
    pub(crate) fn add_interior(&mut self, points: &[(DVec2, i64)]) {
        for &(p, marker) in points {
            self.interior.push(self.points.len() as u32);
            self.points.push(p);
            self.marker.push(marker);
        }
    }
}
