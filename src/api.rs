//! One call per common job, re-exported at the crate root: read and write a
//! mesh file, its canonical text, its topology and homology, the advancing
//! front on a domain, the glued surfaces. Each is a few lines over the
//! modules' own entry points (which take more options), and each fails with
//! the one [`Error`].

use std::path::Path;

use crate::front::{self, Domain, MeshOptions, Pslg, PslgKind, PslgOptions, PslgWarning};
use crate::io::{self, Document, Format, Input, ReadOptions, Warning, WriteReport};
use crate::surface::{self, SurfaceKind, SurfaceOptions, Word};
use crate::topology::{self, Components, Homology, TopologyReport};
use crate::{canon, Error, Mesh};

/// A mesh read from a file, and the quirks read past on the way.
#[derive(Clone, Debug)]
#[non_exhaustive]
pub struct ReadMesh {
    /// The half-edge mesh of the file's positions and faces.
    pub mesh: Mesh,
    /// What the reader tolerated (a missing `.mtl`, unknown OBJ
    /// statements, …), one per kind; empty for a clean file.
    pub warnings: Vec<Warning>,
}

/// Reads the mesh file at `path` leniently: [`read_mesh_with`] and the
/// default [`ReadOptions`].
///
/// # Errors
/// As [`read_mesh_with`].
pub fn read_mesh(path: impl AsRef<Path>) -> Result<ReadMesh, Error> {
    read_mesh_with(path, &ReadOptions::default())
}

/// Reads the PLY, OBJ, OFF or STL file at `path` (gzipped or not; the
/// format from the extension, else from the bytes) and builds its mesh.
/// Quirks are [`ReadMesh::warnings`], or errors when `options` are strict.
/// Everything but positions and faces (normals, colours, texture
/// coordinates, PLY's other elements) is left out: [`io::read_with`] keeps
/// it in a [`Document`].
///
/// # Errors
/// [`Error::Io`] naming the file and the line or byte where reading
/// failed, or where the face that cannot be built is.
pub fn read_mesh_with(path: impl AsRef<Path>, options: &ReadOptions) -> Result<ReadMesh, Error> {
    let path = path.as_ref();
    let mut doc = io::read_with(path, options)?;
    let mesh = doc
        .to_mesh()
        .map_err(|e| io::placed(&Input::from(path), e))?;
    Ok(ReadMesh {
        mesh,
        warnings: std::mem::take(&mut doc.warnings),
    })
}

/// Writes `mesh`'s positions and faces to `path`, atomically, in the format
/// its extension names (`.ply` binary little-endian, `.obj`, `.off`,
/// `.stl` binary; gzipped under a further `.gz`). The report names what the
/// format could not carry ([`WriteReport::dropped`]) or carried in another
/// form ([`WriteReport::converted`]); a mesh's own
/// [`MeshData`](crate::mesh::MeshData) (constraint edges, markers, regions)
/// is never written, and is named under `dropped` when it is not empty.
///
/// # Errors
/// [`Error::UnknownExtension`] for any other name; [`Error::Io`] when the
/// file cannot be written or the format cannot hold the mesh.
pub fn write_mesh(mesh: &Mesh, path: impl AsRef<Path>) -> Result<WriteReport, Error> {
    let path = path.as_ref();
    let format = Format::from_path(path).ok_or_else(|| Error::UnknownExtension {
        path: path.to_path_buf(),
    })?;
    let mut report = io::write(path, &Document::from_mesh(mesh), format)?;
    if !mesh.data().is_empty() {
        report.dropped.push(
            "the mesh's element data (constraint edges, markers, regions): write_mesh writes positions and faces"
                .to_string(),
        );
    }
    Ok(report)
}

/// The canonical text of `mesh` (see [`canon`]): the same text whatever
/// order its vertices and faces are in, so a snapshot of it tests a
/// pipeline's result and not its order. Vertices are sorted at
/// [`canon::DEFAULT_PRECISION`] significant digits.
pub fn canonical_text(mesh: &Mesh) -> String {
    canon::mesh_text(mesh, canon::DEFAULT_PRECISION)
}

