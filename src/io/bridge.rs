//! Carrying data across formats: the policy of which format can hold what
//! where. Every reader fills the one attribute table (per-vertex and
//! per-face columns, per-corner pools); this decides, per target, where
//! each meaning goes: a per-corner normal or texture coordinate on which
//! every corner of a vertex agrees becomes a PLY vertex property, a UV
//! seam MeshLab's per-corner `texcoord` list, PLY vertex normals OBJ
//! per-corner `vn`. Whatever the target cannot hold is named, never lost
//! silently.

use std::borrow::Cow;

use super::attributes::{
    describe, land, scalar_group, Attribute, AttributeTable, Column, CornerPool, Element, Property,
    PropertyData, PropertyKind, Scalar, Semantic, TypeName,
};
use super::obj::{ObjData, VertexColors};
use super::ply::complete_table;
use super::Document;
use crate::FaceList;

/// PLY's vertex texture coordinate names, from the crosswalk.
fn texcoord_names() -> &'static [&'static [&'static str]] {
    Semantic::Texcoord.row().ply
}

/// What a writer of a format with elements and properties (PLY), or of
/// one that reads them through [`Attributes::of`](super::attributes::Attributes::of)
/// (OFF, STL), writes.
pub(crate) struct Tabled<'a> {
    /// The complete table: every OBJ meaning landed under its crosswalk names.
    pub table: Cow<'a, AttributeTable>,
    /// What OBJ data it could not carry.
    pub dropped: Vec<String>,
    /// The header comments: the document's, less the `obj_info` lines
    /// lifted into `obj_info`, and `TextureFile` lines for OBJ textures.
    pub comments: Vec<String>,
    /// PLY's `obj_info` lines.
    pub obj_info: Cow<'a, [String]>,
}

/// [`ply_table`] for a writer that keeps comments (PLY, OFF), and what
/// it converted: tristrips into `faces_as`, OBJ textures into
/// `TextureFile` comments.
pub(crate) fn ply_table_converted<'a>(
    doc: &'a Document,
    faces_as: &str,
) -> (Tabled<'a>, Vec<String>) {
    let mut tabled = ply_table(doc, false);
    if !doc.groups.is_empty() {
        let groups = doc.groups.describe();
        tabled.dropped.push(format!("{groups}: no PLY or OFF form"));
    }
    let mut converted = strips_report(doc, faces_as, &mut tabled.dropped);
    converted.extend(textures_converted(doc));
    (tabled, converted)
}

/// The table to write `doc` with (see [`Tabled`]), for a target that
/// carries face groups (ASCII STL) or not.
pub(crate) fn ply_table(doc: &Document, groups: bool) -> Tabled<'_> {
    let mut out = Tabled {
        table: complete_table(doc),
        dropped: Vec::new(),
        comments: doc.comments.clone(),
        obj_info: Cow::Borrowed(&doc.extras.ply.obj_info),
    };
    // Not read from PLY: no table, or OBJ data beside it (OBJ colours and
    // `w` are table columns), or per-corner pools (PLY's own per-corner
    // list is a list).
    let pools = has_corner_pools(&doc.attributes);
    let not_ply = doc.attributes.is_empty() || !doc.extras.obj.is_empty() || pools;
    if not_ply && doc.extras.ply.is_empty() {
        out.obj_info = Cow::Owned(lift_obj_info(&mut out.comments));
    }
    if doc.extras.obj.is_empty() && !pools {
        return out;
    }
    let Tabled {
        table,
        mut comments,
        obj_info,
        ..
    } = out;
    let mut table = table.into_owned();
    let mut dropped = Vec::new();
    let obj = &doc.extras.obj;
    let [texcoord, normal] = take_corner_pools(&mut table, doc);
    if let Some(vi) = table.elements.iter().position(Element::holds_positions) {
        let vertex = &mut table.elements[vi];
        normals_to_ply(vertex, normal.as_ref(), doc, &mut dropped);
        texcoords_to_ply(&mut table, vi, texcoord.as_ref(), doc, &mut dropped);
    }
    let plain = obj.colored.iter().filter(|&&c| !c).count();
    if plain > 0 {
        dropped.push(format!(
            "the absence of a colour on {plain} plain `v` lines (written as black)"
        ));
    }
    lines_to_ply(&mut table, obj, &mut dropped);
    if !obj.points.is_empty() {
        dropped.push(format!("{} `p` point statements", obj.points.len()));
    }
    comments.extend(textures_to_ply(&mut table, doc));
    states_report(obj, groups, &mut dropped);
    if let Some((_, first)) = obj.unused_states.first() {
        dropped.push(format!(
            "{} OBJ statements naming objects, groups or materials without faces (`{first}`, …)",
            obj.unused_states.len()
        ));
    }
    if let Some(first) = obj.trailing.first() {
        dropped.push(format!(
            "{} OBJ statements after the last face or line (`{first}`, …)",
            obj.trailing.len()
        ));
    }
    if obj.textures.is_empty() {
        for m in &obj.mtllibs {
            dropped.push(format!("material library `{m}`"));
        }
    }
    if !obj.other.is_empty() {
        dropped.push(format!(
            "{} other OBJ statements (e.g. `{}`)",
            obj.other.len(),
            obj.other[0]
        ));
    }
    Tabled {
        table: Cow::Owned(table),
        dropped,
        comments,
        obj_info,
    }
}

