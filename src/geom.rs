//! Geometry kernels shared by the mesher and the renderer: exact
//! orientation and incircle predicates (the `robust` crate), angles and
//! segment tests.
