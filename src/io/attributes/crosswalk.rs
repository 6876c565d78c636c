//! What a column *means*, and the one crosswalk table of where each format
//! keeps that meaning: [`CROSSWALK`] (one [`Row`] per [`Semantic`]),
//! [`land`] (store a meaning under its names) and [`Attributes::of`] (read
//! a table back as meanings).

use super::{
    AttributeTable, Column, Element, Property, PropertyData, PropertyKind, Scalar, TypeName,
};

/// A meaning a column can have.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
#[non_exhaustive]
pub enum Semantic {
    /// Per-vertex (or per-face) normal: `nx ny nz`.
    Normal,
    /// Colour, with or without alpha.
    Color,
    /// Texture coordinate.
    Texcoord,
}

impl Semantic {
    /// The name the semantic view and messages use (`normal`, `color`, `texcoord`).
    pub fn name(self) -> &'static str {
        match self {
            Semantic::Normal => "normal",
            Semantic::Color => "color",
            Semantic::Texcoord => "texcoord",
        }
    }

    /// The crosswalk row of this meaning.
    pub fn row(self) -> &'static Row {
        match self {
            Semantic::Normal => &CROSSWALK[0],
            Semantic::Color => &CROSSWALK[1],
            Semantic::Texcoord => &CROSSWALK[2],
        }
    }
}

/// Where one format can hold one meaning: per vertex, per face, per corner.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Carries {
    /// Per vertex.
    pub vertex: bool,
    /// Per face.
    pub face: bool,
    /// Per face corner.
    pub corner: bool,
}

const fn carries(vertex: bool, face: bool, corner: bool) -> Carries {
    Carries {
        vertex,
        face,
        corner,
    }
}

/// The families of formats, one column each in the crosswalk.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Family {
    /// PLY.
    Ply,
    /// OBJ.
    Obj,
    /// OFF.
    Off,
    /// STL.
    Stl,
}

/// One meaning across the formats.
#[derive(Clone, Copy, Debug)]
pub struct Row {
    /// The meaning.
    pub semantic: Semantic,
    /// PLY vertex (or face) property groups, most specific first (RGBA
    /// before RGB); the first complete group is the one a writer uses.
    pub ply: &'static [&'static [&'static str]],
    /// PLY's per-corner face list (MeshLab's `texcoord`: u v per corner).
    pub ply_corner_list: Option<&'static str>,
    /// The OBJ statement carrying it.
    pub obj: &'static str,
    /// What each format can hold, in [`Family`] order.
    pub support: [Carries; 4],
}

impl Row {
    /// Where formats of `family` can hold this meaning.
    pub fn carries(&self, family: Family) -> Carries {
        self.support[family as usize]
    }

    /// The PLY names a writer gives `channels` channels of this meaning.
    pub fn ply_names(&self, channels: usize) -> Option<&'static [&'static str]> {
        self.ply.iter().copied().find(|g| g.len() == channels)
    }
}

/// The one table of meanings: PLY property names, OBJ statements, and
/// what PLY, OBJ, OFF and STL can carry.
pub const CROSSWALK: [Row; 3] = [
    Row {
        semantic: Semantic::Normal,
        ply: &[&["nx", "ny", "nz"]],
        ply_corner_list: None,
        obj: "vn",
        // STL: a normal per facet.
        support: [
            carries(true, true, false),
            carries(false, false, true),
            carries(true, false, false),
            carries(false, true, false),
        ],
    },
    Row {
        semantic: Semantic::Color,
        ply: &[
            &["red", "green", "blue", "alpha"],
            &["red", "green", "blue"],
        ],
        ply_corner_list: None,
        obj: "v x y z r g b [a]",
        // STL: VisCAM/SolidView's 15-bit facet colour.
        support: [
            carries(true, true, false),
            carries(true, false, false),
            carries(true, true, false),
            carries(false, true, false),
        ],
    },
    Row {
        semantic: Semantic::Texcoord,
        ply: &[&["texture_u", "texture_v"], &["u", "v"], &["s", "t"]],
        ply_corner_list: Some("texcoord"),
        obj: "vt",
        support: [
            carries(true, false, true),
            carries(false, false, true),
            carries(true, false, false),
            carries(false, false, false),
        ],
    },
];

/// One semantic attribute: a typed column per channel, one value per element.
#[derive(Clone, Debug, PartialEq)]
pub struct Attribute {
    /// The meaning.
    pub semantic: Semantic,
    /// One column per channel (x y z; r g b, optionally a; u v).
    pub channels: Vec<Column>,
}

impl Attribute {
    /// Channel `k` of element `i` as a fraction of [`full_scale`] (for colours).
    pub fn unit(&self, k: usize, i: usize) -> f64 {
        let c = &self.channels[k];
        c.get_f64(i) / full_scale(c.scalar())
    }
}

/// The value of full intensity of a colour channel stored as `s`: 1 for
/// floats, 65535 for ushort, 255 for every other integer type.
pub fn full_scale(s: Scalar) -> f64 {
    match s {
        Scalar::F32 | Scalar::F64 => 1.0,
        Scalar::U16 => 65535.0,
        _ => 255.0,
    }
}

/// A document's attributes as meanings, and the properties that have none.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Attributes {
    /// The vertex element's attributes, in crosswalk order.
    pub vertex: Vec<Attribute>,
    /// The face element's attributes, in crosswalk order.
    pub face: Vec<Attribute>,
    /// Vertex and face properties without a meaning, each described as
    /// `vertex property `quality` (float)`: a format without named
    /// properties drops them.
    pub extras: Vec<String>,
}

