//! The Euler audit, the paper's central claim made executable: after every
//! step, χ(mesh ∪ front) + χ(unmeshed regions) = χ(domain), where each
//! unmeshed region is a disk with holes (χ = 1 − its inner loops), so
//! χ(unmeshed) = #anticlockwise loops − #clockwise loops. Every step's
//! declared ΔV, ΔE, ΔF is checked against the real counts too.
//!
//! The audit walks the whole front each step (O(front)), so it is for tests
//! and `--audit`, not for production runs.

use super::loops::Front;
use super::step::StepKind;
use super::MeshError;
use crate::mesh::Mesh;

pub(crate) struct Auditor {
    chi_domain: i64,
    seen: Vec<bool>,
}

impl Auditor {
    pub(crate) fn new(chi_domain: i64) -> Auditor {
        Auditor {
            chi_domain,
            seen: Vec::new(),
        }
    }

    pub(crate) fn check(
        &mut self,
        kind: StepKind,
        before: (usize, usize, usize),
        after: (usize, usize, usize),
        front: &Front,
        step: u64,
    ) -> Result<(), MeshError> {
        let fail = |message: String| Err(MeshError::AuditFailed { step, message });
        let actual = (
            after.0 as i64 - before.0 as i64,
            after.1 as i64 - before.1 as i64,
            after.2 as i64 - before.2 as i64,
        );
        if actual != kind.deltas() {
            return fail(format!(
                "{} declared (ΔV, ΔE, ΔF) = {:?} but the counts changed by {actual:?}",
                kind.name(),
                kind.deltas()
            ));
        }
        let chi_complex = after.0 as i64 - after.1 as i64 + after.2 as i64;
        let chi_unmeshed = match self.unmeshed_chi(front) {
            Ok(c) => c,
            Err(m) => return fail(m),
        };
        if chi_complex + chi_unmeshed != self.chi_domain {
            return fail(format!(
                "after {}: χ(mesh ∪ front) = {chi_complex}, χ(unmeshed) = {chi_unmeshed}, sum ≠ χ(domain) = {}",
                kind.name(),
                self.chi_domain
            ));
        }
        Ok(())
    }

    /// Walks every loop, checking its links and recorded length, and sums
    /// the orientation signs.
    fn unmeshed_chi(&mut self, front: &Front) -> Result<i64, String> {
        self.seen.clear();
        self.seen.resize(front.edges.len(), false);
        let (mut chi, mut walked, mut untouched) = (0i64, 0usize, 0usize);
        for start in 0..front.edges.len() as u32 {
            if !front.e(start).alive || self.seen[start as usize] {
                continue;
            }
            let lp = front.e(start).lp;
            let (mut e, mut n, mut twice_area, mut magnitude) = (start, 0u32, 0.0f64, 0.0f64);
            let anchor = front.pos(front.origin(start));
            loop {
                let ed = front.e(e);
                if !ed.alive || ed.lp != lp || front.prev(ed.next) != e || self.seen[e as usize] {
                    return Err(format!("front loop {lp} is broken at edge {e}"));
                }
                self.seen[e as usize] = true;
                untouched += usize::from(ed.he == super::loops::NONE && front.counted(e));
                let (p, q) = (
                    front.pos(ed.origin) - anchor,
                    front.pos(front.dest(e)) - anchor,
                );
                twice_area += p.perp_dot(q);
                magnitude += p.perp_dot(q).abs();
                n += 1;
                e = ed.next;
                if e == start {
                    break;
                }
            }
            if n != front.loop_len[lp as usize] {
                return Err(format!(
                    "front loop {lp} has {n} edges but records {}",
                    front.loop_len[lp as usize]
                ));
            }
            if n < 2 {
                return Err(format!("front loop {lp} is degenerate ({n} edges)"));
            }
            walked += n as usize;
            // A loop bounding no area (a slit or a tree of segments inside a
            // face) is an inner boundary, as a clockwise loop is.
            // Its terms cancel in pairs, up to rounding.
            chi += if twice_area > 1e-12 * magnitude {
                1
            } else {
                -1
            };
        }
        if walked != front.alive || untouched != front.untouched {
            return Err(format!(
                "front counts drifted: {walked} edges walked, {} recorded",
                front.alive
            ));
        }
        // Every interior point not reached yet is an inner boundary.
        Ok(chi - front.n_free as i64)
    }

    pub(crate) fn final_check(&self, mesh: &Mesh) -> Result<(), MeshError> {
        let step = u64::MAX;
        let report = mesh.validate();
        if !report.is_ok() {
            return Err(MeshError::AuditFailed {
                step,
                message: format!("the final mesh is invalid: {report}"),
            });
        }
        Ok(())
    }
}
