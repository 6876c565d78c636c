//! Homology generators as cycles on the mesh: a basis of
//! H₁(·; Z/2) as edge cycles, generators of H₁(·; Z) with their orders, and
//! a basis of H₂ over Z/2 and Z as face cycles.
//!
//! Manifold meshes go through tree–cotree (`tree_cotree`, O(n α(n))); on
//! an orientable surface the same cycles, oriented, are a basis over Z too.
//! Non-orientable surfaces get their integer generators, and every other
//! complex both, from the exact path's elimination with its row operations
//! recorded (`topology::homology::basis`). Like the rest of the
//! report this never reads positions; [`shortest`] takes edge lengths.

mod forest;
pub mod shortest;
mod tree_cotree;

use crate::{EdgeId, FaceId, Mesh};

use super::components::{spanning_forest, Components};
use super::defects::DefectCounts;
use super::homology::basis::exact_basis;
use super::orientation::face_orientation;
use super::HomologyOverflow;
use forest::{ChainBuilder, RootedForest};

/// How the generators were found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
#[non_exhaustive]
pub enum GeneratorMethod {
    /// Tree–cotree over Z/2 (and Z on orientable surfaces).
    TreeCotree,
    /// Tree–cotree over Z/2, the exact elimination over Z (non-orientable).
    TreeCotreeAndExact,
    /// The exact elimination of the boundary matrix, for both.
    Exact,
    /// Erickson–Whittlesey's greedy shortest basis over Z/2.
    Shortest,
}

/// A generator of H₁(·; Z): an integer 1-cycle and the order of its class
/// (0 for a free generator).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct IntegerGenerator {
    /// The generator's order: 0 for infinite, else its torsion order.
    pub order: u128,
    /// Coefficients on edges directed from the smaller vertex id to the larger.
    pub chain: Vec<(EdgeId, i64)>,
}

/// A 2-cycle: faces with coefficients whose boundary vanishes (over Z, or
/// mod 2 for the classes of [`H2Basis::z2`], whose coefficients are all 1).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FaceCycle {
    /// The component holding every face of the cycle.
    pub component: usize,
    /// Faces ascending, each once, with a nonzero coefficient. On a closed
    /// orientable surface ±1: +1 where the winding agrees with one
    /// orientation.
    pub faces: Vec<(FaceId, i64)>,
}

/// A basis of H₂ = ker ∂₂ (a 2-complex has no 3-cells, so no quotient), by
/// component: over Z/2 `betti_z2[2]` classes, over Z `betti_q[2]`. On a
/// manifold mesh these are the fundamental classes of the closed
/// components (the orientable ones over Z).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct H2Basis {
    /// A basis of H₁ over Z/2, one cycle per Betti number.
    pub z2: Vec<FaceCycle>,
    /// Generators of H₁ over Z, with their orders.
    pub z: Vec<FaceCycle>,
}

/// Generators of H₁ over Z/2 and Z, and a basis of H₂ over both.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Generators {
    /// How the integer part was computed.
    pub method: GeneratorMethod,
    /// A basis of H₁(·; Z/2): each an edge set with even degree at every vertex.
    pub z2: Vec<Vec<EdgeId>>,
    /// Free generators first, then torsion by ascending order.
    pub z: Vec<IntegerGenerator>,
    /// A basis of H₂.
    pub h2: H2Basis,
}

/// The generators of `mesh`'s complex.
///
/// # Errors
/// [`HomologyOverflow`] when the integer elimination leaves `i64`.
pub fn generators(mesh: &Mesh) -> Result<Generators, HomologyOverflow> {
    let components = Components::of(mesh);
    let (colour, orientable) = face_orientation(mesh, &components);
    if !is_manifold(mesh) {
        let (z2, z, h2) = exact_generators(mesh, &components, true)?;
        return Ok(Generators {
            method: GeneratorMethod::Exact,
            z2,
            z,
            h2,
        });
    }
    let (forest, leftover) = tree_cotree::tree_cotree(mesh, &components);
    let mut builder = ChainBuilder::new(mesh.n_edges());
    let mut cycles = Vec::with_capacity(leftover.len());
    for &e in &leftover {
        forest.add_fundamental_cycle(mesh, e, 1, &mut builder)?;
        cycles.push(builder.take());
    }
    let z2 = cycles.iter().map(|c| edges_of(c)).collect();
    let (z, method) = if orientable.iter().all(|&o| o) {
        let z = cycles
            .into_iter()
            .map(|chain| IntegerGenerator { order: 0, chain })
            .collect();
        (z, GeneratorMethod::TreeCotree)
    } else {
        (
            exact_generators(mesh, &components, false)?.1,
            GeneratorMethod::TreeCotreeAndExact,
        )
    };
    Ok(Generators {
        method,
        z2,
        z,
        h2: fundamental_classes(mesh, &components, &colour, &orientable),
    })
}