/// The OBJ materials whose images a PLY (or OFF) header carries as
/// `TextureFile` comments, for the `converted` report.
pub(crate) fn textures_converted(doc: &Document) -> Vec<String> {
    let n = doc.extras.obj.textures.len();
    match n {
        0 => Vec::new(),
        _ => vec![format!(
            "{n} OBJ material image{} (`map_Kd`) -> `TextureFile` comments",
            if n == 1 { "" } else { "s" }
        )],
    }
}

/// How PLY writes an OBJ comment that held a PLY `obj_info` line.
const OBJ_INFO: &str = "obj_info ";

/// `# obj_info …` comments of a document that did not come from PLY (an
/// OBJ written from a PLY keeps its `obj_info` lines so) become `obj_info`
/// lines again, in order.
fn lift_obj_info(comments: &mut Vec<String>) -> Vec<String> {
    let mut info = Vec::new();
    if !comments.iter().any(|c| c.starts_with(OBJ_INFO)) {
        return info;
    }
    comments.retain(|c| match c.strip_prefix(OBJ_INFO) {
        Some(i) => {
            info.push(i.to_string());
            false
        }
        None => true,
    });
    info
}

/// Names the OBJ states PLY cannot hold. Materials whose images became
/// `TextureFile` comments (and a face `texnumber`) are carried, not dropped.
/// With `groups` (ASCII STL, which writes `g` as solids), states that
/// name a group alone lose nothing.
fn states_report(obj: &ObjData, groups: bool, dropped: &mut Vec<String>) {
    if groups {
        let lost = obj
            .states
            .iter()
            .filter(|s| s.object.is_some() || s.smoothing.is_some() || s.material.is_some())
            .count();
        if lost > 0 {
            dropped.push(format!(
                "OBJ objects, smoothing groups and materials ({lost} states; groups are carried as solids)"
            ));
        }
        return;
    }
    if obj.textures.is_empty() {
        if obj.states.iter().any(|s| *s != Default::default()) {
            dropped.push(format!(
                "OBJ objects, groups, smoothing groups and materials ({} states)",
                obj.states.len() - 1
            ));
        }
        return;
    }
    let lost = obj
        .states
        .iter()
        .filter(|s| s.object.is_some() || s.group.is_some() || s.smoothing.is_some())
        .count();
    if lost > 0 {
        dropped.push(format!(
            "OBJ objects, groups and smoothing groups ({lost} states; materials are carried as `TextureFile` comments)"
        ));
    }
}

