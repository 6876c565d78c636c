//! `info --generators -o x.svg`: the Z/2 cycles drawn over the mesh, one
//! `<g class="generator">` (one stroked path) per generator in its own
//! colour, flat for a mesh in z = 0 and in the 3D view otherwise.

use std::collections::BTreeSet;

use chimesh::render::{cycle_color, cycles_svg};
use chimesh::surface::{self, SurfaceKind, SurfaceOptions};
use chimesh::topology::generators;
use chimesh::Mesh;
use quick_xml::events::Event;
use quick_xml::Reader;

use crate::common;
use common::{chimesh, stderr};

/// One generator group as parsed: its stroke and the `M` count of its
/// path (one segment per edge).
#[derive(Debug)]
struct Group {
    stroke: String,
    segments: usize,
}

/// The generator groups of a document that must parse as XML, and how many
/// filled polygons (faces) it has.
fn parse(svg: &str) -> (Vec<Group>, usize) {
    let mut reader = Reader::from_str(svg);
    reader.config_mut().check_end_names = true;
    let (mut groups, mut faces) = (Vec::new(), 0);
    let mut inside = false;
    loop {
        let event = reader
            .read_event()
            .unwrap_or_else(|e| panic!("XML error at {}: {e}", reader.buffer_position()));
        let attr = |e: &quick_xml::events::BytesStart<'_>, name: &[u8]| {
            e.attributes()
                .map(|a| a.unwrap())
                .find(|a| a.key.as_ref() == name)
                .map(|a| String::from_utf8(a.value.to_vec()).unwrap())
        };
        match event {
            Event::Start(e)
                if e.name().as_ref() == b"g"
                    && attr(&e, b"class").as_deref() == Some("generator") =>
            {
                assert!(!inside, "generator groups are not nested");
                inside = true;
                let stroke = attr(&e, b"stroke").expect("a generator has a stroke");
                groups.push(Group {
                    stroke,
                    segments: 0,
                });
            }
            Event::End(e) if e.name().as_ref() == b"g" => inside = false,
            Event::Empty(e) if e.name().as_ref() == b"path" && inside => {
                let group = groups.last_mut().expect("inside a group");
                assert_eq!(group.segments, 0, "one path per generator");
                group.segments = attr(&e, b"d").expect("d").matches('M').count();
            }
            Event::Empty(e) if e.name().as_ref() == b"polygon" => {
                faces += usize::from(attr(&e, b"fill").is_some_and(|f| f != "none"));
            }
            Event::Eof => return (groups, faces),
            _ => {}
        }
    }
}

fn built(kind: SurfaceKind, flat: bool) -> Mesh {
    surface::build(kind, &SurfaceOptions::default().h(0.25).flat(flat))
        .unwrap()
        .mesh
}

/// The picture's groups match the generators one to one: count, edges per
/// cycle, distinct colours in generator order; faces all drawn.
fn assert_drawn(mesh: &Mesh, expected_cycles: usize) -> String {
    let g = generators(mesh).unwrap();
    assert_eq!(g.z2.len(), expected_cycles);
    let svg = cycles_svg(mesh, &g.z2, Some("t".into()));
    let (groups, faces) = parse(&svg);
    assert_eq!(faces, mesh.n_faces());
    assert_eq!(groups.len(), g.z2.len());
    for (k, (group, cycle)) in groups.iter().zip(&g.z2).enumerate() {
        assert_eq!(group.segments, cycle.len(), "generator {k}");
        assert_eq!(group.stroke, cycle_color(k).hex());
    }
    let colors: BTreeSet<&str> = groups.iter().map(|g| g.stroke.as_str()).collect();
    assert_eq!(colors.len(), groups.len(), "one colour per generator");
    assert_eq!(svg, cycles_svg(mesh, &g.z2, Some("t".into())), "same bytes");
    svg
}

#[test]
fn embedded_surfaces_are_drawn_in_3d_with_one_group_per_generator() {
    for (kind, b1) in [
        (SurfaceKind::Torus, 2),
        (SurfaceKind::Klein, 2),
        (SurfaceKind::Sphere, 0),
    ] {
        let mesh = built(kind, false);
        let svg = assert_drawn(&mesh, b1);
        assert!(!svg.contains("minimum angle per face"), "{kind:?}: 3D view");
    }
}

#[test]
fn flat_surfaces_are_drawn_in_the_plane() {
    for (kind, b1) in [(SurfaceKind::Torus, 2), (SurfaceKind::Rp2, 1)] {
        let mesh = built(kind, true);
        let svg = assert_drawn(&mesh, b1);
        assert!(svg.contains("minimum angle per face"), "{kind:?}: planar");
    }
}

#[test]
fn many_generators_keep_distinct_colors() {
    let colors: BTreeSet<String> = (0..64).map(|k| cycle_color(k).hex()).collect();
    assert_eq!(colors.len(), 64);
}

#[test]
fn info_writes_the_svg_and_names_the_formats_it_takes() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("t.ply");
    let svg = dir.path().join("cycles.svg");
    let (inp, outp) = (input.to_str().unwrap(), svg.to_str().unwrap());
    let out = chimesh(&["surface", "torus", "--h", "0.3", "-o", inp]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let out = chimesh(&["info", inp, "--generators", "-o", outp]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let (groups, _) = parse(&std::fs::read_to_string(&svg).unwrap());
    assert_eq!(groups.len(), 2);
    let bad = dir.path().join("cycles.off");
    let out = chimesh(&["info", inp, "--generators", "-o", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains(".obj, .ply or .svg"),
        "{}",
        stderr(&out)
    );
    assert!(!bad.exists());
}

#[test]
fn snapshot_flat_torus_cycles() {
    let mesh = surface::build(
        SurfaceKind::Torus,
        &SurfaceOptions::default().h(0.34).flat(true),
    )
    .unwrap()
    .mesh;
    let g = generators(&mesh).unwrap();
    insta::assert_snapshot!(cycles_svg(&mesh, &g.z2, Some("torus".into())));
}
