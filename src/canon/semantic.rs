//! What a document's columns *mean*, whatever format stored them: the view
//! `diff` compares through, so that a normal carried from PLY `nx ny nz` to
//! OBJ `vn` is the same normal. The io crosswalk ([`CROSSWALK`]) is the one
//! table of which PLY properties hold which meaning; OBJ's `vn`, `vt` and
//! `v … r g b` map to the same three. Values are put in one representation: normals and
//! texture coordinates as their f64 values, colours as fractions of full
//! intensity (uchar / 255, ushort / 65535, floats as they are), compared at
//! the resolution of the coarser side. Everything else stays the column
//! `canon` prints.

use super::text::float_text;
use super::{Column, MeshTable};
use crate::io::attributes::{
    as_written, full_scale, scalar_group, CornerPool, Element, PropertyData, PropertyKind, Scalar,
    Semantic as Meaning, CROSSWALK,
};
use crate::io::obj::{VertexColors, NO_INDEX};
use crate::io::Document;
use crate::FaceList;

/// A document as `diff` sees it: semantic columns in place of the stored
/// ones they came from, and the colour resolution of each side.
#[derive(Clone, Debug)]
pub struct SemanticView {
    /// The file's table with semantic columns (`normal`, `color`, `texcoord`) in place of the stored ones.
    pub table: MeshTable,
    /// Steps per unit of the colour channels (255 for uchar), `None` for floats.
    pub color_steps: Option<f64>,
    /// Positions declared `float` (f32) in the file: OBJ written from them
    /// carries the f32's shortest digits, which read back as other f64s.
    pub f32_positions: bool,
}

impl SemanticView {
    /// The view of a read file.
    pub fn of(doc: &Document) -> SemanticView {
        let mut view = SemanticView {
            table: MeshTable::from_document(doc),
            color_steps: None,
            f32_positions: false,
        };
        let vertex = doc.attributes.elements.iter().find(|e| e.holds_positions());
        if let Some(e) = vertex {
            // OBJ colours are the fractions their lines held, not steps.
            view.ply_vertex(e, !doc.extras.obj.colored.is_empty());
            view.f32_positions = e.properties.iter().all(|p| {
                !matches!(p.data, PropertyData::Position(_))
                    || matches!(p.kind, PropertyKind::Scalar(t) if t.scalar == Scalar::F32)
            });
        }
        if let Some(e) = doc.attributes.elements.iter().find(|e| e.holds_faces()) {
            ply_corners(&mut view.table, e, &doc.faces);
        }
        obj_semantics(&mut view.table, doc);
        view
    }

    /// Each meaning's first complete group of scalar vertex properties
    /// becomes one column in place of the group's own.
    fn ply_vertex(&mut self, e: &Element, obj_colors: bool) {
        for row in &CROSSWALK {
            let meaning = row.semantic;
            if obj_colors && meaning == Meaning::Color {
                continue;
            }
            let found = row
                .ply
                .iter()
                .find_map(|g| scalar_group(e, g).map(|c| (*g, c)));
            let Some((names, cols)) = found else { continue };
            let scale = match meaning {
                Meaning::Color => full_scale(cols[0].scalar()),
                _ => 1.0,
            };
            if meaning == Meaning::Color && scale > 1.0 {
                self.color_steps = Some(scale);
            }
            let values = (0..cols[0].len())
                .map(|i| {
                    join(
                        cols.iter()
                            .map(|c| as_written(c.get_f64(i), c.scalar()) / scale),
                    )
                })
                .collect();
            let t = &mut self.table;
            t.vertex_columns
                .retain(|c| !names.contains(&c.name.as_str()));
            t.vertex_columns
                .push(semantic(meaning, names.len(), values));
        }
    }
}

fn join(values: impl Iterator<Item = f64>) -> String {
    values.map(float_text).collect::<Vec<_>>().join(" ")
}

/// A semantic column: its type says what it is and how many channels,
/// never how a format stored it.
fn semantic(meaning: Meaning, channels: usize, values: Vec<String>) -> Column {
    let type_name = match (meaning, channels) {
        (Meaning::Normal, _) => "xyz",
        (Meaning::Color, 4) => "rgba",
        (Meaning::Color, _) => "rgb",
        (Meaning::Texcoord, _) => "uv",
    };
    Column {
        name: meaning.name().into(),
        type_name: type_name.into(),
        values,
    }
}

/// MeshLab's per-corner face list (u v per corner, or an empty list) as
/// a corner column.
fn ply_corners(table: &mut MeshTable, e: &Element, faces: &FaceList) {
    for row in &CROSSWALK {
        let Some(p) = row.ply_corner_list.and_then(|name| e.property(name)) else {
            continue;
        };
        let PropertyData::List { offsets, values } = &p.data else {
            continue;
        };
        let Some(pool) = CornerPool::from_corner_list(offsets, values, faces, 2) else {
            continue;
        };
        table.face_columns.retain(|c| c.name != p.name);
        table
            .corner_columns
            .push(semantic(row.semantic, 2, pool_values(&pool, 2)));
    }
}