/// The `map_Kd` images of the OBJ's materials as MeshLab keeps them in PLY:
/// one `TextureFile` comment per image, and, when faces use more than one,
/// a face `int texnumber` (the image's place among the comments; -1 for a
/// face whose material has no image). An image already named in a
/// `TextureFile` comment is not repeated.
fn textures_to_ply(table: &mut AttributeTable, doc: &Document) -> Vec<String> {
    let obj = &doc.extras.obj;
    let mut files: Vec<&str> = Vec::new();
    for (_, file) in &obj.textures {
        if !files.contains(&file.as_str()) {
            files.push(file);
        }
    }
    // Per state: the image of its material (the last definition wins, as in a viewer).
    let image = |state: &super::obj::ObjState| -> i32 {
        let m = state.material.as_deref();
        obj.textures
            .iter()
            .rev()
            .find(|(name, _)| Some(name.as_str()) == m)
            .and_then(|(_, f)| files.iter().position(|g| g == f))
            .map_or(-1, |i| i as i32)
    };
    let per_state: Vec<i32> = obj.states.iter().map(image).collect();
    let texnumber: Vec<i32> = obj
        .face_states
        .iter()
        .map(|&s| per_state.get(s as usize).copied().unwrap_or(-1))
        .collect();
    let used: std::collections::BTreeSet<i32> =
        texnumber.iter().copied().filter(|&t| t >= 0).collect();
    let face = table.elements.iter_mut().find(|e| e.holds_faces());
    if let (true, Some(face)) = (used.len() > 1, face) {
        if face.property("texnumber").is_none() {
            face.properties.push(Property {
                name: "texnumber".into(),
                kind: PropertyKind::Scalar(TypeName::new(Scalar::I32)),
                data: PropertyData::Scalar(Column::I32(texnumber)),
            });
        }
    }
    let named = |f: &str| {
        doc.comments
            .iter()
            .any(|c| c.strip_prefix(TEXTURE_FILE).map(str::trim) == Some(f))
    };
    files
        .into_iter()
        .filter(|f| !named(f))
        .map(|f| format!("{TEXTURE_FILE}{f}"))
        .collect()
}

/// What the OBJ writer writes besides positions and faces.
pub(crate) struct ObjOut<'a> {
    /// What only OBJ holds.
    pub obj: Cow<'a, ObjData>,
    /// Positions a PLY file stored as `float`: the OBJ writer gives them
    /// the f32's shortest digits (`0.382683`, not the f64 expansion
    /// `0.38268300890922546`, nearly twice as long), which read back as
    /// f64 round to the same f32. (Pools keep their column types.)
    pub f32_positions: bool,
    /// The `vt` pool and the corners' indices into it.
    pub texcoord: Option<Cow<'a, CornerPool>>,
    /// The `vn` pool and the corners' indices into it.
    pub normal: Option<Cow<'a, CornerPool>>,
    /// What OBJ cannot carry.
    pub dropped: Vec<String>,
    /// The material library's text, when PLY `TextureFile` comments became materials.
    pub mtl: Option<String>,
}

/// What to write `doc` as OBJ with (see [`ObjOut`]); `mtl_name` is the
/// name the OBJ's `mtllib` gives a material library written beside it, if
/// the PLY named texture files.
pub(crate) fn obj_data<'a>(doc: &'a Document, mtl_name: Option<&str>) -> ObjOut<'a> {
    let pool = |s| doc.attributes.corner(s).map(Cow::Borrowed);
    let mut out = ObjOut {
        obj: Cow::Borrowed(&doc.extras.obj),
        f32_positions: false,
        texcoord: pool(Semantic::Texcoord),
        normal: pool(Semantic::Normal),
        dropped: Vec::new(),
        mtl: None,
    };
    if doc.attributes.is_empty()
        && doc.extras.ply.is_empty()
        && doc.groups.is_empty()
        && !doc.comments.iter().any(|c| c.starts_with(TEXTURE_FILE))
    {
        return out;
    }
    let mut obj = doc.extras.obj.clone();
    groups_to_obj(doc, &mut obj);
    for e in &doc.attributes.elements {
        if e.holds_positions() {
            out.f32_positions = f32_positions(e);
            vertex_to_obj(e, doc, &mut out);
        } else if e.holds_faces() {
            face_to_obj(e, doc, &mut out);
        } else if e.name == "edge" && obj.lines.is_empty() {
            edges_to_obj(e, &mut obj, &mut out.dropped);
        } else {
            let names: Vec<&str> = e.properties.iter().map(|p| p.name.as_str()).collect();
            out.dropped.push(format!(
                "element `{}` ({} elements; properties {})",
                e.name,
                e.count,
                names.join(", ")
            ));
        }
    }
    // `obj_info` has no OBJ statement; a comment keeps it readable.
    obj.comments.extend(
        doc.extras
            .ply
            .obj_info
            .iter()
            .map(|i| format!("{OBJ_INFO}{i}")),
    );
    out.mtl = texture_files_to_obj(doc, &mut obj, mtl_name, &mut out.dropped);
    out.obj = Cow::Owned(obj);
    out
}

