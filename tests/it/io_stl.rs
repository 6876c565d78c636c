//! STL through `chimesh::io::stl`: the hand-made fixtures (fixtures/io/
//! stl-*, quirk-stl-*, err-stl-*), the peer-written ones (fixtures/io/peers/),
//! round trips and never-panic properties.

use std::path::{Path, PathBuf};

use chimesh::io::stl::{self, ColorConvention, StlData, StlEncoding, StlMesh};
use chimesh::io::{IoError, ReadOptions, WarningKind};
use proptest::prelude::*;

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures/io")
        .join(name)
}

fn read_with(name: &str, strict: bool) -> Result<StlData, IoError> {
    let bytes = std::fs::read(fixture(name)).unwrap();
    stl::read(&bytes, name, &ReadOptions::default().strict(strict))
}

fn read(name: &str) -> StlData {
    read_with(name, false).unwrap_or_else(|e| panic!("{e}"))
}

fn error(name: &str) -> String {
    read_with(name, false).unwrap_err().to_string()
}

/// The unit cube's corners as the welder numbers them from the fixtures'
/// facet order (tools/gen-fixtures-stl.py).
const CUBE: [[f32; 3]; 8] = [
    [0.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [1.0, 1.0, 0.0],
    [1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0],
    [1.0, 0.0, 1.0],
    [1.0, 1.0, 1.0],
    [0.0, 1.0, 1.0],
];

fn assert_cube(d: &StlData) {
    let w = stl::weld(&d.corners).unwrap();
    assert_eq!(w.positions, CUBE);
    assert_eq!(w.triangles.len(), 12);
    assert_eq!(w.triangles[0], [0, 1, 2]);
    // Closed: every edge in exactly two triangles, once each way.
    let mut edges: Vec<(u32, u32)> = w
        .triangles
        .iter()
        .flat_map(|t| [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])])
        .collect();
    edges.sort();
    edges.dedup();
    assert_eq!(edges.len(), 36);
    assert!(edges
        .iter()
        .all(|&(a, b)| edges.binary_search(&(b, a)).is_ok()));
}

#[test]
fn the_ascii_cube_welds_to_eight_vertices() {
    let d = read("stl-ascii-cube.stl");
    assert_eq!(d.encoding, StlEncoding::Ascii);
    assert_eq!(d.normals[0], [0.0, 0.0, -1.0]);
    assert_eq!(d.solids.len(), 1);
    assert_eq!(d.solids[0].name, "cube");
    assert_cube(&d);
    assert_eq!(stl::soup(&d.corners).unwrap().positions.len(), 36);
}

#[test]
fn several_solids_keep_their_names_and_ranges() {
    let d = read("stl-multi-solid.stl");
    let solids: Vec<_> = d
        .solids
        .iter()
        .map(|s| (s.name.as_str(), s.facets.clone()))
        .collect();
    assert_eq!(solids, [("unit cube", 0..12), ("tetra hedron", 12..16)]);
    assert_eq!(stl::weld(&d.corners).unwrap().positions.len(), 12);
}

#[test]
fn mixed_case_tabs_crlf_and_signed_zeros_read_as_the_cube() {
    let d = read("stl-mixed-case-tabs-crlf.stl");
    assert!(d.warnings.is_empty());
    // `-0` welds with `0`; the first corner keeps its sign.
    assert_eq!(d.corners[0][0].to_bits(), (-0.0f32).to_bits());
    assert_cube(&d);
}

#[test]
fn a_binary_header_starting_with_solid_is_binary() {
    let d = read("stl-binary-header-solid.stl");
    assert_eq!(d.encoding, StlEncoding::Binary);
    assert!(d.header.unwrap().starts_with(b"solid cube"));
    assert_eq!(d.attributes, [0; 12]);
    assert_cube(&d);
    assert_eq!(stl::facet_colors(&d), None);
}

#[test]
fn viscam_colours_decode_where_bit_15_is_set() {
    let d = read("stl-binary-colours-viscam.stl");
    let c = stl::facet_colors(&d).unwrap();
    assert_eq!(c.convention, ColorConvention::VisCam);
    let grey = Some([132, 132, 132]);
    let expected = [
        Some([255, 0, 0]),
        Some([0, 255, 0]),
        Some([0, 0, 255]),
        Some([255, 255, 255]),
        None,
        None,
        None,
        None,
        grey,
        grey,
        grey,
        grey,
    ];
    assert_eq!(c.colours, expected);
    assert_eq!(d.attributes[0], 0x8000 | 31 << 10);
}