/// `chimesh info`'s report of `mesh`: counts, defects, components,
/// boundary, orientability, the surface's name, Betti numbers and the
/// homology groups as text ([`topology::report`]).
pub fn topology_report(mesh: &Mesh) -> TopologyReport {
    topology::report(mesh)
}

/// H₀, H₁ and H₂ of `mesh`'s cell complex over the integers, torsion
/// included, computed exactly from its boundary matrices (any complex,
/// manifold or not).
///
/// # Errors
/// [`Error::Homology`] if the elimination overflows 128-bit arithmetic
/// (never seen; [`topology_report`] then still gives the Betti numbers).
pub fn homology(mesh: &Mesh) -> Result<Homology, Error> {
    Ok(topology::homology::exact(mesh, &Components::of(mesh))?)
}

/// The advancing-front triangulation of `domain` with target edge length
/// `h`, in the z = 0 plane, with the default [`MeshOptions`] (cleanup of
/// thin triangles on, no smoothing, no memory budget). Its vertices start
/// with the discretized boundary, loop by loop.
///
/// # Errors
/// [`Error::Mesh`] when `h` is refused (not positive, larger than the
/// domain, too fine for its coordinates) or the front cannot finish.
pub fn mesh_domain(domain: &Domain, h: f64) -> Result<Mesh, Error> {
    Ok(front::mesh_polygon(domain, &MeshOptions::new(h))?.mesh)
}

/// A planar straight-line graph's mesh and what was repaired in its input.
#[derive(Clone, Debug)]
#[non_exhaustive]
pub struct MeshedFile {
    /// The triangulation; its [`MeshData`](crate::mesh::MeshData) holds the
    /// constraint edges, boundary markers and each face's region.
    pub mesh: Mesh,
    /// Duplicate vertices merged, crossings split, input outside every
    /// meshed area, … in the order found.
    pub warnings: Vec<PslgWarning>,
}

/// Meshes Triangle's `.poly` file (segments, holes, regions with area
/// limits) or `.node` file (its convex hull) at `path` with target edge
/// length `h`, repairing what can be repaired (see [`MeshedFile::warnings`]).
///
/// # Errors
/// [`Error::Domain`] naming the file and line of a malformed input;
/// [`Error::Pslg`] when `h` is refused or the front cannot finish.
pub fn mesh_file(path: impl AsRef<Path>, h: f64) -> Result<MeshedFile, Error> {
    let (graph, kind) = Pslg::read(path.as_ref())?;
    let mut options = PslgOptions::new(h);
    options.convex_hull = kind == PslgKind::PointSet;
    let out = front::mesh_pslg(&graph, &options)?;
    Ok(MeshedFile {
        mesh: out.out.mesh,
        warnings: out.warnings,
    })
}

/// The unit square meshed at target edge length `h` and glued into `kind`
/// (disk, cylinder, Möbius band, torus, Klein bottle, RP², sphere),
/// embedded in R³. `"torus".parse()` gives a kind.
///
/// # Errors
/// [`Error::Surface`] when `h` is below [`surface::MIN_H`] or not finite,
/// or too coarse to glue simplicially (the message names the largest `h`
/// that works).
pub fn glue(kind: SurfaceKind, h: f64) -> Result<Mesh, Error> {
    Ok(surface::build(kind, &SurfaceOptions::default().h(h))?.mesh)
}

/// The surface of a polygon word (`"abAB"` a torus, `"aa"` RP²,
/// `"abABcdCD"` genus 2; lowercase and uppercase are a letter and its
/// inverse), its polygon meshed at target edge length `h` and glued; the
/// mesh is flat (the polygon's plane), one vertex per glued class.
///
/// # Errors
/// [`Error::Word`] for a word that does not parse; [`Error::Surface`] as
/// for [`glue`].
pub fn glue_word(word: &str, h: f64) -> Result<Mesh, Error> {
    let word = Word::parse(word)?;
    Ok(surface::build_word(&word, h)?.mesh)
}

mod info;
mod pslg;
#[cfg(feature = "serde")]
pub use info::with_warnings;
pub use info::{info, info_generators, info_triangles, mesh_diameter, GeneratorsError, Info};
pub use pslg::pslg_document;

#[cfg(test)]
mod tests;
