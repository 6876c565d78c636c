//! Property tests: random documents with random PLY property sets survive
//! every encoding bit for bit, and no byte sequence makes a reader panic.

use chimesh::io::attributes::{
    AttributeTable, Column, Element, Property, PropertyData, PropertyKind, Scalar, TypeName,
};
use chimesh::io::ply::PlyExtras;
use chimesh::io::{self, Document, Extras, Format};
use chimesh::FaceList;
use glam::DVec3;
use proptest::collection::vec;
use proptest::prelude::*;

fn f32s() -> impl Strategy<Value = f32> {
    use proptest::num::f32::*;
    NORMAL | SUBNORMAL | ZERO | INFINITE | NEGATIVE
}

fn f64s() -> impl Strategy<Value = f64> {
    use proptest::num::f64::*;
    NORMAL | SUBNORMAL | ZERO | INFINITE | NEGATIVE
}

fn column(scalar: Scalar, n: usize) -> BoxedStrategy<Column> {
    match scalar {
        Scalar::I8 => vec(any::<i8>(), n).prop_map(Column::I8).boxed(),
        Scalar::U8 => vec(any::<u8>(), n).prop_map(Column::U8).boxed(),
        Scalar::I16 => vec(any::<i16>(), n).prop_map(Column::I16).boxed(),
        Scalar::U16 => vec(any::<u16>(), n).prop_map(Column::U16).boxed(),
        Scalar::I32 => vec(any::<i32>(), n).prop_map(Column::I32).boxed(),
        Scalar::U32 => vec(any::<u32>(), n).prop_map(Column::U32).boxed(),
        Scalar::F32 => vec(f32s(), n).prop_map(Column::F32).boxed(),
        Scalar::F64 => vec(f64s(), n).prop_map(Column::F64).boxed(),
    }
}

fn type_name(choices: &[Scalar]) -> impl Strategy<Value = TypeName> {
    (proptest::sample::select(choices.to_vec()), any::<bool>())
        .prop_map(|(scalar, alias)| TypeName { scalar, alias })
}

/// A scalar or list property over `n` elements, named later.
fn property(n: usize) -> BoxedStrategy<Property> {
    let scalar = type_name(&Scalar::ALL).prop_flat_map(move |t| {
        column(t.scalar, n).prop_map(move |c| Property {
            name: String::new(),
            kind: PropertyKind::Scalar(t),
            data: PropertyData::Scalar(c),
        })
    });
    let integers: Vec<Scalar> = Scalar::ALL.into_iter().filter(|s| !s.is_float()).collect();
    let list = (
        type_name(&integers),
        type_name(&Scalar::ALL),
        vec(0usize..4, n),
    )
        .prop_flat_map(|(count, item, lens)| {
            let total = lens.iter().sum();
            column(item.scalar, total).prop_map(move |values| {
                let offsets = std::iter::once(0).chain(lens.iter().scan(0u32, |acc, &l| {
                    *acc += l as u32;
                    Some(*acc)
                }));
                Property {
                    name: String::new(),
                    kind: PropertyKind::List { count, item },
                    data: PropertyData::List {
                        offsets: offsets.collect(),
                        values,
                    },
                }
            })
        });
    prop_oneof![scalar, list].boxed()
}

fn properties(n: usize, prefix: &'static str) -> impl Strategy<Value = Vec<Property>> {
    vec(property(n), 0..3).prop_map(move |mut ps| {
        for (i, p) in ps.iter_mut().enumerate() {
            p.name = format!("{prefix}{i}");
        }
        ps
    })
}

fn positions(n: usize) -> impl Strategy<Value = (TypeName, Vec<DVec3>)> {
    let as_f64 = vec(f64s(), 3 * n).prop_map(|v| (TypeName::new(Scalar::F64), v));
    let as_f32 = vec(f32s(), 3 * n).prop_map(|v| {
        (
            TypeName::new(Scalar::F32),
            v.into_iter().map(f64::from).collect(),
        )
    });
    prop_oneof![as_f64, as_f32].prop_map(|(t, v)| {
        (
            t,
            v.chunks(3).map(|c| DVec3::new(c[0], c[1], c[2])).collect(),
        )
    })
}

fn faces(n: usize) -> BoxedStrategy<Vec<Vec<u32>>> {
    if n == 0 {
        return Just(Vec::new()).boxed();
    }
    vec(vec(0..n as u32, 1..7), 0..6).boxed()
}

fn document() -> impl Strategy<Value = Document> {
    (0usize..8).prop_flat_map(|n| {
        let face_part = faces(n).prop_flat_map(|fs| {
            let m = fs.len();
            (
                Just(fs),
                properties(m, "f"),
                type_name(&[Scalar::U8, Scalar::U16, Scalar::U32, Scalar::I32]),
            )
        });
        let custom = (0usize..4).prop_flat_map(|k| properties(k, "c").prop_map(move |ps| (k, ps)));
        let comments = vec("[ -~]{0,12}", 0..3);
        (
            positions(n),
            properties(n, "v"),
            face_part,
            custom,
            comments,
            type_name(&[Scalar::I32, Scalar::U32]),
        )
            .prop_map(
                |((pt, pos), vprops, (fs, fprops, count), (k, cprops), comments, item)| {
                    build(
                        pos, pt, vprops, fs, fprops, count, item, k, cprops, comments,
                    )
                },
            )
    })
}

