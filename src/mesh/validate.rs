//! The structural check tests run after every operation.

use std::fmt;

use super::ids::NONE;
use super::{Mesh, CUT, FLIPPED};

/// One broken invariant (numbered as in the [module docs](super)).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InvariantViolation {
    /// The invariant's number.
    pub invariant: u8,
    /// What was found, naming the elements.
    pub message: String,
}

impl fmt::Display for InvariantViolation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "invariant {}: {}", self.invariant, self.message)
    }
}

/// What [`Mesh::validate`] found; empty when the structure is sound.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ValidationReport {
    /// Every violation found, in invariant order.
    pub violations: Vec<InvariantViolation>,
}

impl ValidationReport {
    /// Whether no invariant is broken.
    pub fn is_ok(&self) -> bool {
        self.violations.is_empty()
    }
}

impl fmt::Display for ValidationReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.is_ok() {
            return write!(f, "all invariants hold");
        }
        for v in &self.violations {
            writeln!(f, "{v}")?;
        }
        Ok(())
    }
}

/// Stops collecting after this many, so a badly broken mesh reports quickly.
const MAX_VIOLATIONS: usize = 100;

struct Collector {
    report: ValidationReport,
}

impl Collector {
    fn check(&mut self, ok: bool, invariant: u8, message: impl FnOnce() -> String) {
        if !ok && self.report.violations.len() < MAX_VIOLATIONS {
            self.report.violations.push(InvariantViolation {
                invariant,
                message: message(),
            });
        }
    }
}

impl Mesh {
    /// Checks every structural invariant listed in the module docs.
    pub fn validate(&self) -> ValidationReport {
        let mut c = Collector {
            report: ValidationReport::default(),
        };
        if !self.ids_in_range(&mut c) {
            return c.report;
        }
        self.check_cycles(&mut c);
        self.check_twins(&mut c);
        self.check_edges(&mut c);
        self.check_anchors(&mut c);
        c.report
    }

    fn ids_in_range(&self, c: &mut Collector) -> bool {
        let (nh, nv, nf, ne) = (
            self.n_halfedges() as u32,
            self.n_vertices() as u32,
            self.n_faces() as u32,
            self.n_edges() as u32,
        );
        let before = c.report.violations.len();
        c.check(self.flags.len() == self.halfedges.len(), 1, || {
            "flag array length differs from half-edge count".into()
        });
        c.check(self.vertex_out.len() == self.positions.len(), 1, || {
            "anchor array length differs from vertex count".into()
        });
        for (h, r) in self.halfedges.iter().enumerate() {
            let ok = r.origin < nv
                && r.next < nh
                && r.prev < nh
                && r.twin < nh
                && r.edge < ne
                && (r.face == NONE || r.face < nf);
            c.check(ok, 1, || format!("h{h} holds an id out of range: {r:?}"));
        }
        for (f, &h) in self.face_start.iter().enumerate() {
            c.check(h < nh, 1, || format!("f{f} starts at h{h}, out of range"));
        }
        for (e, &h) in self.edge_rep.iter().enumerate() {
            c.check(h < nh, 1, || format!("e{e} points at h{h}, out of range"));
        }
        for (v, &h) in self.vertex_out.iter().enumerate() {
            c.check(h == NONE || h < nh, 1, || {
                format!("v{v} anchors at h{h}, out of range")
            });
        }
        c.report.violations.len() == before
    }

    fn check_cycles(&self, c: &mut Collector) {
        let mut on_face = vec![false; self.halfedges.len()];
        for (h, r) in self.halfedges.iter().enumerate() {
            c.check(self.halfedges[r.next as usize].prev == h as u32, 2, || {
                format!("prev(next(h{h})) != h{h}")
            });
            c.check(self.halfedges[r.next as usize].face == r.face, 3, || {
                format!("h{h} and next(h{h}) lie on different faces")
            });
        }
        for (f, &start) in self.face_start.iter().enumerate() {
            let mut h = start;
            for _ in 0..=self.halfedges.len() {
                c.check(self.halfedges[h as usize].face == f as u32, 3, || {
                    format!("f{f}'s cycle passes h{h} of another face")
                });
                on_face[h as usize] = true;
                h = self.halfedges[h as usize].next;
                if h == start {
                    break;
                }
            }
            c.check(h == start, 2, || format!("f{f}'s cycle does not close"));
        }
        for (h, r) in self.halfedges.iter().enumerate() {
            c.check(r.face == NONE || on_face[h], 3, || {
                format!("h{h} claims face f{} but is not on its cycle", r.face)
            });
        }
    }

