//! The report straight from a triangle list, without building the
//! half-edge mesh: for the large manifold meshes files usually hold.
//!
//! Sides are matched by sorting packed `u64` keys ([`sides`]); components
//! are disjoint sets over the vertex array; a vertex's fans are the sets of
//! its corners joined across the interior edges through it; boundary loops
//! are the cycles of the boundary edges; orientability is a 2-colouring of
//! the faces by disjoint sets with parity, run only when some edge's two
//! faces disagree. Homology is the closed form of each component's class.
//!
//! Anything the closed forms do not cover — a polygon, a repeated corner,
//! an edge on three faces, a pinched vertex, a duplicate face, an index out
//! of range — gives `None`, and the caller takes the general path
//! ([`report`](super::report) on the built mesh), which reports it.

mod sides;
mod union_find;

use sides::{EdgeSides, Side, Sides};
use union_find::{DisjointSets, ParitySets};

use super::census::ComponentCensus;
use super::components::Components;
use super::defects::DefectCounts;
use super::{ReportCounts, TopologyReport};
use crate::FaceList;

/// The report of the triangles `faces` over `n_vertices` vertices, when
/// every component is a surface or a point; `on_edge(lo, hi)` is called once
/// per edge, in (lo, hi) order (for what needs positions, kept outside).
pub fn report_triangles(
    n_vertices: usize,
    faces: &FaceList,
    on_edge: impl FnMut(u32, u32),
) -> Option<TopologyReport> {
    let mut sides = Sides::of(n_vertices, faces)?;
    let mut scan = Scan::run(n_vertices, faces.len(), &mut sides, on_edge)?;
    let isolated_vertices = scan.single_fans(faces.len())?;
    let components = scan.components();
    let census = scan.census(&components, faces);
    // Two triangles on the same three vertices share all their edges: a
    // component of its own with two faces on three vertices.
    if census.iter().any(|c| c.faces == 2 && c.vertices == 3) {
        return None;
    }
    let orientable = match scan.inconsistent {
        0 => vec![true; components.count()],
        _ => orientable_components(&mut sides, &components, faces),
    };
    let counts = ReportCounts {
        vertices: n_vertices,
        edges: scan.edges,
        faces: faces.len(),
        components: components.count(),
        boundary_edges: scan.boundary.len(),
        boundary_loops: census.iter().map(|c| c.boundary_loops as usize).sum(),
        defects: DefectCounts {
            isolated_vertices,
            inconsistently_oriented_edges: scan.inconsistent,
            ..DefectCounts::default()
        },
    };
    super::closed_form_report(counts, &census, orientable)
}

/// What one walk over the sorted sides finds.
struct Scan {
    edges: usize,
    /// Edges per smaller vertex.
    edges_at: Vec<u32>,
    /// Boundary edges as (lo, hi).
    boundary: Vec<(u32, u32)>,
    /// Interior edges whose two faces run the same way along them.
    inconsistent: usize,
    vertex_sets: DisjointSets,
    /// Corners joined across interior edges: a vertex's fans.
    corner_sets: DisjointSets,
    /// Unions of `corner_sets` that merged two fans.
    fan_merges: usize,
    /// Vertices on some edge.
    used: Vec<bool>,
}

impl Scan {
    /// Walks every edge once; `None` at an edge on more than two faces.
    fn run(
        n_vertices: usize,
        n_faces: usize,
        sides: &mut Sides,
        mut on_edge: impl FnMut(u32, u32),
    ) -> Option<Scan> {
        let mut scan = Scan {
            edges: 0,
            edges_at: vec![0; n_vertices],
            boundary: Vec::new(),
            inconsistent: 0,
            vertex_sets: DisjointSets::new(n_vertices),
            corner_sets: DisjointSets::new(3 * n_faces),
            fan_merges: 0,
            used: vec![false; n_vertices],
        };
        // The root of the current bucket's vertex: one find per bucket.
        let (mut bucket, mut root) = (u32::MAX, 0);
        sides.for_each_edge(|lo, hi, sides| {
            on_edge(lo, hi);
            scan.edges += 1;
            scan.edges_at[lo as usize] += 1;
            scan.used[lo as usize] = true;
            scan.used[hi as usize] = true;
            if lo != bucket {
                (bucket, root) = (lo, scan.vertex_sets.find(lo));
            }
            root = scan.vertex_sets.union_root(root, hi);
            match sides {
                EdgeSides::One => scan.boundary.push((lo, hi)),
                EdgeSides::Two(s, t) => scan.join(s, t),
                EdgeSides::More => return None,
            }
            Some(())
        })?;
        Some(scan)
    }