#[allow(clippy::too_many_arguments)]
fn build(
    positions: Vec<DVec3>,
    pt: TypeName,
    vprops: Vec<Property>,
    fs: Vec<Vec<u32>>,
    fprops: Vec<Property>,
    count: TypeName,
    item: TypeName,
    k: usize,
    cprops: Vec<Property>,
    comments: Vec<String>,
) -> Document {
    let axis = |name: &str, a| Property {
        name: name.into(),
        kind: PropertyKind::Scalar(pt),
        data: PropertyData::Position(a),
    };
    let mut vertex = Element {
        name: "vertex".into(),
        count: positions.len(),
        properties: vec![axis("x", 0), axis("y", 1), axis("z", 2)],
    };
    vertex.properties.extend(vprops);
    let mut face = Element {
        name: "face".into(),
        count: fs.len(),
        properties: vec![Property {
            name: "vertex_indices".into(),
            kind: PropertyKind::List { count, item },
            data: PropertyData::FaceIndices,
        }],
    };
    face.properties.extend(fprops);
    let custom = Element {
        name: "custom".into(),
        count: k,
        properties: cprops,
    };
    let mut list = FaceList::new();
    fs.iter().for_each(|f| list.push(f));
    Document {
        positions,
        faces: list,
        comments,
        attributes: AttributeTable {
            elements: vec![custom, vertex, face],
        },
        extras: Extras {
            ply: PlyExtras {
                obj_info: vec!["made by proptest".into()],
                ..PlyExtras::default()
            },
            ..Extras::default()
        },
        ..Document::default()
    }
}

fn same_data(a: &PropertyData, b: &PropertyData) -> bool {
    match (a, b) {
        (PropertyData::Scalar(x), PropertyData::Scalar(y)) => x.same_bits(y),
        (
            PropertyData::List {
                offsets: o1,
                values: v1,
            },
            PropertyData::List {
                offsets: o2,
                values: v2,
            },
        ) => o1 == o2 && v1.same_bits(v2),
        (x, y) => x == y,
    }
}

/// Equality down to the bits of every float (so -0.0 differs from 0.0).
fn same(a: &Document, b: &Document) -> bool {
    let bits = |d: &Document| {
        d.positions
            .iter()
            .flat_map(|p| p.to_array().map(f64::to_bits))
            .collect::<Vec<_>>()
    };
    let elements = a.attributes.elements.len() == b.attributes.elements.len()
        && a.attributes
            .elements
            .iter()
            .zip(&b.attributes.elements)
            .all(|(x, y)| {
                x.name == y.name
                    && x.count == y.count
                    && x.properties.len() == y.properties.len()
                    && x.properties.iter().zip(&y.properties).all(|(p, q)| {
                        p.name == q.name && p.kind == q.kind && same_data(&p.data, &q.data)
                    })
            });
    bits(a) == bits(b)
        && a.faces == b.faces
        && a.comments == b.comments
        && a.extras.ply.obj_info == b.extras.ply.obj_info
        && elements
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    #[test]
    fn random_documents_round_trip_in_every_ply_encoding(doc in document()) {
        for format in [Format::PlyAscii, Format::PlyBinaryLe, Format::PlyBinaryBe] {
            let (bytes, report) = io::to_bytes(&doc, format).unwrap();
            prop_assert!(report.dropped.is_empty());
            let back = io::read_bytes(&bytes, "random.ply", None).unwrap();
            prop_assert!(same(&back, &doc), "{:?}:\n{}", format, String::from_utf8_lossy(&bytes));
        }
    }

    #[test]
    fn random_meshes_round_trip_through_obj(doc in document()) {
        let plain = Document { positions: doc.positions.clone(), faces: doc.faces.clone(), comments: doc.comments.clone(), ..Document::default() };
        // OBJ text has no infinities; an empty mesh is written as a blank line.
        prop_assume!(plain.positions.iter().all(|p| p.is_finite()));
        // A face of one or two corners is a quirk the OBJ reader skips.
        prop_assume!(plain.faces.iter().all(|f| f.is_empty() || f.len() >= 3));
        let (bytes, _) = io::to_bytes(&plain, Format::Obj).unwrap();
        let back = io::read_bytes(&bytes, "random.obj", Some(Format::Obj)).unwrap();
        prop_assert!(same(&back, &plain), "{}", String::from_utf8_lossy(&bytes));
    }
}

fn fixtures() -> Vec<(String, Vec<u8>)> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/io");
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| {
            matches!(
                p.extension().and_then(|e| e.to_str()),
                Some("ply" | "obj" | "off")
            )
        })
        .map(|p| {
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read(&p).unwrap(),
            )
        })
        .collect();
    files.sort();
    files
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn mutated_or_truncated_fixtures_never_panic(
        pick in any::<proptest::sample::Index>(),
        flips in vec((any::<proptest::sample::Index>(), any::<u8>()), 0..6),
        cut in any::<proptest::sample::Index>(),
        truncate in any::<bool>(),
    ) {
        let files = fixtures();
        let (name, mut bytes) = files[pick.index(files.len())].clone();
        if !bytes.is_empty() {
            for (at, b) in &flips {
                let i = at.index(bytes.len());
                bytes[i] = *b;
            }
            if truncate {
                bytes.truncate(cut.index(bytes.len() + 1));
            }
        }
        for hint in [None, Some(Format::PlyAscii), Some(Format::Obj), Some(Format::Off)] {
            // Ok or Err are both fine; a panic fails the test.
            let _ = io::read_bytes(&bytes, &name, hint);
        }
    }
}