/// The document's face groups (STL solids) as OBJ `g` states, unless
/// the OBJ data has states of its own.
fn groups_to_obj(doc: &Document, obj: &mut ObjData) {
    if doc.groups.is_empty() || !obj.states.is_empty() {
        return;
    }
    let state = |name: &String| super::obj::ObjState {
        group: Some(name.clone()),
        ..Default::default()
    };
    obj.states = std::iter::once(Default::default())
        .chain(doc.groups.names.iter().map(state))
        .collect();
    // State 0 is a face in no group; group g is state g + 1.
    obj.face_states = doc
        .groups
        .of_face
        .iter()
        .map(|&g| g.wrapping_add(1))
        .collect();
}

/// Whether the table holds a per-corner pool (which only PLY cannot write as is).
fn has_corner_pools(table: &AttributeTable) -> bool {
    table.face().is_some_and(|f| {
        f.properties
            .iter()
            .any(|p| matches!(p.data, PropertyData::Corner(_)))
    })
}

/// Takes the per-corner `texcoord` and `normal` pools out of the face
/// element (PLY holds them per vertex or as a list, which the caller
/// decides); a face element left without faces or properties (an OBJ of
/// lines whose points had `vt`) goes too, as a table without the pools
/// would not have had it.
fn take_corner_pools(table: &mut AttributeTable, doc: &Document) -> [Option<CornerPool>; 2] {
    let Some(fi) = table.elements.iter().position(Element::holds_faces) else {
        return [None, None];
    };
    let face = &mut table.elements[fi];
    let mut take = |s: Semantic| {
        let at = face
            .properties
            .iter()
            .position(|p| p.name == s.name() && matches!(p.data, PropertyData::Corner(_)))?;
        match face.properties.remove(at).data {
            PropertyData::Corner(pool) => Some(pool),
            _ => None,
        }
    };
    let pools = [take(Semantic::Texcoord), take(Semantic::Normal)];
    let bare = face
        .properties
        .iter()
        .all(|p| matches!(p.data, PropertyData::FaceIndices));
    if bare && doc.faces.is_empty() && pools.iter().any(Option::is_some) {
        table.elements.remove(fi);
    }
    pools
}

/// MeshLab's prefix for a PLY comment naming a texture image.
const TEXTURE_FILE: &str = "TextureFile ";

/// The material name the k-th `TextureFile` becomes in OBJ.
fn material_name(k: usize) -> String {
    format!("material_{k}")
}

/// PLY `comment TextureFile x.png` lines (one per texture, faces choosing
/// one by `texnumber` when there are several) as OBJ materials: `mtllib
/// mtl_name`, `usemtl` on the faces, and the `.mtl` text to write beside
/// the OBJ (`newmtl`, `map_Kd`). An OBJ that has its own materials keeps them.
fn texture_files_to_obj(
    doc: &Document,
    obj: &mut ObjData,
    mtl_name: Option<&str>,
    dropped: &mut Vec<String>,
) -> Option<String> {
    let textures: Vec<&str> = doc
        .comments
        .iter()
        .filter_map(|c| c.strip_prefix(TEXTURE_FILE))
        .map(str::trim)
        .collect();
    if textures.is_empty() || !obj.mtllibs.is_empty() || !obj.states.is_empty() {
        return None;
    }
    let Some(name) = mtl_name else {
        dropped.push(format!(
            "texture files ({}): an OBJ in memory has no place for its `.mtl`",
            textures.join(", ")
        ));
        return None;
    };
    let texnumber = doc
        .attributes
        .elements
        .iter()
        .find(|e| e.holds_faces())
        .and_then(|e| columns(e, ["texnumber"]));
    let choice = |f: usize| match texnumber {
        Some([c]) if textures.len() > 1 => (c.get_f64(f).max(0.0) as usize).min(textures.len() - 1),
        _ => 0,
    };
    obj.mtllibs.push(name.to_string());
    obj.states = std::iter::once(Default::default())
        .chain((0..textures.len()).map(|k| super::obj::ObjState {
            material: Some(material_name(k)),
            ..Default::default()
        }))
        .collect();
    obj.face_states = (0..doc.faces.len()).map(|f| 1 + choice(f) as u32).collect();
    let mut mtl = String::new();
    for (k, t) in textures.iter().enumerate() {
        mtl += &format!("newmtl {}\nmap_Kd {t}\n", material_name(k));
    }
    Some(mtl)
}

