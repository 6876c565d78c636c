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

/// How far from a small corner its angle stays the floor, in lengths of
/// its longer side piece over sin(angle): the stretch of the wedge
/// narrower than four pieces, where closing it across makes angles near
/// the corner's (the quality tests find none below 30° beyond three).
const FLOOR_REACH: f64 = 4.0;

/// An input corner below the far floor (see [`Floors`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct SmallCorner {
    pub p: DVec2,
    pub degrees: f64,
    /// The floor is `degrees` within this distance of `p`.
    pub reach: f64,
}

/// The smallest angle the front may make, by place: `far` except within
/// a small corner's reach, where it is that corner's angle (the least of
/// them where reaches overlap). A 4° wedge then lowers nothing far from
/// it: with one floor for the whole domain it did.
#[derive(Clone, Debug)]
pub(crate) struct Floors {
    pub far: f64,
    /// Sorted by x (then y), for [`Floors::at`].
    pub corners: Vec<SmallCorner>,
    pub max_reach: f64,
}

impl Floors {
    /// The floor for a front edge with midpoint `mid` and half-length `half`.
    pub(crate) fn at(&self, mid: DVec2, half: f64) -> f64 {
        let lo = mid.x - half - self.max_reach;
        let first = self.corners.partition_point(|c| c.p.x < lo);
        self.corners[first..]
            .iter()
            .take_while(|c| c.p.x <= mid.x + half + self.max_reach)
            .filter(|c| c.p.distance(mid) - half <= c.reach)
            .fold(self.far, |f, c| f.min(c.degrees))
    }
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
    /// The floors the front holds its triangles to (see [`Floors`]). The
    /// far floor is the input's smallest corner (measured inside the meshed
    /// face, a slit's tip excepted) when that is below `target`, but no
    /// lower than a third of it (the mesher's lowest ordinary level); else
    /// a third of `target`. Points inside segments are straight, so these
    /// are the input graph's corners.
    pub(crate) fn floors(&self, target: f64) -> Floors {
        let mut all = Vec::new();
        for l in &self.loops {
            let n = l.len();
            for i in 0..n {
                let p = |k: usize| self.points[l[k % n] as usize];
                let (u, v, w) = (p(i + n - 1), p(i), p(i + 1));
                // Anticlockwise from v→w to v→u: the inside, on the loop's left.
                let corner = geom::sweep_angle(v, w, u).to_degrees();
                if corner > 0.0 {
                    all.push((v, corner, v.distance(u).max(v.distance(w))));
                }
            }
        }
        let smallest = all.iter().map(|c| c.1).fold(f64::INFINITY, f64::min);
        let far = if smallest < target {
            smallest.max(target / 3.0)
        } else {
            target / 3.0
        };
        let mut corners: Vec<SmallCorner> = all
            .into_iter()
            .filter(|c| c.1 < far)
            .map(|(p, degrees, piece)| SmallCorner {
                p,
                degrees,
                reach: FLOOR_REACH * piece / degrees.to_radians().sin(),
            })
            .collect();
        corners.sort_by(|a, b| a.p.x.total_cmp(&b.p.x).then(a.p.y.total_cmp(&b.p.y)));
        let max_reach = corners.iter().map(|c| c.reach).fold(0.0, f64::max);
        Floors {
            far,
            corners,
            max_reach,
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed polygon through `corners`, each side in pieces of at most `piece`.
    fn subdivided(corners: &[DVec2], piece: f64) -> Vec<DVec2> {
        let n = corners.len();
        let mut out = Vec::new();
        for i in 0..n {
            let (a, b) = (corners[i], corners[(i + 1) % n]);
            let k = (a.distance(b) / piece).ceil().max(1.0) as usize;
            out.extend((0..k).map(|j| a.lerp(b, j as f64 / k as f64)));
        }
        out
    }

    /// A 4° corner (wedge4_far.poly's shape, pieces of 0.05): the floor is
    /// 4° within its reach (4 · 0.05 / sin 4° ≈ 2.87) and a third of the
    /// target beyond; a 15° corner, above that third, is the far floor
    /// itself (no corner lists); a square has neither.
    #[test]
    fn a_small_corner_sets_the_floor_near_it_only() {
        let a = 4f64.to_radians();
        let shape = [
            (0.0, 0.0),
            (3.0, 0.0),
            (3.0, 2.0),
            (1.0, 2.0),
            (a.cos(), a.sin()),
        ];
        let loops = [subdivided(&shape.map(|(x, y)| DVec2::new(x, y)), 0.05)];
        let f = FrontInput::from_loops(&loops, 1).floors(30.0);
        assert_eq!(f.far, 10.0);
        assert_eq!(f.corners.len(), 1, "{f:?}");
        assert!((f.corners[0].degrees - 4.0).abs() < 1e-9);
        assert!((f.corners[0].reach - 0.2 / a.sin()).abs() < 1e-9, "{f:?}");
        assert!((f.at(DVec2::new(0.5, 0.01), 0.025) - 4.0).abs() < 1e-9);
        assert!((f.at(DVec2::new(2.8, 0.05), 0.025) - 4.0).abs() < 1e-9);
        assert_eq!(f.at(DVec2::new(2.95, 1.95), 0.025), 10.0);

        let b = 15f64.to_radians();
        let wedge = [DVec2::ZERO, DVec2::X, DVec2::new(b.cos(), b.sin())];
        let f = FrontInput::from_loops(&[subdivided(&wedge, 0.05)], 1).floors(30.0);
        assert!((f.far - 15.0).abs() < 1e-9 && f.corners.is_empty(), "{f:?}");

        let square = [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y];
        let f = FrontInput::from_loops(&[subdivided(&square, 0.1)], 1).floors(30.0);
        assert!(f.far == 10.0 && f.corners.is_empty(), "{f:?}");
    }
}
