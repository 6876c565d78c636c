//! Triangle's output files for a mesh of a PSLG: `.node` (vertices with
//! boundary markers), `.ele` (triangles, with one attribute column when the
//! domain has regional attributes, as Triangle's `-A`), `.poly` (the mesh's
//! segments: every constraint edge, with its marker, vertices in the
//! `.node`, then the input's hole points and regional attribute list, as
//! Triangle writes them), `.edge` (every edge with its marker) and `.neigh` (the three
//! neighbours of each triangle, −1 across the boundary). Numbers follow
//! the input's first index. Floats are written shortest-round-trip.

use std::fmt::Write;

use super::pslg_mesh::PslgOutput;
use crate::mesh::{FaceId, Mesh, VertexId};

/// The Triangle files of one mesh; `base` is the first index (0 or 1).
pub struct TriangleFiles<'a> {
    out: &'a PslgOutput,
    base: usize,
}

impl<'a> TriangleFiles<'a> {
    /// The files of `out`, with vertex numbers from `base` (0 or 1, as the input's).
    pub fn new(out: &'a PslgOutput, base: usize) -> Self {
        TriangleFiles { out, base }
    }

    fn mesh(&self) -> &Mesh {
        &self.out.out.mesh
    }

    /// A vertex is on the boundary when a free half-edge leaves it: Triangle
    /// then gives it marker 1 unless the input gave it one.
    fn vertex_marker(&self, v: VertexId) -> i64 {
        let m = *self.mesh().data().vertex_marker.get(v);
        if m == 0 && self.mesh().is_boundary_vertex(v) {
            1
        } else {
            m
        }
    }

    /// The `.node` file: every vertex, its attributes and marker.
    pub fn node(&self) -> String {
        let mesh = self.mesh();
        let mut s = format!("{} 2 0 1\n", mesh.n_vertices());
        for v in mesh.vertices() {
            let p = mesh.position(v);
            let _ = writeln!(
                s,
                "{} {} {} {}",
                v.index() + self.base,
                num(p.x),
                num(p.y),
                self.vertex_marker(v)
            );
        }
        s
    }

    /// The faces' corners from each face's first side (anticlockwise).
    fn corners(&self, f: FaceId) -> Vec<usize> {
        self.mesh()
            .face_vertices(f)
            .map(|v| v.index() + self.base)
            .collect()
    }

    /// The `.ele` file: every triangle and its region attribute.
    pub fn ele(&self) -> String {
        let mesh = self.mesh();
        let attributes = !self.out.regions.is_empty();
        let mut s = format!("{} 3 {}\n", mesh.n_faces(), usize::from(attributes));
        for f in mesh.faces() {
            let c = self.corners(f);
            let _ = write!(s, "{} {} {} {}", f.index() + self.base, c[0], c[1], c[2]);
            if attributes {
                let _ = write!(s, " {}", num(self.face_attribute(f)));
            }
            s.push('\n');
        }
        s
    }

    /// The regional attribute of the region `f` lies in (0 outside every region).
    fn face_attribute(&self, f: FaceId) -> f64 {
        match *self.mesh().data().region.get(f) {
            0 => 0.0,
            r => self.out.regions[r as usize - 1].attribute,
        }
    }

    /// Each vertex's boundary marker, in vertex order (as in the `.node`).
    pub fn vertex_markers(&self) -> Vec<i64> {
        self.mesh()
            .vertices()
            .map(|v| self.vertex_marker(v))
            .collect()
    }

    /// Each face's regional attribute, in face order (as in the `.ele`);
    /// `None` when the domain has no regions.
    pub fn face_attributes(&self) -> Option<Vec<f64>> {
        (!self.out.regions.is_empty()).then(|| {
            self.mesh()
                .faces()
                .map(|f| self.face_attribute(f))
                .collect()
        })
    }

    /// The mesh's segments (every constraint edge) as vertex ids from 0,
    /// with their markers, in edge order (as in the `.poly`).
    pub fn segments(&self) -> Vec<([usize; 2], i64)> {
        let mesh = self.mesh();
        mesh.edges()
            .filter(|&e| *mesh.data().constraint.get(e))
            .map(|e| {
                let (a, b) = mesh.edge_vertices(e);
                ([a.index(), b.index()], self.edge_marker(e))
            })
            .collect()
    }

    /// Edge marker: the constraint's own, else 1 on the boundary (Triangle).
    fn edge_marker(&self, e: crate::mesh::EdgeId) -> i64 {
        let mesh = self.mesh();
        let m = *mesh.data().edge_marker.get(e);
        let h = mesh.edge_halfedge(e);
        let boundary = mesh.face(h).is_none() || mesh.face(mesh.twin(h)).is_none();
        if m == 0 && boundary {
            1
        } else {
            m
        }
    }

    /// The `.poly` file: the constrained segments and their markers, holes and regions.
    pub fn poly(&self) -> String {
        let segs = self.segments();
        let mut s = format!("0 2 0 1\n{} 1\n", segs.len());
        for (i, ([a, b], marker)) in segs.into_iter().enumerate() {
            let base = self.base;
            let _ = writeln!(s, "{} {} {} {marker}", i + base, a + base, b + base);
        }
        let _ = writeln!(s, "{}", self.out.holes.len());
        for (i, p) in self.out.holes.iter().enumerate() {
            let _ = writeln!(s, "{} {} {}", i + self.base, num(p.x), num(p.y));
        }
        // Triangle writes the regional list only when there is one.
        if !self.out.regions.is_empty() {
            let _ = writeln!(s, "{}", self.out.regions.len());
            for (i, r) in self.out.regions.iter().enumerate() {
                let (x, y) = (num(r.p.x), num(r.p.y));
                let (a, m) = (num(r.attribute), num(r.max_area));
                let _ = writeln!(s, "{} {x} {y} {a} {m}", i + self.base);
            }
        }
        s
    }

    /// The `.edge` file: every edge and its marker.
    pub fn edge(&self) -> String {
        let mesh = self.mesh();
        let mut s = format!("{} 1\n", mesh.n_edges());
        for e in mesh.edges() {
            let (a, b) = mesh.edge_vertices(e);
            let _ = writeln!(
                s,
                "{} {} {} {}",
                e.index() + self.base,
                a.index() + self.base,
                b.index() + self.base,
                self.edge_marker(e)
            );
        }
        s
    }

    /// Neighbour i of a triangle is the one opposite its corner i.
    pub fn neigh(&self) -> String {
        let mesh = self.mesh();
        let mut s = format!("{} 3\n", mesh.n_faces());
        for f in mesh.faces() {
            let sides: Vec<_> = mesh.face_halfedges(f).collect();
            let _ = write!(s, "{}", f.index() + self.base);
            // Corner i (origin of side i) faces side i+1.
            for i in 0..sides.len() {
                let across = mesh.face(mesh.twin(sides[(i + 1) % sides.len()]));
                match across {
                    Some(g) => {
                        let _ = write!(s, " {}", g.index() + self.base);
                    }
                    None => s.push_str(" -1"),
                }
            }
            s.push('\n');
        }
        s
    }
}

fn num(x: f64) -> String {
    let mut b = ryu::Buffer::new();
    let t = b.format(x);
    t.strip_suffix(".0").unwrap_or(t).to_string()
}