    /// Two faces across an interior edge: their corners at each end are in
    /// one fan.
    fn join(&mut self, s: Side, t: Side) {
        self.inconsistent += usize::from(s.leaves_lo() == t.leaves_lo());
        let ((s_lo, s_hi), (t_lo, t_hi)) = (s.corners(), t.corners());
        let merged = [(s_lo, t_lo), (s_hi, t_hi)].map(|(a, b)| self.corner_sets.union(a, b));
        self.fan_merges += merged.iter().filter(|&&m| m).count();
    }

    /// How many vertices have no corner, or `None` if one has more than
    /// one fan. Each merge joins two fans of one vertex, so the vertices
    /// have 3F − merges fans in all: one per used vertex exactly when
    /// that is the number of used vertices (each has at least one).
    fn single_fans(&self, n_faces: usize) -> Option<usize> {
        let used = self.used.iter().filter(|&&u| u).count();
        (3 * n_faces - self.fan_merges == used).then_some(self.used.len() - used)
    }

    /// Components numbered by their smallest vertex.
    fn components(&mut self) -> Components {
        let n = self.edges_at.len();
        let mut label_of_root = vec![u32::MAX; n];
        let mut count = 0u32;
        let of_vertex = (0..n as u32)
            .map(|v| {
                let root = self.vertex_sets.find(v) as usize;
                if label_of_root[root] == u32::MAX {
                    label_of_root[root] = count;
                    count += 1;
                }
                label_of_root[root]
            })
            .collect();
        Components::from_labels(of_vertex, count as usize)
    }

    /// Cells and boundary loops per component.
    fn census(&self, components: &Components, faces: &FaceList) -> Vec<ComponentCensus> {
        let mut out = vec![ComponentCensus::default(); components.count()];
        if let [only] = out.as_mut_slice() {
            // One component (the usual large mesh): the totals.
            *only = ComponentCensus {
                vertices: self.edges_at.len() as u64,
                edges: self.edges as u64,
                faces: faces.len() as u64,
                boundary_loops: 0,
            };
        } else {
            for (v, &edges) in self.edges_at.iter().enumerate() {
                let c = &mut out[components.of_index(v)];
                c.vertices += 1;
                c.edges += u64::from(edges);
            }
            for t in faces.indices().chunks_exact(3) {
                out[components.of_index(t[0] as usize)].faces += 1;
            }
        }
        for v in boundary_cycles(&self.boundary, self.edges_at.len()) {
            out[components.of_index(v as usize)].boundary_loops += 1;
        }
        out
    }
}

/// One vertex per boundary loop. Every boundary vertex of a surface has
/// two boundary edges, so the loops are the cycles of the boundary graph:
/// the edge that closes each one joins two vertices already connected.
fn boundary_cycles(boundary: &[(u32, u32)], n_vertices: usize) -> Vec<u32> {
    if boundary.is_empty() {
        return Vec::new();
    }
    let mut sets = DisjointSets::new(n_vertices);
    boundary
        .iter()
        .filter(|&&(lo, hi)| !sets.union(lo, hi))
        .map(|&(lo, _)| lo)
        .collect()
}

/// Per component: can its faces be oriented consistently (a second walk
/// over the edges, 2-colouring the faces).
fn orientable_components(
    sides: &mut Sides,
    components: &Components,
    faces: &FaceList,
) -> Vec<bool> {
    let mut orientable = vec![true; components.count()];
    let mut colours = ParitySets::new(faces.len());
    let corners = faces.indices();
    let _ = sides.for_each_edge(|_, _, sides| {
        if let EdgeSides::Two(s, t) = sides {
            if !colours.relate(s.face(), t.face(), s.leaves_lo() == t.leaves_lo()) {
                let first = corners[3 * s.face() as usize] as usize;
                orientable[components.of_index(first)] = false;
            }
        }
        Some(())
    });
    orientable
}

/// `n` copies of `value` in a vector advised onto huge pages (one fault
/// per 2 MiB instead of per 4 KiB for these large, fresh arrays).
fn huge_filled<T: Clone>(n: usize, value: T) -> Vec<T> {
    let mut v = crate::huge::vec_with_capacity(n);
    v.resize(n, value);
    v
}

#[cfg(test)]
mod tests;