#[test]
fn materialise_colours_decode_by_the_header() {
    let d = read("stl-binary-colours-materialise.stl");
    let c = stl::facet_colors(&d).unwrap();
    let part = [10, 20, 30, 255];
    assert_eq!(c.convention, ColorConvention::Materialise { part });
    assert_eq!(
        &c.colours[..4],
        [[255, 0, 0], [0, 255, 0], [0, 0, 255], [255, 255, 255]].map(Some)
    );
    assert_eq!(c.colours[4..8], [Some([132, 132, 132]); 4]);
    assert_eq!(c.colours[8..], [Some([10, 20, 30]); 4]);
}

#[test]
fn bad_binaries_are_refused_with_both_numbers() {
    assert_eq!(
        error("err-stl-truncated-binary.stl"),
        "err-stl-truncated-binary.stl: byte 84: the header declares 12 `facet` elements of at \
         least 50 bytes each, but only 320 bytes follow"
    );
    assert_eq!(
        error("err-stl-wrong-count.stl"),
        "err-stl-wrong-count.stl: byte 84: the header declares 13 `facet` elements of at \
         least 50 bytes each, but only 600 bytes follow"
    );
    // Refused before anything is allocated for 10⁹ facets.
    assert!(matches!(
        read_with("err-stl-huge-count.stl", false),
        Err(IoError::TooManyElements {
            count: 1_000_000_000,
            available: 940,
            ..
        })
    ));
    assert_eq!(
        error("err-stl-empty.stl"),
        "err-stl-empty.stl: the file is empty"
    );
}

#[test]
fn a_count_below_the_records_reads_that_many_and_warns() {
    let d = read("quirk-stl-trailing-bytes.stl");
    assert_eq!(d.facet_count(), 11);
    let w = &d.warnings[0];
    assert_eq!(
        (w.kind, w.byte, w.count),
        (WarningKind::TrailingBytes, Some(634), 50)
    );
    assert!(matches!(
        read_with("quirk-stl-trailing-bytes.stl", true),
        Err(IoError::Strict(_))
    ));
}

#[test]
fn bad_ascii_facets_are_refused_at_their_line() {
    assert_eq!(
        error("err-stl-four-vertex-facet.stl"),
        "err-stl-four-vertex-facet.stl: line 7: a facet with a fourth vertex; an STL facet has \
         exactly three (triangulate polygons before writing STL)"
    );
    assert_eq!(
        error("err-stl-missing-endloop.stl"),
        "err-stl-missing-endloop.stl: line 7: expected `endloop` after the third vertex, found \
         `endfacet`"
    );
}

#[test]
fn nan_and_inf_warn_leniently_and_refuse_strictly() {
    let d = read("quirk-stl-nan.stl");
    let w = &d.warnings[0];
    assert_eq!(
        (w.kind, w.line, w.count),
        (WarningKind::NonFiniteCoordinate, Some(6), 1)
    );
    assert_eq!(
        w.to_string(),
        "quirk-stl-nan.stl: line 6: 1 corner with a NaN or infinite coordinate, kept (`NaN 1 inf`)"
    );
    assert!(d.corners[2][0].is_nan() && d.corners[2][2] == f32::INFINITY);
    let e = read_with("quirk-stl-nan.stl", true).unwrap_err();
    assert!(matches!(e, IoError::Strict(_)), "{e}");
}

/// The torus the peers wrote (tools/gen-fixtures-peers-stl-off.sh): the
/// 96 vertices of OpenMesh's 12 × 8 torus fixture, 192 triangles.
fn torus_positions() -> Vec<[f32; 3]> {
    let doc = chimesh::io::read(&fixture("openmesh-torus-normals-colors-binary.ply")).unwrap();
    doc.positions
        .iter()
        .map(|p| p.as_vec3().to_array())
        .collect()
}

fn peer(name: &str) -> StlData {
    let bytes = std::fs::read(fixture("peers").join(name)).unwrap();
    stl::read(&bytes, name, &ReadOptions::default().strict(true)).unwrap_or_else(|e| panic!("{e}"))
}