fn declared_f32(p: &Property) -> bool {
    matches!(p.kind, PropertyKind::Scalar(t) if t.scalar == Scalar::F32)
}

/// Whether `e`'s x, y and z are declared `float`.
fn f32_positions(e: &Element) -> bool {
    let positions = e
        .properties
        .iter()
        .filter(|p| matches!(p.data, PropertyData::Position(_)));
    positions.clone().count() == 3 && positions.clone().all(declared_f32)
}

/// The `tristrips` element a reader decoded, as written to `target`
/// (`element face`, `` `f` faces``): its triangles are faces now, which is no
/// loss; its other per-strip properties have nowhere to go.
pub(crate) fn strips_report(
    doc: &Document,
    target: &str,
    dropped: &mut Vec<String>,
) -> Vec<String> {
    let Some(s) = &doc.extras.ply.strips else {
        return Vec::new();
    };
    dropped.extend(s.rest.properties.iter().map(|p| describe(&s.rest.name, p)));
    let mut line = format!("{} -> {target}", s.describe());
    if !s.padded.is_empty() && target == "element face" {
        let names: Vec<String> = s.padded.iter().map(|n| format!("`{n}`")).collect();
        line += &format!(" (face {} 0 or empty on its triangles)", names.join(", "));
    }
    vec![line]
}

/// The scalar columns named `names`, if the element has all of them.
fn columns<'a, const N: usize>(e: &'a Element, names: [&str; N]) -> Option<[&'a Column; N]> {
    scalar_group(e, &names)?.try_into().ok()
}

// ------------------------------------------------------------- PLY → OBJ

/// How many of `n` vertices no face corner uses: OBJ attaches `vn` and
/// `vt` to corners, so their normals or texture coordinates cannot be carried.
fn unused_vertices(doc: &Document) -> usize {
    let mut used = vec![false; doc.positions.len()];
    for &v in doc.faces.indices() {
        if let Some(u) = used.get_mut(v as usize) {
            *u = true;
        }
    }
    used.iter().filter(|&&u| !u).count()
}

/// The vertex element's meanings as OBJ holds them: normals and texture
/// coordinates per corner (each corner the value of its vertex), colours
/// and `w` on the `v` lines (the writer reads them from the table).
fn vertex_to_obj(e: &Element, doc: &Document, out: &mut ObjOut<'_>) {
    let mut used: Vec<&str> = Vec::new();
    let unused = unused_vertices(doc);
    let dropped = &mut out.dropped;
    let mut unattached = |what: &str| {
        if unused > 0 {
            dropped.push(format!(
                "{what} of {unused} vertices no face uses (OBJ keeps them per face corner)"
            ));
        }
    };
    let per_vertex = |names: &[&str]| {
        let columns = scalar_group(e, names)?;
        Some(CornerPool::per_vertex(
            columns.into_iter().cloned().collect(),
            &doc.faces,
        ))
    };
    let normal_names = ["nx", "ny", "nz"];
    if let (Some(pool), true) = (per_vertex(&normal_names), out.normal.is_none()) {
        out.normal = Some(Cow::Owned(pool));
        used.extend(normal_names);
        unattached("normals");
    }
    // The OBJ writer reads colours from the table (`VertexColors`); PLY
    // alpha is the fourth value of OBJ's `v x y z r g b a`.
    let colors = VertexColors::of(doc);
    if let Some(names) = Semantic::Color
        .row()
        .ply
        .iter()
        .find(|g| scalar_group(e, g).is_some())
    {
        used.extend(names.iter().copied());
    }
    let found = texcoord_names()
        .iter()
        .find_map(|n| per_vertex(n).map(|p| (*n, p)));
    if let (Some((names, pool)), true) = (found, out.texcoord.is_none()) {
        out.texcoord = Some(Cow::Owned(pool));
        used.extend(names.iter().copied());
        unattached("texture coordinates");
    }
    let dropped = &mut out.dropped;
    // `w` is OBJ's own (`v x y z w`, written from the table by the OBJ
    // writer), but a `v` line with a colour has no room for it.
    if let Some(w) = e.scalar("w") {
        used.push("w");
        let coloured = |i: usize| colors.as_ref().is_some_and(|c| c.has(i));
        let lost = (0..w.len())
            .filter(|&i| w.get_f64(i) != 1.0 && coloured(i))
            .count();
        if lost > 0 {
            dropped.push(format!(
                "vertex property `w` of {lost} coloured vertices (an OBJ `v` line holds a colour or a `w`)"
            ));
        }
    }
    for p in &e.properties {
        if !matches!(p.data, PropertyData::Position(_)) && !used.contains(&p.name.as_str()) {
            dropped.push(describe(&e.name, p));
        }
    }
}