impl Attributes {
    /// The semantic attributes of `table`'s vertex and face elements, in
    /// crosswalk order; every other property of theirs under `extras`.
    pub fn of(table: &AttributeTable) -> Attributes {
        let mut out = Attributes::default();
        for e in &table.elements {
            if e.holds_positions() {
                out.vertex = out.collect(e);
            } else if e.holds_faces() {
                out.face = out.collect(e);
            }
        }
        out
    }

    /// The vertex attribute of meaning `s`, if any.
    pub fn vertex(&self, s: Semantic) -> Option<&Attribute> {
        self.vertex.iter().find(|a| a.semantic == s)
    }

    /// The face attribute of meaning `s`, if any.
    pub fn face(&self, s: Semantic) -> Option<&Attribute> {
        self.face.iter().find(|a| a.semantic == s)
    }

    fn collect(&mut self, e: &Element) -> Vec<Attribute> {
        let mut used: Vec<&str> = Vec::new();
        let mut found = Vec::new();
        for row in &CROSSWALK {
            let Some((names, channels)) = row
                .ply
                .iter()
                .find_map(|g| scalar_group(e, g).map(|c| (*g, c)))
            else {
                continue;
            };
            used.extend(names);
            found.push(Attribute {
                semantic: row.semantic,
                channels: channels.into_iter().cloned().collect(),
            });
        }
        for p in &e.properties {
            let structural = matches!(
                p.data,
                PropertyData::Position(_) | PropertyData::FaceIndices
            );
            if !structural && !used.contains(&p.name.as_str()) {
                self.extras.push(describe(&e.name, p));
            }
        }
        found
    }
}

/// The scalar columns named `names`, if the element has all of them.
pub(crate) fn scalar_group<'a>(e: &'a Element, names: &[&str]) -> Option<Vec<&'a Column>> {
    names
        .iter()
        .map(|n| match e.property(n).map(|p| &p.data) {
            Some(PropertyData::Scalar(c)) => Some(c),
            _ => None,
        })
        .collect()
}

/// `vertex property `quality` (float)`: how reports name a property.
pub(crate) fn describe(element: &str, p: &Property) -> String {
    let ty = match p.kind {
        PropertyKind::Scalar(t) => t.as_str().to_string(),
        PropertyKind::List { count, item } => format!("list {} {}", count.as_str(), item.as_str()),
    };
    format!("{element} property `{}` ({ty})", p.name)
}

/// `element `edge` (12 elements: …)`: how a format without other
/// elements names one it drops.
pub(crate) fn element_note(e: &Element) -> String {
    let names: Vec<String> = e.properties.iter().map(|p| describe(&e.name, p)).collect();
    format!(
        "element `{}` ({} elements: {})",
        e.name,
        e.count,
        names.join(", ")
    )
}

/// Stores `attribute` in `element` under its crosswalk names, each
/// channel with its own declared type; `false` (and nothing stored) when
/// the meaning has no names for that many channels or one is taken.
pub(crate) fn land(element: &mut Element, attribute: Attribute) -> bool {
    let Some(names) = attribute.semantic.row().ply_names(attribute.channels.len()) else {
        return false;
    };
    if names.iter().any(|n| element.property(n).is_some()) {
        return false;
    }
    for (name, data) in names.iter().zip(attribute.channels) {
        element.properties.push(Property {
            name: (*name).to_string(),
            kind: PropertyKind::Scalar(TypeName::new(data.scalar())),
            data: PropertyData::Scalar(data),
        });
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    fn element(name: &str) -> Element {
        Element {
            name: name.into(),
            count: 2,
            properties: vec![Property {
                name: "x".into(),
                kind: PropertyKind::Scalar(TypeName::new(Scalar::F64)),
                data: PropertyData::Position(0),
            }],
        }
    }

    #[test]
    fn each_semantic_finds_its_own_row() {
        for row in &CROSSWALK {
            assert_eq!(row.semantic.row().semantic, row.semantic);
        }
    }

    #[test]
    fn landed_attributes_read_back_with_their_types() {
        let mut e = element("vertex");
        let rgba = Attribute {
            semantic: Semantic::Color,
            channels: vec![Column::U8(vec![1, 2]); 4],
        };
        assert!(land(&mut e, rgba.clone()));
        // The names are taken now.
        assert!(!land(&mut e, rgba.clone()));
        let normal = Attribute {
            semantic: Semantic::Normal,
            channels: vec![Column::F32(vec![0.5, 1.0]); 3],
        };
        assert!(land(&mut e, normal.clone()));
        e.properties.push(Property {
            name: "quality".into(),
            kind: PropertyKind::Scalar(TypeName::new(Scalar::F32)),
            data: PropertyData::Scalar(Column::F32(vec![0.0, 1.0])),
        });
        let table = AttributeTable { elements: vec![e] };
        let a = Attributes::of(&table);
        assert_eq!(a.vertex, vec![normal, rgba]);
        assert_eq!(a.extras, vec!["vertex property `quality` (float)"]);
        assert_eq!(a.vertex[1].unit(0, 1), 2.0 / 255.0);
    }

    #[test]
    fn a_meaning_without_names_for_the_channel_count_is_refused() {
        let mut e = element("vertex");
        let two = Attribute {
            semantic: Semantic::Normal,
            channels: vec![Column::F64(vec![0.0, 0.0]); 2],
        };
        assert!(!land(&mut e, two));
        assert_eq!(e.properties.len(), 1);
    }
}
