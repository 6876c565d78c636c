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
//! - **straight from a triangle list** ([`report_triangles`]) for the same
//!   surfaces, without the half-edge mesh: sides matched by sorting packed
//!   keys, components and fans by disjoint sets. Anything else falls back.
//! - **exact** ([`homology::exact`]) for everything else (non-manifold edges
//!   and vertices, degenerate or duplicate faces): sparse Smith-normal-form
//!   elimination of the boundary matrix.

mod census;
mod classify;
mod closed_form;
mod components;
mod defects;
mod fast;
pub mod generators;
pub mod homology;
mod orientation;

pub use classify::SurfaceClass;
pub use components::Components;
pub use defects::DefectCounts;
pub use fast::report_triangles;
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
    let classes = if defects.cellular_surface() {
        classify_components(mesh, &components, &loops, defects.consistently_oriented())
    } else {
        None
    };
    let (homology, homology_method) = match &classes {
        Some(classes) if !force_exact => {
            (Ok(sum_closed_forms(classes)), HomologyMethod::ClosedForm)
        }
        _ => (homology::exact(mesh, &components), HomologyMethod::Exact),
    };
    let homology = match homology {
        Ok(h) => figures(&h),
        Err(overflow) => homology::field_fallback(mesh, &components, overflow),
    };
    let counts = ReportCounts {
        vertices: mesh.n_vertices(),
        edges: mesh.n_edges(),
        faces: mesh.n_faces(),
        components: components.count(),
        // An edge with one face has exactly one true-boundary free half-edge.
        boundary_edges: mesh.halfedges().filter(|&h| mesh.is_boundary(h)).count(),
        boundary_loops: loops.len(),
        defects,
    };
    assemble(counts, classes, homology, homology_method)
}

/// The counts of a report, however they were found.
struct ReportCounts {
    vertices: usize,
    edges: usize,
    faces: usize,
    components: usize,
    boundary_edges: usize,
    boundary_loops: usize,
    defects: DefectCounts,
}

/// Betti numbers over Z/2, Z/3, Q and the groups over Z as text.
type HomologyFigures = ([u64; 3], [u64; 3], [u64; 3], [String; 3]);

fn figures(h: &Homology) -> HomologyFigures {
    (h.betti_mod(2), h.betti_mod(3), h.betti_q(), h.to_strings())
}

/// The report of a complex whose components are surfaces or points, from
/// its counts, census and orientability per component (the fast path);
/// `None` if some component's counts fit no surface.
fn closed_form_report(
    counts: ReportCounts,
    census: &[ComponentCensus],
    orientable: Vec<bool>,
) -> Option<TopologyReport> {
    let classes = classify(census, orientable)?;
    let homology = figures(&sum_closed_forms(&classes));
    Some(assemble(
        counts,
        Some(classes),
        homology,
        HomologyMethod::ClosedForm,
    ))
}

/// The report's fields from what was found.
fn assemble(
    counts: ReportCounts,
    classes: Option<Vec<SurfaceClass>>,
    (betti_z2, betti_z3, betti_q, homology_z): HomologyFigures,
    homology_method: HomologyMethod,
) -> TopologyReport {
    let defects = counts.defects;
    let manifold = defects.cellular_surface() && defects.isolated_vertices == 0;
    // A manifold whose counts fit no surface cannot happen; if it did, the
    // classification fields stay null rather than guess.
    let surfaces = classes.filter(|_| manifold);
    let orientable = surfaces
        .as_ref()
        .map(|c| c.iter().all(|k| k.crosscaps().is_none()));
    TopologyReport {
        vertices: counts.vertices,
        edges: counts.edges,
        faces: counts.faces,
        isolated_vertices: defects.isolated_vertices,
        euler_characteristic: counts.vertices as i64 - counts.edges as i64 + counts.faces as i64,
        components: counts.components,
        boundary_edges: counts.boundary_edges,
        boundary_loops: counts.boundary_loops,
        non_manifold_edges: defects.non_manifold_edges,
        non_manifold_vertices: defects.non_manifold_vertices,
        degenerate_faces: defects.degenerate_faces,
        duplicate_faces: defects.duplicate_faces,
        manifold,
        orientable,
        consistently_oriented: defects.consistently_oriented(),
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
    classify(&census::census(mesh, components, loops), orientable)
}

/// Each component's class from its census and orientability, or `None`
/// if some component's counts fit no surface.
fn classify(census: &[ComponentCensus], orientable: Vec<bool>) -> Option<Vec<SurfaceClass>> {
    census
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