/// Carries the face element's properties: its per-corner pools, and
/// MeshLab's per-corner `texcoord` list as the `vt` pool.
fn face_to_obj(e: &Element, doc: &Document, out: &mut ObjOut<'_>) {
    let carried = [Semantic::Texcoord, Semantic::Normal];
    for p in &e.properties {
        match &p.data {
            PropertyData::FaceIndices => {}
            PropertyData::Corner(_) if carried.iter().any(|s| s.name() == p.name) => {}
            // Carried as the faces' `usemtl` (texture_files_to_obj).
            PropertyData::Scalar(_)
                if p.name == "texnumber"
                    && doc.comments.iter().any(|c| c.starts_with(TEXTURE_FILE)) => {}
            PropertyData::List { offsets, values }
                if p.name == "texcoord" && out.texcoord.is_none() =>
            {
                match CornerPool::from_corner_list(offsets, values, &doc.faces, 2) {
                    Some(pool) => out.texcoord = Some(Cow::Owned(pool)),
                    None => out.dropped.push(format!(
                        "{} (not two values per corner)",
                        describe(&e.name, p)
                    )),
                }
            }
            _ => out.dropped.push(describe(&e.name, p)),
        }
    }
}

fn edges_to_obj(e: &Element, obj: &mut ObjData, dropped: &mut Vec<String>) {
    let Some([a, b]) = columns(e, ["vertex1", "vertex2"]) else {
        dropped.push(format!(
            "element `edge` ({} elements without vertex1/vertex2)",
            e.count
        ));
        return;
    };
    for i in 0..a.len() {
        obj.lines.push(&[a.get_f64(i) as u32, b.get_f64(i) as u32]);
    }
    for p in e
        .properties
        .iter()
        .filter(|p| p.name != "vertex1" && p.name != "vertex2")
    {
        dropped.push(describe(&e.name, p));
    }
}

// ------------------------------------------------------------- OBJ → PLY

/// `float` when an f32 holds every value, else `double`. OBJ text has no
/// types: a value is taken to be an f32 when it is exactly one, or when it
/// is the reading of an f32's shortest digits (what chimesh writes for
/// `float` data, and f32 tools print), so `float` PLY → OBJ → PLY gives
/// `float` back, and the f32 writes the same digits again.
fn float_column(values: impl Iterator<Item = f64> + Clone) -> Column {
    if values.clone().all(f32_text) {
        Column::F32(values.map(|x| x as f32).collect())
    } else {
        Column::F64(values.collect())
    }
}

/// Whether the f32 nearest `x` gives `x` back, exactly or through its
/// shortest round-trip digits.
fn f32_text(x: f64) -> bool {
    let f = x as f32;
    if f64::from(f) == x || x.is_nan() {
        return true;
    }
    // Outside f32's range (or below its normal range) digits stop matching.
    f.is_normal() && ryu::Buffer::new().format(f).parse::<f64>() == Ok(x)
}

/// Lands `channels` of `semantic` in `vertex` under its crosswalk names,
/// unless one of them is taken (then names `what` as dropped).
fn add_columns(
    vertex: &mut Element,
    semantic: Semantic,
    channels: Vec<Column>,
    what: &str,
    dropped: &mut Vec<String>,
) {
    let names = semantic.row().ply_names(channels.len()).unwrap_or_default();
    if let Some(taken) = names.iter().find(|n| vertex.property(n).is_some()) {
        dropped.push(format!("{what} (the vertex element already has `{taken}`)"));
        return;
    }
    land(vertex, Attribute { semantic, channels });
}

