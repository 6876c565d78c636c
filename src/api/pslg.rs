//! The mesh of a planar straight-line graph as a document: what `chimesh
//! mesh -o out.ply` writes and what the Python package's `chimesh.mesh`
//! returns, built in one place.

use crate::front::TriangleFiles;
use crate::io::attributes::{
    Column, Element, Property, PropertyData, PropertyKind, Scalar, TypeName,
};
use crate::io::Document;
use crate::Mesh;

/// The mesh of a PSLG as a document whose PLY form carries what Triangle's
/// files do: a vertex property `marker`, a face property `region` (the
/// regional attribute, when the domain has regions) and an `edge` element
/// of the segments (`vertex1 vertex2 marker`). Formats without properties
/// name them under `dropped:`.
///
/// ```
/// use chimesh::front::{self, Pslg, PslgOptions, TriangleFiles};
///
/// let square = Pslg::from_domain(&chimesh::Domain::builtin("square", 0.25)?);
/// let out = front::mesh_pslg(&square, &PslgOptions::new(0.25))?;
/// let doc = chimesh::pslg_document(&out.out.mesh, &TriangleFiles::new(&out, square.base));
/// let vertex = doc.attributes.element("vertex").expect("a vertex element");
/// assert!(vertex.property("marker").is_some());
/// assert!(doc.attributes.element("edge").is_some());
/// # Ok::<(), chimesh::Error>(())
/// ```
pub fn pslg_document(mesh: &Mesh, files: &TriangleFiles) -> Document {
    let scalar = |name: &str, column: Column| Property {
        name: name.into(),
        kind: PropertyKind::Scalar(TypeName::new(column.scalar())),
        data: PropertyData::Scalar(column),
    };
    // Markers are Triangle's ints: PLY `int` when they fit, else `double`
    // (exact to 2^53) rather than a clamped value.
    let markers_column = |m: Vec<i64>| match m.iter().map(|&v| i32::try_from(v)).collect() {
        Ok(ints) => Column::I32(ints),
        Err(_) => Column::F64(m.into_iter().map(|v| v as f64).collect()),
    };
    let axis = |name: &str, a| Property {
        name: name.into(),
        kind: PropertyKind::Scalar(TypeName::new(Scalar::F64)),
        data: PropertyData::Position(a),
    };
    let mut vertex = Element {
        name: "vertex".into(),
        count: 0,
        properties: vec![axis("x", 0), axis("y", 1), axis("z", 2)],
    };
    let markers = markers_column(files.vertex_markers());
    vertex.properties.push(scalar("marker", markers));
    let mut face = Element {
        name: "face".into(),
        count: 0,
        properties: vec![Property {
            name: "vertex_indices".into(),
            kind: PropertyKind::List {
                count: TypeName::new(Scalar::U8),
                item: TypeName::new(Scalar::I32),
            },
            data: PropertyData::FaceIndices,
        }],
    };
    if let Some(attributes) = files.face_attributes() {
        face.properties
            .push(scalar("region", Column::F64(attributes)));
    }
    let segments = files.segments();
    let end = |k: usize| Column::I32(segments.iter().map(|(v, _)| v[k] as i32).collect());
    let edge = Element {
        name: "edge".into(),
        count: segments.len(),
        properties: vec![
            scalar("vertex1", end(0)),
            scalar("vertex2", end(1)),
            scalar(
                "marker",
                markers_column(segments.iter().map(|s| s.1).collect()),
            ),
        ],
    };
    let mut doc = Document::from_mesh(mesh);
    doc.attributes.elements = vec![vertex, face, edge];
    doc
}