/// The report's notion: no singular edge or vertex, no degenerate or
/// duplicate face, no isolated vertex.
pub(crate) fn is_manifold(mesh: &Mesh) -> bool {
    let d = DefectCounts::of(mesh);
    d.non_manifold_edges == 0
        && d.non_manifold_vertices == 0
        && d.degenerate_faces == 0
        && d.duplicate_faces == 0
        && d.isolated_vertices == 0
}

type ExactGenerators = (Vec<Vec<EdgeId>>, Vec<IntegerGenerator>, H2Basis);

/// Both bases of H₁ from the exact elimination, as cycles on the mesh, and
/// with `h2` the kernel of ∂₂ as face cycles (else an empty basis).
fn exact_generators(
    mesh: &Mesh,
    components: &Components,
    h2: bool,
) -> Result<ExactGenerators, HomologyOverflow> {
    let in_forest = spanning_forest(mesh);
    let basis = exact_basis(mesh, &in_forest, h2)?;
    let face_cycles = |classes: Vec<Vec<(u32, i64)>>| {
        let mut cycles: Vec<FaceCycle> = classes
            .into_iter()
            .filter_map(|faces| face_cycle(mesh, components, faces))
            .collect();
        // Stable: within a component the elimination's column order stays.
        cycles.sort_by_key(|c| c.component);
        cycles
    };
    let h2 = H2Basis {
        z2: face_cycles(
            basis
                .h2_z2
                .into_iter()
                .map(|v| v.into_iter().map(|f| (f, 1)).collect())
                .collect(),
        ),
        z: face_cycles(basis.h2_z),
    };
    let forest = RootedForest::bfs(mesh, |e| in_forest[e.index()]);
    let mut builder = ChainBuilder::new(mesh.n_edges());
    let mut z2 = Vec::with_capacity(basis.z2.len());
    for e in basis.z2 {
        forest.add_fundamental_cycle(mesh, e, 1, &mut builder)?;
        z2.push(edges_of(&builder.take()));
    }
    let mut z = Vec::with_capacity(basis.z.len());
    for (order, terms) in basis.z {
        for (e, c) in terms {
            forest.add_fundamental_cycle(mesh, e, c, &mut builder)?;
        }
        z.push(IntegerGenerator {
            order,
            chain: builder.take(),
        });
    }
    z.sort_by_key(|g| g.order);
    Ok((z2, z, h2))
}

/// A kernel vector of ∂₂ (face indices ascending) as a cycle of its
/// component; `None` only for an empty vector, which a kernel basis never
/// holds.
fn face_cycle(mesh: &Mesh, components: &Components, faces: Vec<(u32, i64)>) -> Option<FaceCycle> {
    let first = FaceId::new(faces.first()?.0 as usize);
    Some(FaceCycle {
        component: components.of_vertex(mesh.origin(mesh.face_halfedge(first))),
        faces: faces
            .into_iter()
            .map(|(f, c)| (FaceId::new(f as usize), c))
            .collect(),
    })
}

/// The edges with odd coefficient: the chain mod 2.
fn edges_of(chain: &[(EdgeId, i64)]) -> Vec<EdgeId> {
    chain
        .iter()
        .filter(|(_, c)| c % 2 != 0)
        .map(|&(e, _)| e)
        .collect()
}