/// OBJ vertex colours (with alpha when some `v` line has one; black and
/// alpha 1 on plain lines) as the columns of `red green blue [alpha]`:
/// `uchar` when every value is exactly k/255, otherwise per channel
/// `float` when the f32's shortest digits read back as every value, else
/// `double`. Each value is so recovered exactly ([`VertexColors`]).
pub(crate) fn color_columns(colors: &[Option<[f64; 3]>], alphas: &[f64]) -> Vec<Column> {
    let channel = |k: usize| {
        colors.iter().enumerate().map(move |(i, c)| match (k, c) {
            (3, _) => alphas.get(i).copied().unwrap_or(1.0),
            (_, c) => c.map_or(0.0, |c| c[k]),
        })
    };
    let n = if alphas.is_empty() { 3 } else { 4 };
    let is_byte = |x: f64| (0.0..=1.0).contains(&x) && (x * 255.0).round() / 255.0 == x;
    if (0..n).all(|k| channel(k).all(is_byte)) {
        return (0..n)
            .map(|k| Column::U8(channel(k).map(|x| (x * 255.0).round() as u8).collect()))
            .collect();
    }
    let digits = |x: f64| ryu::Buffer::new().format(x as f32).parse::<f64>() == Ok(x);
    (0..n)
        .map(|k| match channel(k).all(digits) {
            true => Column::F32(channel(k).map(|x| x as f32).collect()),
            false => Column::F64(channel(k).collect()),
        })
        .collect()
}

/// One value per vertex from per-corner references, if no two corners of a
/// vertex disagree; otherwise the number of disagreeing corners.
fn per_vertex<T: PartialEq + Copy>(
    refs: &[u32],
    values: &[T],
    faces: &FaceList,
    n: usize,
) -> Result<Vec<Option<T>>, usize> {
    let mut out: Vec<Option<T>> = vec![None; n];
    let mut conflicts = 0;
    for (&v, &r) in faces.indices().iter().zip(refs) {
        let (Some(slot), Some(&value)) = (out.get_mut(v as usize), values.get(r as usize)) else {
            continue;
        };
        match slot {
            None => *slot = Some(value),
            Some(old) if *old != value => conflicts += 1,
            Some(_) => {}
        }
    }
    if conflicts == 0 {
        Ok(out)
    } else {
        Err(conflicts)
    }
}

/// Names the vertices that get `zero` in PLY for lack of a value in OBJ.
fn absent<T>(per: &[Option<T>], what: &str, zero: &str, dropped: &mut Vec<String>) {
    let none = per.iter().filter(|v| v.is_none()).count();
    if none > 0 {
        dropped.push(format!(
            "the absence of {what} on {none} vertices (written as {zero})"
        ));
    }
}

/// Entry `r` of `pool`'s first `N` channels (0 where it has fewer).
fn entry<const N: usize>(pool: &CornerPool, r: usize) -> [f64; N] {
    std::array::from_fn(|k| pool.value(r as u32, k).unwrap_or(0.0))
}

/// Whether a pool has entries but no corner uses any (named as dropped).
fn unused_pool(pool: &CornerPool, what: &str, dropped: &mut Vec<String>) -> bool {
    if !pool.index.is_empty() {
        return false;
    }
    if !pool.is_empty() {
        dropped.push(format!("{} {what} no face corner uses", pool.len()));
    }
    true
}

fn normals_to_ply(
    vertex: &mut Element,
    pool: Option<&CornerPool>,
    doc: &Document,
    dropped: &mut Vec<String>,
) {
    let Some(pool) = pool.filter(|p| !unused_pool(p, "`vn` normals", dropped)) else {
        return;
    };
    let values: Vec<[f64; 3]> = (0..pool.len()).map(|r| entry(pool, r)).collect();
    match per_vertex(&pool.index, &values, &doc.faces, doc.positions.len()) {
        Ok(normals) => {
            absent(&normals, "a normal", "0 0 0", dropped);
            let axis = |k: usize| normals.iter().map(move |n| n.map_or(0.0, |n| n[k]));
            let columns = (0..3).map(|k| float_column(axis(k))).collect();
            add_columns(vertex, Semantic::Normal, columns, "`vn` normals", dropped);
        }
        Err(n) => dropped.push(format!(
            "per-corner normals (`vn`): {n} corners disagree with another corner of their vertex, and PLY holds one normal per vertex"
        )),
    }
}

