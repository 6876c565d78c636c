//! `surface --word`: random polygon words glued and checked against the
//! classification theorem, with every expectation computed here from the
//! word alone (corner classes by our own union-find, H over Z from the
//! word's cellular chain complex: one vertex per corner class, one edge per
//! name, one face whose boundary is the word).

use crate::common;
use crate::topology_support;

use chimesh::surface::{build_word, SurfaceError, Word, WordSurface};
use chimesh::topology::{generators, report};
use proptest::prelude::*;
use topology_support::Classes;

/// What the presentation says.
#[derive(Debug, PartialEq, Eq)]
struct Expected {
    euler: i64,
    /// `None` when some name occurs three times or more (not a surface).
    orientable: Option<bool>,
    boundary_loops: Option<usize>,
    homology_z: [String; 3],
    /// dim ker ∂₂ over Z/2: 1 when every name's net exponent is even.
    b2_mod_2: usize,
}

/// The expectations of a word given as (name, inverse) per side.
fn expected(sides: &[(u8, bool)]) -> Expected {
    let k = sides.len();
    let mut names: Vec<u8> = sides.iter().map(|s| s.0).collect();
    names.sort_unstable();
    names.dedup();
    let count = |n: u8| sides.iter().filter(|s| s.0 == n).count();
    // Corner i is where side i starts; a side's tail and head in its own direction.
    let ends = |i: usize| {
        let (a, b) = (i, (i + 1) % k);
        if sides[i].1 {
            (b, a)
        } else {
            (a, b)
        }
    };
    let mut corners = Classes::new(k);
    for &n in &names {
        let occ: Vec<usize> = (0..k).filter(|&i| sides[i].0 == n).collect();
        for &j in &occ[1..] {
            corners.union(ends(occ[0]).0, ends(j).0);
            corners.union(ends(occ[0]).1, ends(j).1);
        }
    }
    let (label, v) = corners.labels();
    let e = names.len();
    let euler = v as i64 - e as i64 + 1;
    let surface = names.iter().all(|&n| count(n) <= 2);
    let orientable = surface.then(|| {
        names
            .iter()
            .filter(|&&n| count(n) == 2)
            .all(|&n| sides.iter().filter(|s| s.0 == n && s.1).count() == 1)
    });
    // Free sides join corner classes; on a surface each component is one circle.
    let boundary_loops = surface.then(|| {
        let mut loops = Classes::new(v);
        let mut on_boundary = vec![false; v];
        for (i, s) in sides.iter().enumerate() {
            if count(s.0) == 1 {
                let (a, b) = (label[i] as usize, label[(i + 1) % k] as usize);
                loops.union(a, b);
                on_boundary[a] = true;
                on_boundary[b] = true;
            }
        }
        let (roots, _) = loops.labels();
        let mut r: Vec<u32> = (0..v)
            .filter(|&c| on_boundary[c])
            .map(|c| roots[c])
            .collect();
        r.sort_unstable();
        r.dedup();
        r.len()
    });
    // ∂₂ of the one face: the net exponent of each name. The forest of ∂₁
    // has rank v − 1 (the polygon is connected), and the torsion of H₁ is
    // that of coker ∂₂: Z/gcd when the column is not zero.
    let column: Vec<i64> = names
        .iter()
        .map(|&n| {
            sides
                .iter()
                .filter(|s| s.0 == n)
                .map(|s| if s.1 { -1 } else { 1 })
                .sum()
        })
        .collect();
    let g = column.iter().fold(0i64, |g, &x| gcd(g, x.abs()));
    let rank2 = usize::from(g != 0);
    let free = e - (v - 1) - rank2;
    let h1 = group(free, if g > 1 { Some(g) } else { None });
    let h2 = if g == 0 { "Z" } else { "0" };
    Expected {
        euler,
        orientable,
        boundary_loops,
        homology_z: ["Z".into(), h1, h2.into()],
        b2_mod_2: usize::from(g % 2 == 0),
    }
}

