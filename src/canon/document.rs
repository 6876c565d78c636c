//! A file's [`Document`] as a [`MeshTable`]: every property besides
//! positions and corner indices becomes a column of value texts.

use std::fmt::Write as _;

use super::text::float_text;
use super::{Column, MeshTable};
use crate::io::attributes::{
    Column as Values, CornerPool, Element, PropertyData, PropertyKind, Semantic,
};
use crate::io::obj::{VertexColors, NO_INDEX};
use crate::io::{Document, FaceGroups};
use crate::Mesh;

/// The canonical text of a read file, with a counts-and-topology header.
///
/// ```
/// let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
/// let doc = chimesh::io::read_bytes(text.as_bytes(), "t.obj", None)?;
/// let canon = chimesh::canon::document_text(&doc, chimesh::canon::DEFAULT_PRECISION);
/// assert!(canon.contains("euler_characteristic: 1"));
/// # Ok::<(), chimesh::io::IoError>(())
/// ```
pub fn document_text(doc: &Document, precision: u32) -> String {
    let table = MeshTable::from_document(doc);
    let mut lines = counts(doc.positions.len(), doc.faces.len());
    match doc.to_mesh() {
        Ok(mesh) => lines.extend(topology_lines(&mesh)),
        Err(e) => lines.push(("topology".into(), format!("unavailable: {e}"))),
    }
    super::canonical_text(&super::canonicalize(&table, precision), &lines)
}

/// The canonical text of a half-edge mesh's positions and faces, with the
/// same header as [`document_text`]: equal to the text of the mesh written
/// to a file and read back. (The mesh's [`MeshData`](crate::mesh::MeshData)
/// is not part of it: no file format carries it in general.)
///
/// ```
/// use chimesh::{FaceList, Mesh};
/// use glam::DVec3;
///
/// let square = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)];
/// let positions: Vec<DVec3> = square.iter().map(|&(x, y)| DVec3::new(x, y, 0.0)).collect();
/// // The same two triangles, listed in another order and rotated.
/// let a = Mesh::from_faces(positions.clone(), &FaceList::from_triangles(&[[0, 1, 2], [0, 2, 3]]))?;
/// let b = Mesh::from_faces(positions, &FaceList::from_triangles(&[[3, 0, 2], [1, 2, 0]]))?;
/// let text = chimesh::canon::mesh_text(&a, chimesh::canon::DEFAULT_PRECISION);
/// assert_eq!(text, chimesh::canon::mesh_text(&b, chimesh::canon::DEFAULT_PRECISION));
/// # Ok::<(), chimesh::mesh::BuildError>(())
/// ```
pub fn mesh_text(mesh: &Mesh, precision: u32) -> String {
    let table = MeshTable {
        positions: mesh.positions().to_vec(),
        faces: mesh.to_face_list(),
        ..MeshTable::default()
    };
    let mut lines = counts(mesh.n_vertices(), mesh.n_faces());
    lines.extend(topology_lines(mesh));
    super::canonical_text(&super::canonicalize(&table, precision), &lines)
}

/// The header's first lines: element counts as the file has them.
fn counts(vertices: usize, faces: usize) -> Vec<(String, String)> {
    vec![
        ("vertices".to_string(), vertices.to_string()),
        ("faces".to_string(), faces.to_string()),
    ]
}

/// The header's topology lines, from the report of `mesh`.
fn topology_lines(mesh: &Mesh) -> Vec<(String, String)> {
    let t = crate::topology::report(mesh);
    let opt = |v: Option<String>| v.unwrap_or_else(|| "n/a".into());
    vec![
        ("edges".into(), t.edges.to_string()),
        (
            "euler_characteristic".into(),
            t.euler_characteristic.to_string(),
        ),
        ("components".into(), t.components.to_string()),
        ("boundary_loops".into(), t.boundary_loops.to_string()),
        ("manifold".into(), t.manifold.to_string()),
        (
            "orientable".into(),
            opt(t.orientable.map(|o| o.to_string())),
        ),
        ("surface".into(), opt(t.surface.map(|s| s.join("; ")))),
        ("homology_z".into(), t.homology_z.join(", ")),
    ]
}

impl MeshTable {
    /// The table of a read file.
    pub fn from_document(doc: &Document) -> MeshTable {
        let mut table = MeshTable {
            positions: doc.positions.clone(),
            faces: doc.faces.clone(),
            ..MeshTable::default()
        };
        for element in &doc.attributes.elements {
            if element.holds_positions() {
                table.vertex_columns.extend(element_columns(element));
            } else if element.holds_faces() {
                table.face_columns.extend(element_columns(element));
            } else {
                table.notes.push(format!(
                    "element {} ({}) with {}",
                    element.name,
                    element.count,
                    property_names(element)
                ));
            }
        }
        // A strip's triangles are faces like any other (a file of strips
        // equals its conversion to faces); only per-strip properties remain.
        if let Some(rest) = doc.extras.ply.strips.as_ref().map(|s| &s.rest) {
            if !rest.properties.is_empty() {
                table.notes.push(format!(
                    "element {} ({}) with {}",
                    rest.name,
                    rest.count,
                    property_names(rest)
                ));
            }
        }
        group_column(&mut table, doc);
        add_obj_columns(&mut table, doc);
        table
    }
}

fn property_names(element: &Element) -> String {
    let names: Vec<String> = element
        .properties
        .iter()
        .map(|p| format!("{} ({})", p.name, kind_name(&p.kind)))
        .collect();
    names.join(", ")
}

