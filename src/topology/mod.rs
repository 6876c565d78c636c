//! The topology report behind `chimesh info`: counts, defects, components,
//! boundary, orientability, classification and exact homology of any mesh.
//!
//! The report never reads vertex positions: everything is a function of the
//! cell complex — vertices (isolated ones included), the mesh's edges, and
//! the faces with their boundary cycles as stored.
//!
//! Two ways to the homology, with the same answers (tests check it):
//! - **closed forms** (`closed_form`) when every component is a surface or
//!   a point: χ, boundary loops and orientability per component classify it,
//!   and the classification gives H₀, H₁, H₂ in O(1). Linear time overall.
//! - **exact** ([`homology::exact`]) for everything else (non-manifold edges
//!   and vertices, degenerate or duplicate faces): sparse Smith-normal-form
//!   elimination of the boundary matrix.

mod census;
mod classify;
mod closed_form;
mod components;
mod defects;
pub mod generators;
pub mod homology;
mod orientation;

pub use classify::SurfaceClass;
pub use components::Components;
pub use defects::DefectCounts;
pub use generators::{generators, GeneratorMethod, Generators};
pub use homology::{AbelianGroup, Homology, HomologyOverflow};

use crate::Mesh;

use census::ComponentCensus;

/// How the homology in a report was computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum HomologyMethod {
    /// From the classification (χ, orientability, boundary) of a closed or bordered surface.
    ClosedForm,
    /// Exactly, by integer elimination on the boundary matrices.
    Exact,
}

/// Everything `chimesh info` reports. Serializes with exactly the keys of
/// `chimesh info --json` (the README lists them), in field order: the
/// counts, defects and invariants, then the extras (`betti_z3`,
/// `homology_method`).
///
/// ```
/// use chimesh::SurfaceKind;
///
/// let mobius = chimesh::glue(SurfaceKind::Mobius, 0.2)?;
/// let r = chimesh::topology_report(&mobius);
/// assert_eq!((r.euler_characteristic, r.boundary_loops), (0, 1));
/// assert_eq!((r.orientable, r.crosscaps), (Some(false), Some(1)));
/// assert_eq!(r.homology_z, ["Z", "Z", "0"]);
/// # Ok::<(), chimesh::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[non_exhaustive]
pub struct TopologyReport {
    /// Vertices.
    pub vertices: usize,
    /// Edges.
    pub edges: usize,
    /// Faces.
    pub faces: usize,
    /// Vertices on no face.
    pub isolated_vertices: usize,
    /// χ = V − E + F.
    pub euler_characteristic: i64,
    /// Connected components.
    pub components: usize,
    /// Edges on one face.
    pub boundary_edges: usize,
    /// Boundary loops.
    pub boundary_loops: usize,
    /// Edges on more than two faces.
    pub non_manifold_edges: usize,
    /// Vertices whose faces form more than one fan.
    pub non_manifold_vertices: usize,
    /// Faces with a repeated vertex.
    pub degenerate_faces: usize,
    /// Faces repeating an earlier one's vertex set.
    pub duplicate_faces: usize,
    /// No non-manifold edge or vertex, degenerate or duplicate face, or
    /// isolated vertex.
    pub manifold: bool,
    /// For manifold meshes: can the faces be oriented consistently.
    pub orientable: Option<bool>,
    /// The winding as stored agrees across every edge with two faces.
    pub consistently_oriented: bool,
    /// Orientable manifold: handles per component, summed.
    pub genus: Option<u64>,
    /// Non-orientable manifold: 2 − χ − b over the non-orientable
    /// components, summed.
    pub crosscaps: Option<u64>,
    /// Manifold: one name per component, in component order (by smallest
    /// vertex id).
    pub surface: Option<Vec<String>>,
    /// Betti numbers over Z/2.
    pub betti_z2: [u64; 3],
    /// Betti numbers over Q.
    pub betti_q: [u64; 3],
    /// H₀, H₁, H₂ over Z, free part first, torsion ascending.
    pub homology_z: [String; 3],
    /// Betti numbers over Z/3.
    pub betti_z3: [u64; 3],
    /// How `homology_z` was computed.
    pub homology_method: HomologyMethod,
}

/// The report, by closed forms where they apply and exact elimination
/// elsewhere.
pub fn report(mesh: &Mesh) -> TopologyReport {
    build(mesh, false)
}

/// The report with homology always from the boundary matrices (for
/// checking the closed forms, and for benchmarks).
pub fn report_exact(mesh: &Mesh) -> TopologyReport {
    build(mesh, true)
}