fn gcd(a: i64, b: i64) -> i64 {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

fn group(free: usize, torsion: Option<i64>) -> String {
    let mut parts = Vec::new();
    match free {
        0 => {}
        1 => parts.push("Z".to_string()),
        r => parts.push(format!("Z^{r}")),
    }
    if let Some(t) = torsion {
        parts.push(format!("Z/{t}"));
    }
    if parts.is_empty() {
        "0".into()
    } else {
        parts.join(" + ")
    }
}

fn text(sides: &[(u8, bool)]) -> String {
    sides
        .iter()
        .map(|&(n, inv)| {
            let c = (b'a' + n) as char;
            if inv {
                c.to_ascii_uppercase()
            } else {
                c
            }
        })
        .collect()
}

/// Builds at `h`, or at the largest `h` the refusal names.
pub fn glue(word: &Word, h: f64) -> WordSurface {
    match build_word(word, h) {
        Ok(s) => s,
        Err(SurfaceError::WordTooCoarse {
            suggestion: Some(finer),
            ..
        }) => build_word(word, finer).unwrap_or_else(|e| panic!("`{word}` at {finer}: {e}")),
        Err(e) => panic!("`{word}`: {e}"),
    }
}

fn check(sides: &[(u8, bool)]) -> Result<(), TestCaseError> {
    let word = Word::parse(&text(sides)).unwrap();
    let glued = glue(&word, 0.2);
    prop_assert!(glued.mesh.validate().is_ok(), "{}", word);
    let r = report(&glued.mesh);
    let want = expected(sides);
    prop_assert_eq!(r.euler_characteristic, want.euler, "{}", word);
    prop_assert_eq!(&r.homology_z, &want.homology_z, "{}", word);
    prop_assert_eq!(r.components, 1);
    if let (Some(o), Some(b)) = (want.orientable, want.boundary_loops) {
        prop_assert!(r.manifold, "{} is a surface", word);
        prop_assert_eq!(r.orientable, Some(o), "{}", word);
        prop_assert_eq!(r.boundary_loops, b, "{}", word);
    } else {
        prop_assert!(r.non_manifold_edges > 0, "{}", word);
    }
    let g = generators(&glued.mesh).unwrap();
    if let Err(e) = topology_support::cycles::check_generators(&glued.mesh, &r, &g) {
        return Err(TestCaseError::fail(format!("{word}: {e}")));
    }
    // H₂ from the presentation, not from the report the checker trusts.
    let b2 = usize::from(want.homology_z[2] == "Z");
    prop_assert_eq!(
        (g.h2.z.len(), g.h2.z2.len()),
        (b2, want.b2_mod_2),
        "{}",
        word
    );
    Ok(())
}

/// 2–12 sides over five names, random case.
fn words() -> impl Strategy<Value = Vec<(u8, bool)>> {
    prop::collection::vec((0u8..5, any::<bool>()), 2..=12)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    #[test]
    fn random_words_glue_to_what_their_presentation_says(sides in words()) {
        check(&sides)?;
    }
}

#[test]
fn the_classics() {
    for (text, chi, h1) in [
        ("aaa", 1, "Z/3"),
        ("aaaa", 1, "Z/4"),
        ("aa", 1, "Z/2"),
        ("aA", 2, "0"),
        ("abAB", 0, "Z^2"),
        ("abaB", 0, "Z + Z/2"),
        ("abcABC", 0, "Z^2"),
        ("a", 1, "0"),
    ] {
        let glued = glue(&Word::parse(text).unwrap(), 0.1);
        let r = report(&glued.mesh);
        assert_eq!(r.euler_characteristic, chi, "{text}");
        assert_eq!(r.homology_z[1], h1, "{text}");
    }
}

#[test]
fn presets_and_sums() {
    let r = |spec: &str, b: usize| {
        let w = Word::from_spec(spec).unwrap().with_boundary(b).unwrap();
        report(&glue(&w, 0.1).mesh)
    };
    let g2 = r("genus-2", 0);
    assert_eq!((g2.genus, g2.homology_z[1].as_str()), (Some(2), "Z^4"));
    let n3 = r("crosscaps-3", 1);
    assert_eq!(
        (n3.crosscaps, n3.boundary_loops, n3.orientable),
        (Some(3), 1, Some(false))
    );
    let sum = Word::of_kind(chimesh::surface::SurfaceKind::Torus)
        .concat(&Word::crosscaps(1).unwrap())
        .unwrap();
    let s = report(&glue(&sum, 0.1).mesh);
    // T² # RP² = crosscaps-3.
    assert_eq!((s.euler_characteristic, s.crosscaps), (-1, Some(3)));
}

#[test]
fn too_coarse_names_a_working_h() {
    let w = Word::genus(1).unwrap();
    let Err(SurfaceError::WordTooCoarse {
        suggestion: Some(h),
        ..
    }) = build_word(&w, 0.9)
    else {
        panic!("h = 0.9 is too coarse for the torus word");
    };
    assert!(build_word(&w, h).is_ok());
}

/// The JSON of `info --generators` for a fixed set of words, through the
/// CLI (each at the coarsest h its gluing accepts, so the files stay small).
#[test]
fn generator_json_snapshots() {
    let dir = tempfile::tempdir().unwrap();
    for (name, text) in [
        ("pseudo-projective-aaa", "aaa"),
        ("rp2-aa", "aa"),
        ("torus-abAB", "abAB"),
        ("klein-abaB", "abaB"),
        ("sphere-aA", "aA"),
        ("mobius-xaya", "xaya"),
        ("dunce-hat-aaA", "aaA"),
        ("non-manifold-aaAA", "aaAA"),
    ] {
        let word = Word::parse(text).unwrap();
        let h = match build_word(&word, 1.0) {
            Ok(_) => 1.0,
            Err(SurfaceError::WordTooCoarse {
                suggestion: Some(h),
                ..
            }) => h,
            Err(e) => panic!("{text}: {e}"),
        };
        let ply = dir.path().join(format!("{name}.ply"));
        let (h, ply) = (h.to_string(), ply.to_str().unwrap().to_string());
        common::chimesh_ok(&["surface", "--word", text, "--h", &h, "-o", &ply]);
        let out = common::chimesh_ok(&["info", "--json", "--generators", &ply]);
        let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let keep = [
            "euler_characteristic",
            "homology_z",
            "betti_z2",
            "generators",
        ];
        let picked: serde_json::Map<String, serde_json::Value> = keep
            .iter()
            .map(|k| (k.to_string(), json[*k].clone()))
            .collect();
        insta::assert_json_snapshot!(name, picked);
    }
}

#[test]
fn cli_presets_cycles_and_refusals() {
    let dir = tempfile::tempdir().unwrap();
    let path = |name: &str| dir.path().join(name).to_str().unwrap().to_string();
    let (ply, obj_cycles, ply_cycles) = (path("g2.ply"), path("c.obj"), path("c.ply"));
    let out = common::chimesh_ok(&["surface", "genus-2", "--h", "0.1", "-o", &ply]);
    assert!(String::from_utf8_lossy(&out.stdout).contains("χ = -2"));
    common::chimesh_ok(&[
        "info",
        &ply,
        "--generators",
        "-o",
        &obj_cycles,
        "-o",
        &ply_cycles,
    ]);
    let obj = chimesh::io::read(std::path::Path::new(&obj_cycles)).unwrap();
    assert!(
        obj.extras.obj.lines.len() >= 4,
        "one closed walk or more per cycle"
    );
    assert!(obj
        .extras
        .obj
        .lines
        .iter()
        .all(|l| l.len() >= 4 && l.first() == l.last()));
    let doc = chimesh::io::read(std::path::Path::new(&ply_cycles)).unwrap();
    let edge = doc.attributes.element("edge").expect("an edge element");
    let cycle = edge.property("cycle").expect("a cycle property");
    let chimesh::io::attributes::PropertyData::Scalar(column) = &cycle.data else {
        panic!("cycle is a scalar property");
    };
    let max = (0..column.len())
        .map(|i| column.get_f64(i))
        .fold(0.0, f64::max);
    assert_eq!(max, 3.0, "four cycles numbered 0..3");

    for (args, message) in [
        (vec!["surface", "--word", "ab+"], "byte 2 of the word `ab+`"),
        (
            vec!["surface", "connected-sum", "torus"],
            "connected-sum takes two surfaces",
        ),
        (vec!["surface", "genus-x"], "unknown surface `genus-x`"),
        (
            vec!["surface", "torus", "extra"],
            "only connected-sum takes two surfaces",
        ),
    ] {
        let out = common::chimesh(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(
            common::stderr(&out).contains(message),
            "{args:?}: {}",
            common::stderr(&out)
        );
    }
    let out = common::chimesh(&["info", &ply, "--shortest"]);
    assert_eq!(out.status.code(), Some(2), "--shortest needs --generators");
}

#[test]
fn mesh_json_reports_the_mesh_of_k() {
    let dir = tempfile::tempdir().unwrap();
    let ply = dir.path().join("sq.ply");
    let ply = ply.to_str().unwrap();
    let out = common::chimesh_ok(&["mesh", "square", "--h", "0.2", "--json", "-o", ply]);
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let d = json["mesh_diameter"].as_f64().expect("mesh_diameter");
    let mesh = chimesh::io::read(std::path::Path::new(ply))
        .unwrap()
        .to_mesh()
        .unwrap();
    let longest = mesh
        .edges()
        .map(|e| mesh.edge_length(e))
        .fold(0.0, f64::max);
    assert_eq!(d, longest);
    assert!(d >= 0.2, "no shorter than the boundary segments: {d}");
}
