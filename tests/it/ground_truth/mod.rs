//! Issue 4's ground-truth table for the seven surfaces glued from the
//! square, shared by the topology and surface tests.

pub struct Truth {
    pub euler: i64,
    pub boundary_loops: usize,
    pub orientable: bool,
    pub genus: Option<u64>,
    pub crosscaps: Option<u64>,
    pub name: &'static str,
    pub homology: [&'static str; 3],
    pub betti_z2: [u64; 3],
    pub betti_q: [u64; 3],
}

/// The row of the surface with this command-line name (`chimesh surface KIND`).
pub fn truth(kind: &str) -> Truth {
    #[rustfmt::skip]
    let (euler, boundary_loops, orientable, genus, crosscaps, name, homology, betti_z2, betti_q) = match kind {
        "disk" =>     (1, 1, true,  Some(0), None,    "disk",             ["Z", "0", "0"],       [1, 0, 0], [1, 0, 0]),
        "cylinder" => (0, 2, true,  Some(0), None,    "cylinder",         ["Z", "Z", "0"],       [1, 1, 0], [1, 1, 0]),
        "mobius" =>   (0, 1, false, None,    Some(1), "Möbius band",      ["Z", "Z", "0"],       [1, 1, 0], [1, 1, 0]),
        "torus" =>    (0, 0, true,  Some(1), None,    "torus",            ["Z", "Z^2", "Z"],     [1, 2, 1], [1, 2, 1]),
        "klein" =>    (0, 0, false, None,    Some(2), "Klein bottle",     ["Z", "Z + Z/2", "0"], [1, 2, 1], [1, 1, 0]),
        "rp2" =>      (1, 0, false, None,    Some(1), "projective plane", ["Z", "Z/2", "0"],     [1, 1, 1], [1, 0, 0]),
        "sphere" =>   (2, 0, true,  Some(0), None,    "sphere",           ["Z", "0", "Z"],       [1, 0, 1], [1, 0, 1]),
        other => panic!("no ground truth for `{other}`"),
    };
    Truth {
        euler,
        boundary_loops,
        orientable,
        genus,
        crosscaps,
        name,
        homology,
        betti_z2,
        betti_q,
    }
}