/// One class per closed component (no free edge) with faces, over Z only
/// where the component is orientable: on a manifold, a basis of ker ∂₂.
fn fundamental_classes(
    mesh: &Mesh,
    components: &Components,
    colour: &[u8],
    orientable: &[bool],
) -> H2Basis {
    let component_of = |f: FaceId| components.of_vertex(mesh.origin(mesh.face_halfedge(f)));
    let mut bordered = vec![false; components.count()];
    for h in mesh.halfedges().filter(|&h| mesh.is_boundary(h)) {
        bordered[components.of_vertex(mesh.origin(h))] = true;
    }
    let mut faces: Vec<Vec<FaceId>> = vec![Vec::new(); components.count()];
    for f in mesh.faces() {
        faces[component_of(f)].push(f);
    }
    let mut basis = H2Basis::default();
    for (component, faces) in faces.into_iter().enumerate() {
        if bordered[component] || faces.is_empty() {
            continue;
        }
        if orientable[component] {
            basis.z.push(FaceCycle {
                component,
                faces: faces
                    .iter()
                    .map(|&f| (f, if colour[f.index()] == 0 { 1 } else { -1 }))
                    .collect(),
            });
        }
        basis.z2.push(FaceCycle {
            component,
            faces: faces.into_iter().map(|f| (f, 1)).collect(),
        });
    }
    basis
}

/// The `generators` object of `chimesh info --json --generators`: cycles
/// as lists of the file's vertex ids (see the README).
#[derive(Clone, Debug)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct GeneratorsJson {
    /// How the integer part was computed.
    pub method: GeneratorMethod,
    /// Each cycle as its edges `[u, v]`, u < v.
    pub z2: Vec<Vec<[u32; 2]>>,
    /// Generators of H₁ over Z, with their orders.
    pub z: Vec<IntegerJson>,
    /// The H₂ basis.
    pub h2: H2Json,
}

/// One integer generator in JSON.
#[derive(Clone, Debug)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct IntegerJson {
    /// Its order: 0 for infinite.
    pub order: u128,
    /// `[u, v, c]`: coefficient c on the edge oriented u → v.
    pub edges: Vec<(u32, u32, i64)>,
}

/// H₂'s basis: over Z/2 each class its faces, over Z its `[face, c]`.
#[derive(Clone, Debug)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct H2Json {
    /// Z/2 cycles, as face lists.
    pub z2: Vec<FaceCycleJson<u32>>,
    /// Integer cycles, as (face, coefficient) lists.
    pub z: Vec<FaceCycleJson<(u32, i64)>>,
}

/// A cycle in JSON: its component and its faces.
#[derive(Clone, Debug)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct FaceCycleJson<T> {
    /// The component it lies in.
    pub component: usize,
    /// Its faces (with coefficients for integer cycles), by id.
    pub faces: Vec<T>,
}

impl Generators {
    /// The JSON form, vertex ids as in `mesh`.
    pub fn to_json(&self, mesh: &Mesh) -> GeneratorsJson {
        let ends = |e: EdgeId| {
            let (a, b) = mesh.edge_vertices(e);
            [a.min(b).index() as u32, a.max(b).index() as u32]
        };
        GeneratorsJson {
            method: self.method,
            z2: self
                .z2
                .iter()
                .map(|c| c.iter().map(|&e| ends(e)).collect())
                .collect(),
            z: self
                .z
                .iter()
                .map(|g| IntegerJson {
                    order: g.order,
                    edges: g
                        .chain
                        .iter()
                        .map(|&(e, c)| {
                            let [u, v] = ends(e);
                            (u, v, c)
                        })
                        .collect(),
                })
                .collect(),
            h2: H2Json {
                z2: cycles_json(&self.h2.z2, |f, _| f),
                z: cycles_json(&self.h2.z, |f, c| (f, c)),
            },
        }
    }
}

/// Each cycle's faces as file ids, each term through `term`.
fn cycles_json<T>(cycles: &[FaceCycle], term: impl Fn(u32, i64) -> T) -> Vec<FaceCycleJson<T>> {
    cycles
        .iter()
        .map(|c| FaceCycleJson {
            component: c.component,
            faces: c
                .faces
                .iter()
                .map(|&(f, k)| term(f.index() as u32, k))
                .collect(),
        })
        .collect()
}

#[cfg(test)]
mod tests;