fn build(mesh: &Mesh, force_exact: bool) -> TopologyReport {
    let defects = DefectCounts::of(mesh);
    let components = Components::of(mesh);
    let loops = mesh.boundary_loops();
    // Surfaces and points only: what the closed forms need.
    let cellular_surface = defects.non_manifold_edges == 0
        && defects.non_manifold_vertices == 0
        && defects.degenerate_faces == 0
        && defects.duplicate_faces == 0;
    let manifold = cellular_surface && defects.isolated_vertices == 0;
    let consistently_oriented = defects.inconsistently_oriented_edges == 0;
    let classes = if cellular_surface {
        classify_components(mesh, &components, &loops, consistently_oriented)
    } else {
        None
    };
    let (homology, homology_method) = match &classes {
        Some(classes) if !force_exact => {
            (Ok(sum_closed_forms(classes)), HomologyMethod::ClosedForm)
        }
        _ => (homology::exact(mesh, &components), HomologyMethod::Exact),
    };
    // A manifold whose counts fit no surface cannot happen; if it did, the
    // classification fields stay null rather than guess.
    let surfaces = classes.filter(|_| manifold);
    let orientable = surfaces
        .as_ref()
        .map(|c| c.iter().all(|k| k.crosscaps().is_none()));
    let (betti_z2, betti_z3, betti_q, homology_z) = match homology {
        Ok(h) => (h.betti_mod(2), h.betti_mod(3), h.betti_q(), h.to_strings()),
        Err(overflow) => homology::field_fallback(mesh, &components, overflow),
    };
    TopologyReport {
        vertices: mesh.n_vertices(),
        edges: mesh.n_edges(),
        faces: mesh.n_faces(),
        isolated_vertices: defects.isolated_vertices,
        euler_characteristic: mesh.euler_characteristic(),
        components: components.count(),
        // An edge with one face has exactly one true-boundary free half-edge.
        boundary_edges: mesh.halfedges().filter(|&h| mesh.is_boundary(h)).count(),
        boundary_loops: loops.len(),
        non_manifold_edges: defects.non_manifold_edges,
        non_manifold_vertices: defects.non_manifold_vertices,
        degenerate_faces: defects.degenerate_faces,
        duplicate_faces: defects.duplicate_faces,
        manifold,
        orientable,
        consistently_oriented,
        genus: surfaces
            .as_ref()
            .filter(|_| orientable == Some(true))
            .map(|c| c.iter().filter_map(|k| k.genus()).sum()),
        crosscaps: surfaces
            .as_ref()
            .filter(|_| orientable == Some(false))
            .map(|c| c.iter().filter_map(|k| k.crosscaps()).sum()),
        surface: surfaces.map(|c| c.iter().map(ToString::to_string).collect()),
        betti_z2,
        betti_q,
        homology_z,
        betti_z3,
        homology_method,
    }
}

/// The class of every component, or `None` if some component's counts fit
/// no surface.
fn classify_components(
    mesh: &Mesh,
    components: &Components,
    loops: &[crate::mesh::BoundaryLoop],
    consistently_oriented: bool,
) -> Option<Vec<SurfaceClass>> {
    // Winding that already agrees everywhere is an orientation: no search needed.
    let orientable = if consistently_oriented {
        vec![true; components.count()]
    } else {
        orientation::orientable_components(mesh, components)
    };
    census::census(mesh, components, loops)
        .iter()
        .zip(orientable)
        .map(|(c, o): (&ComponentCensus, bool)| {
            if c.is_point() {
                Some(SurfaceClass::Point)
            } else {
                SurfaceClass::of_surface(c.euler_characteristic(), c.boundary_loops, o)
            }
        })
        .collect()
}

/// The homology of the disjoint union, normalized once (not per component,
/// which would be quadratic in the number of closed non-orientable parts).
fn sum_closed_forms(classes: &[SurfaceClass]) -> Homology {
    let mut ranks = [0u64; 3];
    let mut torsion: [Vec<u128>; 3] = Default::default();
    for &class in classes {
        for (i, g) in closed_form::homology(class).groups.into_iter().enumerate() {
            ranks[i] += g.rank;
            torsion[i].extend(g.torsion);
        }
    }
    let groups = [0, 1, 2].map(|i| {
        AbelianGroup::from_diagonal(ranks[i], std::mem::take(&mut torsion[i]))
            .expect("closed-form torsion is all Z/2, which cannot overflow")
    });
    Homology { groups }
}

#[cfg(test)]
mod tests;
