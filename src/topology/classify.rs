//! Naming a connected manifold component from its Euler characteristic,
//! boundary loop count and orientability (the classification of compact
//! surfaces: these three determine it).

use std::fmt;

/// What one component of a manifold mesh is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SurfaceClass {
    /// An isolated vertex.
    Point,
    /// Genus g (handles) with b boundary loops.
    Orientable {
        /// Its genus.
        genus: u64,
        /// Its boundary loops.
        boundary_loops: u64,
    },
    /// k ≥ 1 crosscaps with b boundary loops.
    NonOrientable {
        /// Its crosscaps (non-orientable genus).
        crosscaps: u64,
        /// Its boundary loops.
        boundary_loops: u64,
    },
}

impl SurfaceClass {
    /// The class of a connected compact surface, or `None` when the numbers
    /// fit no surface (2 − χ − b negative, or odd for an orientable one).
    pub fn of_surface(euler: i64, boundary_loops: u64, orientable: bool) -> Option<Self> {
        let deficit = 2 - euler - i64::try_from(boundary_loops).ok()?;
        let deficit = u64::try_from(deficit).ok()?;
        match orientable {
            true if deficit % 2 == 0 => Some(Self::Orientable {
                genus: deficit / 2,
                boundary_loops,
            }),
            false if deficit >= 1 => Some(Self::NonOrientable {
                crosscaps: deficit,
                boundary_loops,
            }),
            _ => None,
        }
    }

    /// The genus of an orientable class; `None` otherwise.
    pub fn genus(self) -> Option<u64> {
        match self {
            Self::Orientable { genus, .. } => Some(genus),
            Self::Point => Some(0),
            Self::NonOrientable { .. } => None,
        }
    }

    /// The crosscaps of a non-orientable class; `None` otherwise.
    pub fn crosscaps(self) -> Option<u64> {
        match self {
            Self::NonOrientable { crosscaps, .. } => Some(crosscaps),
            _ => None,
        }
    }
}

impl fmt::Display for SurfaceClass {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use SurfaceClass::*;
        match *self {
            Point => write!(f, "point"),
            Orientable {
                genus: 0,
                boundary_loops: 0,
            } => write!(f, "sphere"),
            Orientable {
                genus: 0,
                boundary_loops: 1,
            } => write!(f, "disk"),
            Orientable {
                genus: 0,
                boundary_loops: 2,
            } => write!(f, "cylinder"),
            Orientable {
                genus: 1,
                boundary_loops: 0,
            } => write!(f, "torus"),
            NonOrientable {
                crosscaps: 1,
                boundary_loops: 0,
            } => write!(f, "projective plane"),
            NonOrientable {
                crosscaps: 1,
                boundary_loops: 1,
            } => write!(f, "Möbius band"),
            NonOrientable {
                crosscaps: 2,
                boundary_loops: 0,
            } => write!(f, "Klein bottle"),
            Orientable {
                genus,
                boundary_loops,
            } => {
                write!(
                    f,
                    "orientable genus {genus} with {boundary_loops} boundary loops"
                )
            }
            NonOrientable {
                crosscaps,
                boundary_loops,
            } => {
                write!(
                    f,
                    "non-orientable with {crosscaps} crosscaps and {boundary_loops} boundary loops"
                )
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ground_truth_table_names() {
        let cases = [
            (1, 1, true, "disk"),
            (0, 2, true, "cylinder"),
            (0, 1, false, "Möbius band"),
            (0, 0, true, "torus"),
            (0, 0, false, "Klein bottle"),
            (1, 0, false, "projective plane"),
            (2, 0, true, "sphere"),
            (-2, 0, true, "orientable genus 2 with 0 boundary loops"),
            (-3, 1, true, "orientable genus 2 with 1 boundary loops"),
            (
                -1,
                0,
                false,
                "non-orientable with 3 crosscaps and 0 boundary loops",
            ),
            (
                -1,
                1,
                false,
                "non-orientable with 2 crosscaps and 1 boundary loops",
            ),
        ];
        for (chi, b, o, name) in cases {
            let class = SurfaceClass::of_surface(chi, b, o).unwrap();
            assert_eq!(class.to_string(), name, "chi={chi} b={b} orientable={o}");
        }
    }

    #[test]
    fn impossible_numbers_are_refused() {
        assert_eq!(SurfaceClass::of_surface(3, 0, true), None);
        assert_eq!(SurfaceClass::of_surface(1, 0, true), None);
        assert_eq!(SurfaceClass::of_surface(2, 0, false), None);
    }
}