/// Each corner's pool entry, its first `channels` channels (0 past the
/// pool's own): `-` for a corner without one, `#r?` for one past the pool.
fn pool_values(pool: &CornerPool, channels: usize) -> Vec<String> {
    pool.index
        .iter()
        .map(|&r| match r {
            NO_INDEX => "-".into(),
            r if (r as usize) < pool.len() => {
                join((0..channels).map(|k| pool.value(r, k).unwrap_or(0.0)))
            }
            r => format!("#{r}?"),
        })
        .collect()
}

/// OBJ colours, and the per-corner pools (`vn`, `vt`) per vertex where
/// every corner of a vertex agrees (per corner otherwise), in place of
/// `canon`'s OBJ columns.
fn obj_semantics(table: &mut MeshTable, doc: &Document) {
    let (obj, faces) = (&doc.extras.obj, &doc.faces);
    let n = table.positions.len();
    let colors = VertexColors::of(doc).filter(|_| !obj.colored.is_empty());
    if let Some(c) = colors {
        table
            .vertex_columns
            .retain(|c| !c.type_name.starts_with("obj rgb"));
        let channels = c.channels.len();
        let values: Vec<String> = (0..n)
            .map(|i| match c.has(i) {
                true => join((0..channels).map(|k| c.fraction(k, i))),
                false => "-".into(),
            })
            .collect();
        table
            .vertex_columns
            .push(semantic(Meaning::Color, channels, values));
    }
    let pools = [
        (Meaning::Normal, "obj normal", 3),
        (Meaning::Texcoord, "obj texcoord", 2),
    ];
    for (meaning, stored, channels) in pools {
        let Some(pool) = doc.attributes.corner(meaning) else {
            continue;
        };
        if pool.index.is_empty() {
            continue;
        }
        table.corner_columns.retain(|c| c.type_name != stored);
        let values = pool_values(pool, channels);
        match per_vertex(faces, &values, n) {
            Some(v) => table.vertex_columns.push(semantic(meaning, channels, v)),
            None => table
                .corner_columns
                .push(semantic(meaning, channels, values)),
        }
    }
}

/// One value per vertex from per-corner values when no two corners of a
/// vertex disagree (corners without a value, `-`, say nothing).
fn per_vertex(faces: &FaceList, corner: &[String], n: usize) -> Option<Vec<String>> {
    let mut out: Vec<Option<&String>> = vec![None; n];
    for (&v, value) in faces.indices().iter().zip(corner) {
        let slot = out.get_mut(v as usize)?;
        match slot {
            _ if value == "-" => {}
            None => *slot = Some(value),
            Some(old) if *old != value => return None,
            Some(_) => {}
        }
    }
    Some(
        out.into_iter()
            .map(|v| v.map_or_else(|| "-".into(), Clone::clone))
            .collect(),
    )
}

/// Makes two views comparable: a meaning per vertex on one side and per
/// corner on the other is compared per corner; colours at the resolution
/// of the coarser side (an OBJ fraction against a PLY uchar: to 1/255).
pub fn align(a: &mut SemanticView, b: &mut SemanticView) {
    for row in &CROSSWALK {
        let name = row.semantic.name();
        spread_to_corners(&mut a.table, &b.table, name);
        spread_to_corners(&mut b.table, &a.table, name);
    }
    let steps = match (a.color_steps, b.color_steps) {
        (Some(x), Some(y)) => Some(x.min(y)),
        (x, y) => x.or(y),
    };
    if let Some(steps) = steps {
        quantize_colors(&mut a.table, steps);
        quantize_colors(&mut b.table, steps);
    }
    // Positions too are compared at the coarser side's resolution.
    if a.f32_positions || b.f32_positions {
        for t in [&mut a.table, &mut b.table] {
            t.positions
                .iter_mut()
                .for_each(|p| *p = p.as_vec3().as_dvec3());
        }
    }
}

/// Turns `t`'s vertex column `name` into a corner column if `other` holds
/// `name` per corner only.
fn spread_to_corners(t: &mut MeshTable, other: &MeshTable, name: &str) {
    let per_corner = |x: &MeshTable| x.corner_columns.iter().any(|c| c.name == name);
    let per_vertex = |x: &MeshTable| x.vertex_columns.iter().any(|c| c.name == name);
    let only_per_vertex = |x: &MeshTable| per_vertex(x) && !per_corner(x);
    let only_per_corner = |x: &MeshTable| per_corner(x) && !per_vertex(x);
    if !only_per_vertex(t) || !only_per_corner(other) {
        return;
    }
    let Some(k) = t.vertex_columns.iter().position(|c| c.name == name) else {
        return;
    };
    let column = t.vertex_columns.remove(k);
    let values = t
        .faces
        .indices()
        .iter()
        .map(|&v| {
            column
                .values
                .get(v as usize)
                .cloned()
                .unwrap_or_else(|| "-".into())
        })
        .collect();
    t.corner_columns.push(Column { values, ..column });
}

/// Colour channels as whole steps of `steps` per unit.
fn quantize_colors(t: &mut MeshTable, steps: f64) {
    for c in t.vertex_columns.iter_mut().filter(|c| c.name == "color") {
        for v in &mut c.values {
            let q: Option<Vec<String>> = v
                .split(' ')
                .map(|x| {
                    x.parse::<f64>()
                        .ok()
                        .map(|x| float_text((x * steps).round()))
                })
                .collect();
            if let Some(q) = q {
                *v = q.join(" ");
            }
        }
    }
}