/// Each peer's STL, welded, is the torus: binary files bit for bit, ASCII
/// ones to the digits their writer prints (OpenMesh and MeshLab print six).
#[test]
fn peer_written_stl_welds_to_the_torus() {
    let expected = torus_positions();
    let mut names: Vec<String> = std::fs::read_dir(fixture("peers"))
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.ends_with(".stl"))
        .collect();
    names.sort();
    assert_eq!(names.len(), 12, "{names:?}");
    for name in &names {
        let d = peer(name);
        let ascii = name.contains("ascii");
        let encoding = if ascii {
            StlEncoding::Ascii
        } else {
            StlEncoding::Binary
        };
        assert_eq!(d.encoding, encoding, "{name}");
        let w = stl::weld(&d.corners).unwrap();
        assert_eq!((w.positions.len(), w.triangles.len()), (96, 192), "{name}");
        for p in &w.positions {
            let near =
                |q: &&[f32; 3]| (0..3).all(|k| (p[k] - q[k]).abs() <= 1e-5 * (1.0 + q[k].abs()));
            let q = expected
                .iter()
                .find(near)
                .unwrap_or_else(|| panic!("{name}: {p:?}"));
            if !ascii {
                assert_eq!(p.map(f32::to_bits), q.map(f32::to_bits), "{name}");
            }
        }
    }
}

/// MeshLab saved the same face colours in both conventions: they decode
/// to the same colours, and its colourless file (Materialise header, zero
/// attributes) to none.
#[test]
fn meshlab_colours_agree_across_the_two_conventions() {
    let materialise =
        stl::facet_colors(&peer("meshlab-torus-colours-materialise-binary.stl")).unwrap();
    let viscam = stl::facet_colors(&peer("meshlab-torus-colours-viscam-binary.stl")).unwrap();
    assert!(matches!(
        materialise.convention,
        ColorConvention::Materialise { .. }
    ));
    assert_eq!(viscam.convention, ColorConvention::VisCam);
    assert_eq!(materialise.colours, viscam.colours);
    assert!(viscam.colours.iter().all(Option::is_some));
    // The first face's colour is (13, 10, 241) in MeshLab's OFF: 5 bits kept.
    assert_eq!(viscam.colours[0], Some([8, 8, 247]));
    assert_eq!(stl::facet_colors(&peer("meshlab-torus-binary.stl")), None);
}

/// A finite f32 (no NaN, whose bits a round trip need not keep, and no
/// infinity, which the reader warns about).
fn finite() -> impl Strategy<Value = f32> {
    any::<f32>().prop_filter("finite", |x| x.is_finite())
}

fn triple() -> impl Strategy<Value = [f32; 3]> {
    [finite(), finite(), finite()]
}

prop_compose! {
    /// A soup (positions = corners) with given normals, attributes and
    /// 1–3 solids splitting the facets.
    fn soup_mesh()(facets in 0usize..40)(
        corners in proptest::collection::vec(triple(), 3 * facets),
        normals in proptest::collection::vec(triple(), facets),
        attributes in proptest::collection::vec(any::<u16>(), facets),
        cut in 0..=facets,
        names in ("[a-zA-Z0-9_][a-zA-Z0-9_ .-]{0,8}[a-zA-Z0-9]", "[a-z]{0,4}"),
    ) -> (Vec<[f32; 3]>, Vec<[f32; 3]>, Vec<u16>, Vec<stl::Solid>) {
        let solids = vec![
            stl::Solid { name: names.0, facets: 0..cut as u32 },
            stl::Solid { name: names.1, facets: cut as u32..normals.len() as u32 },
        ];
        (corners, normals, attributes, solids)
    }
}

fn bits(v: &[[f32; 3]]) -> Vec<[u32; 3]> {
    v.iter().map(|p| p.map(f32::to_bits)).collect()
}

