//! The step kinds of the advancing front and what each does to V, E and F
//! of the complex "mesh ∪ front" (front edges count as edges from the start,
//! as in the paper, where the discretized boundary is the initial edge set).

/// One kind of front step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum StepKind {
    /// The paper's first case: one triangle from two adjacent front edges.
    Close,
    /// The paper's second case: one new vertex, two triangles.
    AdvanceTwo,
    /// The paper's third case: one new vertex, one triangle.
    AdvanceOne,
    /// One triangle to a non-adjacent vertex of the same loop: the loop splits in two.
    Split,
    /// One triangle to a vertex of another loop (a hole's): the loops join.
    Merge,
    /// The last triangle of a three-edge loop.
    Finish,
}

impl StepKind {
    /// Every kind, in the order reports list them.
    pub const ALL: [StepKind; 6] = [
        StepKind::Close,
        StepKind::AdvanceTwo,
        StepKind::AdvanceOne,
        StepKind::Split,
        StepKind::Merge,
        StepKind::Finish,
    ];

    /// (ΔV, ΔE, ΔF) of the step.
    pub const fn deltas(self) -> (i64, i64, i64) {
        match self {
            StepKind::Close => (0, 1, 1),
            StepKind::AdvanceTwo => (1, 3, 2),
            StepKind::AdvanceOne => (1, 2, 1),
            StepKind::Split | StepKind::Merge => (0, 2, 1),
            StepKind::Finish => (0, 0, 1),
        }
    }

    /// Change of χ(unmeshed regions): a split makes one more region, a merge
    /// turns a region with a hole (χ 0 for an annulus) into a disk, a finish
    /// removes a region. The sum with ΔV − ΔE + ΔF is always 0.
    pub const fn unmeshed_delta(self) -> i64 {
        match self {
            StepKind::Split | StepKind::Merge => 1,
            StepKind::Finish => -1,
            _ => 0,
        }
    }

    /// The kind's name in the step log and `--json` (`close`, `advance_two`, …).
    pub const fn name(self) -> &'static str {
        match self {
            StepKind::Close => "close",
            StepKind::AdvanceTwo => "advance-two",
            StepKind::AdvanceOne => "advance-one",
            StepKind::Split => "split",
            StepKind::Merge => "merge",
            StepKind::Finish => "finish",
        }
    }
}

/// One logged step: its kind and the counts of the complex after it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct StepRecord {
    /// The case.
    pub kind: StepKind,
    /// The step's change in V of mesh ∪ front.
    pub dv: i8,
    /// Its change in E.
    pub de: i8,
    /// Its change in F.
    pub df: i8,
    /// V, E, F of mesh ∪ front after the step.
    pub v: u32,
    /// E after the step.
    pub e: u32,
    /// F after the step.
    pub f: u32,
}

impl StepRecord {
    /// The record of a step of `kind` leaving `v` vertices, `e` edges and `f` faces.
    pub fn new(kind: StepKind, v: usize, e: usize, f: usize) -> StepRecord {
        let (dv, de, df) = kind.deltas();
        StepRecord {
            kind,
            dv: dv as i8,
            de: de as i8,
            df: df as i8,
            v: v as u32,
            e: e as u32,
            f: f as u32,
        }
    }
}

/// How many steps of each kind a run took.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct StepCounts {
    /// Close steps.
    pub close: u64,
    /// Advance-two steps.
    pub advance_two: u64,
    /// Advance-one steps.
    pub advance_one: u64,
    /// Split steps.
    pub split: u64,
    /// Merge steps.
    pub merge: u64,
    /// Finish steps.
    pub finish: u64,
}

impl StepCounts {
    /// Counts one step of `kind`.
    pub fn add(&mut self, kind: StepKind) {
        *match kind {
            StepKind::Close => &mut self.close,
            StepKind::AdvanceTwo => &mut self.advance_two,
            StepKind::AdvanceOne => &mut self.advance_one,
            StepKind::Split => &mut self.split,
            StepKind::Merge => &mut self.merge,
            StepKind::Finish => &mut self.finish,
        } += 1;
    }

    /// Steps of every kind.
    pub fn total(&self) -> u64 {
        self.close + self.advance_two + self.advance_one + self.split + self.merge + self.finish
    }
}

/// The counts of two runs together (the parts of a parallel mesh).
impl std::ops::AddAssign<&StepCounts> for StepCounts {
    fn add_assign(&mut self, more: &StepCounts) {
        self.close += more.close;
        self.advance_two += more.advance_two;
        self.advance_one += more.advance_one;
        self.split += more.split;
        self.merge += more.merge;
        self.finish += more.finish;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_kind_keeps_chi() {
        for k in StepKind::ALL {
            let (dv, de, df) = k.deltas();
            assert_eq!(dv - de + df + k.unmeshed_delta(), 0, "{k:?}");
        }
    }
}