fn texcoords_to_ply(
    table: &mut AttributeTable,
    vi: usize,
    pool: Option<&CornerPool>,
    doc: &Document,
    dropped: &mut Vec<String>,
) {
    let what = "`vt` texture coordinates";
    let Some(pool) = pool.filter(|p| !unused_pool(p, what, dropped)) else {
        return;
    };
    let third = pool.pool.get(2);
    if third.is_some_and(|w| (0..w.len()).any(|i| w.get_f64(i) != 0.0)) {
        dropped.push("the third texture coordinate (`vt u v w`)".into());
    }
    let uv: Vec<[f64; 2]> = (0..pool.len()).map(|r| entry(pool, r)).collect();
    match per_vertex(&pool.index, &uv, &doc.faces, doc.positions.len()) {
        Ok(per) => {
            absent(&per, "a texture coordinate", "0 0", dropped);
            let channel = |k: usize| per.iter().map(move |t| t.map_or(0.0, |t| t[k]));
            let columns = (0..2).map(|k| float_column(channel(k))).collect();
            add_columns(
                &mut table.elements[vi],
                Semantic::Texcoord,
                columns,
                what,
                dropped,
            );
        }
        Err(_) => match table.elements.iter().position(Element::holds_faces) {
            Some(fi) => wedge_texcoords_to_ply(&mut table.elements[fi], pool, doc, dropped),
            None => dropped.push("`vt` texture coordinates (no face element)".into()),
        },
    }
}

/// Texture seams: MeshLab's per-corner `texcoord` face list (u v per
/// corner). Every face gets one, `0 0` where a corner has no `vt`: trimesh
/// and MeshLab size the list from the face's degree and misread the rest
/// of the file after an empty one.
fn wedge_texcoords_to_ply(
    face: &mut Element,
    pool: &CornerPool,
    doc: &Document,
    dropped: &mut Vec<String>,
) {
    if face.property("texcoord").is_some() {
        dropped.push(
            "per-corner `vt` texture coordinates (the face element already has `texcoord`)".into(),
        );
        return;
    }
    let (offsets, values, lacking) = pool.to_corner_list(&doc.faces, 2);
    if lacking > 0 {
        dropped.push(format!(
            "the absence of `vt` on corners of {lacking} faces (written as texture coordinate 0 0)"
        ));
    }
    let values = float_column(values.into_iter());
    let longest = offsets.windows(2).map(|w| w[1] - w[0]).max().unwrap_or(0);
    let count = if longest > 255 {
        Scalar::U32
    } else {
        Scalar::U8
    };
    let kind = PropertyKind::List {
        count: TypeName::new(count),
        item: TypeName::new(values.scalar()),
    };
    face.properties.push(Property {
        name: "texcoord".into(),
        kind,
        data: PropertyData::List { offsets, values },
    });
}

fn lines_to_ply(table: &mut AttributeTable, obj: &ObjData, dropped: &mut Vec<String>) {
    if obj.lines.is_empty() {
        return;
    }
    if table.element("edge").is_some() {
        dropped.push(format!(
            "{} `l` lines (the table already has an `edge` element)",
            obj.lines.len()
        ));
        return;
    }
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for line in obj.lines.iter() {
        for w in line.windows(2) {
            a.push(w[0] as i32);
            b.push(w[1] as i32);
        }
    }
    if !obj.line_texcoords.is_empty() {
        dropped.push("texture coordinates of `l` lines".into());
    }
    let prop = |name: &str, v: Vec<i32>| Property {
        name: name.into(),
        kind: PropertyKind::Scalar(TypeName::new(Scalar::I32)),
        data: PropertyData::Scalar(Column::I32(v)),
    };
    let count = a.len();
    table.elements.push(Element {
        name: "edge".into(),
        count,
        properties: vec![prop("vertex1", a), prop("vertex2", b)],
    });
}