proptest! {
    #[test]
    fn write_then_read_is_bit_exact((corners, normals, attributes, solids) in soup_mesh()) {
        let soup = stl::soup(&corners).unwrap();
        let mesh = StlMesh {
            normals: Some(&normals),
            attributes: Some(&attributes),
            solids: &solids,
            ..StlMesh::new(&soup.positions, &soup.triangles)
        };
        let options = ReadOptions::default().strict(true);
        let binary = stl::read(&stl::write_binary(&mesh).unwrap(), "b.stl", &options).unwrap();
        prop_assert_eq!(binary.encoding, StlEncoding::Binary);
        prop_assert_eq!(bits(&binary.corners), bits(&corners));
        prop_assert_eq!(bits(&binary.normals), bits(&normals));
        prop_assert_eq!(&binary.attributes, &attributes);
        prop_assert_eq!(&binary.header.unwrap(), &stl::BINARY_HEADER);
        let ascii = stl::read(&stl::write_ascii(&mesh).unwrap(), "a.stl", &options).unwrap();
        prop_assert_eq!(ascii.encoding, StlEncoding::Ascii);
        prop_assert_eq!(bits(&ascii.corners), bits(&corners));
        prop_assert_eq!(bits(&ascii.normals), bits(&normals));
        let names: Vec<_> = solids.iter().map(|s| (s.name.trim().to_string(), s.facets.clone())).collect();
        let back: Vec<_> = ascii.solids.iter().map(|s| (s.name.clone(), s.facets.clone())).collect();
        prop_assert_eq!(back, names);
    }

    #[test]
    fn mutated_fixtures_never_panic(
        which in 0usize..1000,
        edits in proptest::collection::vec((any::<usize>(), any::<u8>()), 1..8),
        cut in any::<usize>(),
    ) {
        let files = stl_fixtures();
        let mut bytes = files[which % files.len()].clone();
        for (at, b) in edits {
            if !bytes.is_empty() {
                let at = at % bytes.len();
                bytes[at] = b;
            }
        }
        if cut % 4 == 0 {
            bytes.truncate(cut % (bytes.len() + 1));
        }
        for strict in [false, true] {
            if let Ok(d) = stl::read(&bytes, "m.stl", &ReadOptions::default().strict(strict)) {
                let w = stl::weld(&d.corners).unwrap();
                prop_assert_eq!(w.triangles.len(), d.facet_count());
                let _ = stl::facet_colors(&d);
            }
        }
    }
}

#[test]
fn written_normals_are_computed_unit_and_headers_never_say_solid() {
    let positions = [
        [0.0, 0.0, 0.0],
        [2.0, 0.0, 0.0],
        [0.0, 2.0, 0.0],
        [4.0, 0.0, 0.0],
    ];
    let triangles = [[0, 1, 2], [0, 1, 3]];
    let solid_header = [b's', b'o', b'l', b'i', b'd', b' ']
        .iter()
        .copied()
        .chain([b' '; 74]);
    let header: [u8; 80] = solid_header.collect::<Vec<_>>().try_into().unwrap();
    let mesh = StlMesh {
        header: Some(&header),
        ..StlMesh::new(&positions, &triangles)
    };
    let bytes = stl::write_binary(&mesh).unwrap();
    assert!(bytes.starts_with(b"chimesh "));
    let d = stl::read(&bytes, "n.stl", &ReadOptions::default()).unwrap();
    assert_eq!(d.normals, [[0.0, 0.0, 1.0], [0.0, 0.0, 0.0]]);
    let text = String::from_utf8(stl::write_ascii(&mesh).unwrap()).unwrap();
    assert!(text.starts_with(
        "solid\n  facet normal 0.0 0.0 1.0\n    outer loop\n      vertex 0.0 0.0 0.0\n"
    ));
    assert!(text.ends_with("    endloop\n  endfacet\nendsolid\n"));
}

#[test]
fn writers_refuse_what_they_cannot_write() {
    let positions = [[0.0; 3]; 3];
    let bad = StlMesh::new(&positions, &[[0, 1, 3]]);
    assert_eq!(
        stl::write_binary(&bad).unwrap_err().to_string(),
        "triangle 0 names vertex 3, but there are 3 vertices"
    );
    let normals = [[0.0; 3]; 2];
    let short = StlMesh {
        normals: Some(&normals),
        ..StlMesh::new(&positions, &[[0, 1, 2]])
    };
    assert_eq!(
        stl::write_ascii(&short).unwrap_err().to_string(),
        "2 normals for 1 triangles"
    );
    let solids = [stl::Solid {
        name: "a\nb".into(),
        facets: 0..1,
    }];
    let named = StlMesh {
        solids: &solids,
        ..StlMesh::new(&positions, &[[0, 1, 2]])
    };
    assert!(stl::write_ascii(&named).is_err());
}

fn stl_fixtures() -> &'static [Vec<u8>] {
    static FILES: std::sync::OnceLock<Vec<Vec<u8>>> = std::sync::OnceLock::new();
    FILES.get_or_init(|| {
        let dir = fixture("");
        let mut paths: Vec<PathBuf> = std::fs::read_dir(&dir)
            .unwrap()
            .chain(std::fs::read_dir(dir.join("peers")).unwrap())
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "stl"))
            .collect();
        paths.sort();
        paths.iter().map(|p| std::fs::read(p).unwrap()).collect()
    })
}
