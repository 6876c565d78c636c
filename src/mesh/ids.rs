//! Typed handles for mesh elements.
//!
//! Every handle is a `u32` index into the mesh's arrays. Handles are plain
//! values: they do not borrow the mesh, and a handle from one mesh means
//! nothing in another. `u32::MAX` is reserved inside the mesh to mean
//! "none" and is never handed out.

use std::fmt;

/// The raw value the mesh stores for "no element".
pub(crate) const NONE: u32 = u32::MAX;

macro_rules! handle {
    ($(#[$doc:meta])* $name:ident, $prefix:literal) => {
        $(#[$doc])*
        #[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Debug, Default)]
        #[cfg_attr(feature = "serde", derive(serde::Serialize))]
        #[cfg_attr(feature = "serde", serde(transparent))]
        pub struct $name(pub(crate) u32);

        impl $name {
            /// The handle of the element stored at `index`.
            ///
            /// # Panics
            /// When `index` does not fit below `u32::MAX` (meshes are limited to
            /// 2³² − 1 elements of each kind; the builders check this first).
            #[inline]
            pub fn new(index: usize) -> Self {
                assert!(index < NONE as usize, "element index {index} exceeds the u32 handle range");
                Self(index as u32)
            }

            /// The array index of this element.
            #[inline]
            pub const fn index(self) -> usize {
                self.0 as usize
            }

            #[inline]
            pub(crate) const fn raw(self) -> u32 {
                self.0
            }

            #[inline]
            #[allow(dead_code)]
            pub(crate) fn from_raw(raw: u32) -> Option<Self> {
                (raw != NONE).then_some(Self(raw))
            }
        }

        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                write!(f, concat!($prefix, "{}"), self.0)
            }
        }
    };
}

handle!(
    /// A vertex: a point with a position.
    VertexId,
    "v"
);
handle!(
    /// A directed side of an edge: one per face corner, plus one per free side.
    HalfEdgeId,
    "h"
);
handle!(
    /// A polygon face (any degree).
    FaceId,
    "f"
);
handle!(
    /// An undirected edge of the complex: all half-edges on one vertex pair
    /// that the mesh identifies share it.
    EdgeId,
    "e"
);