fn kind_name(kind: &PropertyKind) -> String {
    match kind {
        PropertyKind::Scalar(t) => t.as_str().to_string(),
        PropertyKind::List { count, item } => format!("list {} {}", count.as_str(), item.as_str()),
    }
}

fn value_text(values: &Values, i: usize) -> String {
    let x = values.get_f64(i);
    if matches!(values, Values::F32(_) | Values::F64(_)) {
        float_text(x)
    } else {
        format!("{x}")
    }
}

fn element_columns(element: &Element) -> Vec<Column> {
    element
        .properties
        .iter()
        .filter_map(|p| {
            let values: Vec<String> = match &p.data {
                PropertyData::Scalar(col) => (0..col.len()).map(|i| value_text(col, i)).collect(),
                PropertyData::List { offsets, values } => offsets
                    .windows(2)
                    .map(|w| {
                        (w[0] as usize..w[1] as usize)
                            .map(|i| value_text(values, i))
                            .collect::<Vec<_>>()
                            .join(" ")
                    })
                    .collect(),
                // Per-corner pools are corner columns (`add_obj_columns`).
                PropertyData::Position(_) | PropertyData::FaceIndices | PropertyData::Corner(_) => {
                    return None
                }
            };
            Some(Column {
                name: p.name.clone(),
                type_name: kind_name(&p.kind),
                values,
            })
        })
        .collect()
}

/// The table's vertex colours of an OBJ document as its `v` lines held
/// them: one `color (obj rgb|rgba)` column of fractions, `-` on plain lines.
fn obj_color_column(table: &mut MeshTable, doc: &Document) {
    let Some(c) = VertexColors::of(doc).filter(|_| !doc.extras.obj.colored.is_empty()) else {
        return;
    };
    table
        .vertex_columns
        .retain(|col| !c.names.contains(&col.name.as_str()));
    let values = (0..table.positions.len())
        .map(|i| match c.has(i) {
            true => (0..c.channels.len())
                .map(|k| float_text(c.fraction(k, i)))
                .collect::<Vec<_>>()
                .join(" "),
            false => "-".into(),
        })
        .collect();
    let type_name = if c.channels.len() == 4 {
        "obj rgba"
    } else {
        "obj rgb"
    };
    table.vertex_columns.push(Column {
        name: "color".into(),
        type_name: type_name.into(),
        values,
    });
}

/// The face groups, whichever format named them (STL solids, OBJ `g`):
/// one `group (name)` column, `-` for a face in none.
fn group_column(table: &mut MeshTable, doc: &Document) {
    let groups = FaceGroups::of(doc);
    if groups.is_empty() {
        return;
    }
    let values = (0..doc.faces.len())
        .map(|f| groups.name(f).unwrap_or("-").to_string())
        .collect();
    table.face_columns.push(Column {
        name: "group".into(),
        type_name: "name".into(),
        values,
    });
}

fn add_obj_columns(table: &mut MeshTable, doc: &Document) {
    let obj = &doc.extras.obj;
    obj_color_column(table, doc);
    // Corner attributes by value, not index: indices depend on file order.
    let pools = [
        (Semantic::Texcoord, "vt", "obj texcoord"),
        (Semantic::Normal, "vn", "obj normal"),
    ];
    for (semantic, name, type_name) in pools {
        let Some(pool) = doc.attributes.corner(semantic) else {
            continue;
        };
        if pool.index.is_empty() {
            continue;
        }
        // A `vt` line's own count of numbers (the normal pool has none).
        let dims = |r: u32| match semantic {
            Semantic::Texcoord => obj.texcoord_dims.get(r as usize).map(|&d| usize::from(d)),
            _ => None,
        };
        let values = pool
            .index
            .iter()
            .map(|&r| entry_text(pool, r, dims(r)))
            .collect();
        table.corner_columns.push(Column {
            name: name.into(),
            type_name: type_name.into(),
            values,
        });
    }
    if !obj.face_states.is_empty() {
        let values: Vec<String> = obj
            .face_states
            .iter()
            .map(|&s| {
                obj.states.get(s as usize).map_or_else(String::new, |st| {
                    let mut out = String::new();
                    // `g` is the group column.
                    for (key, v) in [
                        ("o", &st.object),
                        ("s", &st.smoothing),
                        ("usemtl", &st.material),
                    ] {
                        if let Some(v) = v {
                            let _ =
                                write!(out, "{}{key}={v}", if out.is_empty() { "" } else { ";" });
                        }
                    }
                    if out.is_empty() {
                        "-".into()
                    } else {
                        out
                    }
                })
            })
            .collect();
        // Faces with groups alone have nothing more to say.
        if values.iter().any(|v| v != "-") {
            table.face_columns.push(Column {
                name: "state".into(),
                type_name: "obj o/s/usemtl".into(),
                values,
            });
        }
    }
    for lib in &obj.mtllibs {
        table.notes.push(format!("mtllib {lib}"));
    }
    if !obj.lines.is_empty() {
        table
            .notes
            .push(format!("{} obj polylines (l)", obj.lines.len()));
    }
}

/// Pool entry `r`'s first `dims` channels (all without), comma-separated:
/// `-` for no entry, `#r?` for one past the pool.
fn entry_text(pool: &CornerPool, r: u32, dims: Option<usize>) -> String {
    if r == NO_INDEX {
        return "-".into();
    }
    if r as usize >= pool.len() {
        return format!("#{r}?");
    }
    let n = dims.unwrap_or(pool.pool.len()).min(pool.pool.len());
    pool.pool[..n]
        .iter()
        .map(|c| float_text(c.get_f64(r as usize)))
        .collect::<Vec<_>>()
        .join(",")
}
