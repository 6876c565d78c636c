//! Which steps of a run get a frame.

use super::FrameError;

/// When frames are taken: after 0, K, 2K, … steps, and after the last step
/// when it is not a multiple of K — ⌈steps / K⌉ + 1 frames, the last one
/// showing the final mesh.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FrameSchedule {
    every: usize,
}

impl FrameSchedule {
    /// # Errors
    /// [`FrameError::ZeroInterval`] for `every == 0`.
    pub fn new(every: usize) -> Result<Self, FrameError> {
        if every == 0 {
            return Err(FrameError::ZeroInterval);
        }
        Ok(FrameSchedule { every })
    }

    /// Steps between frames.
    pub fn every(&self) -> usize {
        self.every
    }

    /// Whether the state after `steps_done` steps is a regular frame (the
    /// initial state, `steps_done == 0`, always is).
    pub fn captures_after(&self, steps_done: usize) -> bool {
        steps_done.is_multiple_of(self.every)
    }

    /// Whether a run of `total` steps needs one more frame at its end.
    pub fn needs_final(&self, total: usize) -> bool {
        !self.captures_after(total)
    }

    /// Frames a run of `total` steps gets: the first, one every [`FrameSchedule::every`] steps, and the final one.
    pub fn frame_count(&self, total: usize) -> usize {
        total.div_ceil(self.every) + 1
    }

    /// The steps-done count of every frame of a `total`-step run, in order.
    pub fn steps(&self, total: usize) -> Vec<usize> {
        let mut s: Vec<usize> = (0..=total).step_by(self.every).collect();
        if self.needs_final(total) {
            s.push(total);
        }
        s
    }
}

/// [`FrameSchedule::steps`] for `every`.
///
/// # Errors
/// [`FrameError::ZeroInterval`] for `every == 0`.
pub fn frame_steps(total: usize, every: usize) -> Result<Vec<usize>, FrameError> {
    Ok(FrameSchedule::new(every)?.steps(total))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn schedule_counts_frames_and_ends_on_the_last_step() {
        for every in 1..=7 {
            let sched = FrameSchedule::new(every).unwrap();
            for total in 0..40 {
                let steps = sched.steps(total);
                assert_eq!(
                    steps.len(),
                    total.div_ceil(every) + 1,
                    "total {total} every {every}"
                );
                assert_eq!(steps.len(), sched.frame_count(total));
                assert_eq!(steps.first(), Some(&0));
                assert_eq!(steps.last(), Some(&total));
                assert!(steps.windows(2).all(|w| w[0] < w[1]), "{steps:?}");
                // The online rule (capture when divisible, plus a final one)
                // picks exactly the same steps.
                let mut online: Vec<usize> =
                    (0..=total).filter(|&s| sched.captures_after(s)).collect();
                if sched.needs_final(total) {
                    online.push(total);
                }
                assert_eq!(online, steps);
            }
        }
        assert_eq!(frame_steps(10, 3).unwrap(), vec![0, 3, 6, 9, 10]);
        assert_eq!(frame_steps(9, 3).unwrap(), vec![0, 3, 6, 9]);
        assert_eq!(frame_steps(0, 5).unwrap(), vec![0]);
        assert_eq!(frame_steps(4, 0), Err(FrameError::ZeroInterval));
    }
}
