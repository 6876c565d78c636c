//! Linking the free half-edges of a bulk-built mesh into boundary loops.
//!
//! Free half-edges are created with no `next`. Around each vertex, the face
//! corners between two free half-edges form a *fan*; walking a fan from one
//! free half-edge always reaches another (the walk tracks which *end* of a
//! half-edge it stands on, so it is exact across flipped twins and
//! self-loops). The two ends of a fan become consecutive on a boundary loop,
//! so where several fans meet at a vertex each closes its own gap: the loops
//! are those of the surface cut open at its pinched vertices, the same
//! whatever order the faces came in, and on an oriented mesh every free
//! half-edge runs opposite its face side. Finally each loop is walked once
//! and every free half-edge is turned to run along it: on a Möbius band some
//! must run the same way as their face side, and get the flip bit.

use super::ids::NONE;
use super::{Mesh, FLIPPED};

/// An end of a free half-edge: `2 * local + 1` for its destination end,
/// `2 * local` for its origin end.
type End = u32;

impl Mesh {
    /// Face sides come first in a bulk-built mesh (`first` of them), free
    /// half-edges after.
    pub(super) fn link_free_halfedges(&mut self, first: usize) {
        let n_free = self.halfedges.len() - first;
        if n_free == 0 {
            return;
        }
        let link = self.fan_ends(first, n_free);
        self.orient_loops(first, &link);
    }

    /// Pairs the two ends of every fan.
    fn fan_ends(&self, first: usize, n_free: usize) -> Vec<End> {
        let mut mate = vec![NONE; 2 * n_free];
        for end in 0..mate.len() as End {
            if mate[end as usize] != NONE {
                continue;
            }
            let other = self.walk_fan(first, end);
            mate[end as usize] = other;
            mate[other as usize] = end;
        }
        mate
    }

    /// Walks the face corners from one free end to the next free end.
    fn walk_fan(&self, first: usize, end: End) -> End {
        let mut l = (first + (end / 2) as usize) as u32;
        let mut at_dest = end % 2 == 1;
        // Each step visits a new corner, so the walk is shorter than the mesh.
        for _ in 0..=self.halfedges.len() {
            let rec = &self.halfedges[l as usize];
            let t = rec.twin;
            // Across an unflipped twin, one side's destination is the other's origin.
            let t_at_dest = at_dest ^ (self.flags[l as usize] & FLIPPED == 0);
            let trec = &self.halfedges[t as usize];
            if trec.face == NONE {
                return 2 * (t - first as u32) + u32::from(t_at_dest);
            }
            // Leave the corner through its other side.
            (l, at_dest) = if t_at_dest {
                (trec.next, false)
            } else {
                (trec.prev, true)
            };
        }
        unreachable!("fan walk did not terminate: the face cycles are corrupt")
    }

    /// Walks each loop, setting `next`/`prev` and turning free half-edges to
    /// run along the loop.
    fn orient_loops(&mut self, first: usize, link: &[End]) {
        let n_free = link.len() / 2;
        let mut reversed = vec![false; n_free];
        let mut visited = vec![false; n_free];
        for start in 0..n_free {
            if visited[start] {
                continue;
            }
            let mut cur = start;
            loop {
                visited[cur] = true;
                let dest_end = 2 * cur as End + u32::from(!reversed[cur]);
                let joined = link[dest_end as usize];
                let nxt = (joined / 2) as usize;
                if nxt != start {
                    // `nxt` must leave the vertex through the joined end.
                    reversed[nxt] = joined % 2 == 1;
                }
                let (a, b) = ((first + cur) as u32, (first + nxt) as u32);
                self.halfedges[a as usize].next = b;
                self.halfedges[b as usize].prev = a;
                if nxt == start {
                    break;
                }
                cur = nxt;
            }
        }
        for (k, _) in reversed.iter().enumerate().filter(|(_, &r)| r) {
            let h = first + k;
            let twin = self.halfedges[h].twin as usize;
            // Turned around, it leaves the vertex its face side leaves.
            self.halfedges[h].origin = self.halfedges[twin].origin;
            self.flags[h] ^= FLIPPED;
            self.flags[twin] ^= FLIPPED;
            self.twisted = true;
        }
    }
}