    fn check_twins(&self, c: &mut Collector) {
        for (h, r) in self.halfedges.iter().enumerate() {
            let t = &self.halfedges[r.twin as usize];
            c.check(r.twin != h as u32 && t.twin == h as u32, 4, || {
                format!("twin is not an involution at h{h}")
            });
            c.check(t.edge == r.edge, 4, || {
                format!("h{h} and its twin have different edges")
            });
            let flip = self.flags[h] & FLIPPED;
            c.check(self.flags[r.twin as usize] & FLIPPED == flip, 4, || {
                format!("h{h} and its twin disagree on the flip bit")
            });
            let (a, b) = (r.origin, self.halfedges[r.next as usize].origin);
            let (ta, tb) = (t.origin, self.halfedges[t.next as usize].origin);
            let ok = if flip != 0 {
                (ta, tb) == (a, b)
            } else {
                (ta, tb) == (b, a)
            };
            c.check(ok, 5, || {
                format!(
                    "h{h} runs v{a}->v{b} but its twin runs v{ta}->v{tb} (flipped: {})",
                    flip != 0
                )
            });
        }
    }

    fn check_edges(&self, c: &mut Collector) {
        let mut members = vec![0u32; self.edge_rep.len()];
        for r in &self.halfedges {
            members[r.edge as usize] += 1;
        }
        for (e, &h) in self.edge_rep.iter().enumerate() {
            c.check(self.halfedges[h as usize].edge == e as u32, 6, || {
                format!("e{e}'s half-edge h{h} belongs to another edge")
            });
            match self.non_manifold.get(&(e as u32)) {
                None => c.check(members[e] == 2, 6, || {
                    format!("manifold edge e{e} has {} half-edges, not 2", members[e])
                }),
                Some(sides) => {
                    c.check(
                        sides.len() >= 3 && members[e] as usize == 2 * sides.len(),
                        6,
                        || {
                            format!(
                                "non-manifold edge e{e} lists {} sides over {} half-edges",
                                sides.len(),
                                members[e]
                            )
                        },
                    );
                    for &s in sides {
                        let r = &self.halfedges[s as usize];
                        let cut_twin = self.flags[r.twin as usize] & CUT != 0
                            && self.halfedges[r.twin as usize].face == NONE;
                        c.check(r.face != NONE && r.edge == e as u32 && cut_twin, 6, || format!("side h{s} of non-manifold edge e{e} is not a face side with a cut twin"));
                    }
                }
            }
        }
        for (h, r) in self.halfedges.iter().enumerate() {
            let cut = self.flags[h] & CUT != 0;
            c.check(!cut || self.non_manifold.contains_key(&r.edge), 6, || {
                format!("h{h} is marked cut but e{} is manifold", r.edge)
            });
        }
    }

    fn check_anchors(&self, c: &mut Collector) {
        let mut leaves_free = vec![false; self.positions.len()];
        let mut leaves_any = vec![false; self.positions.len()];
        let mut leaves_boundary = vec![false; self.positions.len()];
        for (h, r) in self.halfedges.iter().enumerate() {
            leaves_any[r.origin as usize] = true;
            leaves_free[r.origin as usize] |= r.face == NONE;
            leaves_boundary[r.origin as usize] |= r.face == NONE && self.flags[h] & CUT == 0;
        }
        for (v, &h) in self.vertex_out.iter().enumerate() {
            if h == NONE {
                c.check(!leaves_any[v], 7, || {
                    format!("v{v} has no anchor but half-edges leave it")
                });
                continue;
            }
            let r = &self.halfedges[h as usize];
            c.check(r.origin == v as u32, 7, || {
                format!("v{v}'s anchor h{h} leaves v{}", r.origin)
            });
            c.check(!leaves_free[v] || r.face == NONE, 7, || {
                format!("v{v} is on the boundary but its anchor h{h} is a face side")
            });
            c.check(
                !leaves_boundary[v] || self.flags[h as usize] & CUT == 0,
                7,
                || format!("v{v} is on the true boundary but its anchor h{h} is a cut"),
            );
        }
    }
}
