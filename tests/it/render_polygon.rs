//! `surface --word W --flat -o x.svg`: the word's polygon with its side
//! arrows and letters, every side of one letter in one colour and arrow
//! style, inverse letters pointing clockwise.

use chimesh::glam::DVec2;
use chimesh::render::{polygon_gluing_svg, PolygonDiagram, PolygonDiagramError, PolygonSide};
use chimesh::surface::{build_word, Word};
use chimesh::Mesh;

use crate::common;
use common::{chimesh, stderr};

/// A side line, then (when glued) its arrowhead paths and its letter.
#[derive(Debug, Default)]
struct Side {
    ends: [DVec2; 2],
    stroke: String,
    tips: Vec<DVec2>,
    letter: Option<String>,
}

fn attr(tag: &str, name: &str) -> Option<String> {
    let key = format!(" {name}=\"");
    let at = tag.find(&key)? + key.len();
    Some(tag[at..].split('"').next()?.to_string())
}

fn num(tag: &str, name: &str) -> f64 {
    attr(tag, name).and_then(|v| v.parse().ok()).expect(name)
}

/// The outline's sides in drawing order (the diagram writes one element a line).
fn sides(svg: &str) -> Vec<Side> {
    let mut out: Vec<Side> = Vec::new();
    for line in svg.lines() {
        if line.starts_with("<line ") && line.contains("stroke-width=\"4\"") {
            out.push(Side {
                ends: [
                    DVec2::new(num(line, "x1"), num(line, "y1")),
                    DVec2::new(num(line, "x2"), num(line, "y2")),
                ],
                stroke: attr(line, "stroke").expect("stroke"),
                ..Side::default()
            });
        } else if let Some(side) = out.last_mut() {
            if line.starts_with("<path d=\"M") && line.contains("stroke-linejoin") {
                let d = attr(line, "d").expect("d");
                let xy: Vec<f64> = d[1..]
                    .split('L')
                    .next()
                    .expect("a first point")
                    .split(' ')
                    .map(|v| v.parse().expect("a number"))
                    .collect();
                side.tips.push(DVec2::new(xy[0], xy[1]));
            } else if line.starts_with("<text") && line.contains("font-style=\"italic\"") {
                let text = line.split('>').nth(1).expect("text").split('<').next();
                side.letter = text.map(str::to_string);
            }
        }
    }
    out
}

fn polygon_faces(word: &str, h: f64) -> usize {
    let built = build_word(&Word::parse(word).unwrap(), h).unwrap();
    built.polygon_mesh().unwrap().n_faces()
}

fn flat_svg(word: &str, h: &str) -> String {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("w.svg");
    let out = chimesh(&[
        "surface",
        "--word",
        word,
        "--h",
        h,
        "--flat",
        "-o",
        path.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    std::fs::read_to_string(&path).unwrap()
}

#[test]
fn a_word_draws_each_letter_in_its_own_style_and_direction() {
    let svg = flat_svg("abAB", "0.2");
    assert_eq!(svg.matches("<polygon ").count(), polygon_faces("abAB", 0.2));
    let sides = sides(&svg);
    assert_eq!(sides.len(), 4);
    let letters: Vec<&str> = sides.iter().map(|s| s.letter.as_deref().unwrap()).collect();
    assert_eq!(letters, ["a", "b", "a", "b"]);
    assert_eq!(sides[0].stroke, sides[2].stroke);
    assert_eq!(sides[1].stroke, sides[3].stroke);
    assert_ne!(sides[0].stroke, sides[1].stroke);
    assert_eq!(sides[0].tips.len(), 1);
    assert_eq!(sides[1].tips.len(), 2);
    // a, b point anticlockwise (along the side as drawn), A, B against it.
    for (k, side) in sides.iter().enumerate() {
        let [p, q] = side.ends;
        let mid = (p + q) / 2.0;
        let along = side.tips.iter().map(|&t| (t - mid).dot(q - p)).sum::<f64>();
        assert_eq!(along > 0.0, k < 2, "side {k}: {along}");
    }
    assert!(svg.contains("a: 2 sides, 1 arrowhead, glued"));
    assert!(svg.contains("b: 2 sides, 2 arrowheads, glued"));
    assert_eq!(svg, flat_svg("abAB", "0.2"), "same bytes");
}

#[test]
fn boundary_letters_are_free_sides_and_aaa_glues_three() {
    let abca = sides(&flat_svg("a b c A", "0.2"));
    let glued: Vec<Option<&str>> = abca.iter().map(|s| s.letter.as_deref()).collect();
    assert_eq!(glued, [Some("a"), None, None, Some("a")]);
    assert!(abca[1].tips.is_empty() && abca[2].tips.is_empty());
    let aaa = sides(&flat_svg("aaa", "0.3"));
    assert_eq!(aaa.len(), 3);
    assert!(aaa.iter().all(|s| s.letter.as_deref() == Some("a")));
    assert!(aaa.iter().all(|s| s.stroke == aaa[0].stroke));
}

#[test]
fn side_and_corner_counts_must_agree() {
    let mesh = Mesh::from_triangles(
        vec![
            chimesh::glam::dvec3(0., 0., 0.),
            chimesh::glam::dvec3(1., 0., 0.),
            chimesh::glam::dvec3(0., 1., 0.),
        ],
        &[[0, 1, 2]],
    )
    .unwrap();
    let side = Some(PolygonSide {
        letter: "a".into(),
        inverse: false,
    });
    let diagram = PolygonDiagram {
        corners: vec![DVec2::ZERO, DVec2::X, DVec2::Y],
        sides: vec![side.clone(), side],
        ..PolygonDiagram::default()
    };
    let err = polygon_gluing_svg(&mesh, &diagram).unwrap_err();
    assert_eq!(
        err,
        PolygonDiagramError::SideCountMismatch {
            sides: 2,
            corners: 3
        }
    );
}
