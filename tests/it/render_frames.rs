//! Front-evolution frames replayed from real advancing-front runs: the
//! frame count is ⌈steps / K⌉ + 1, the first frame's front is the domain
//! boundary, every front is closed, and the last frame is the final mesh.

use std::collections::BTreeMap;

use chimesh::front::{self, Domain, MeshOptions, MeshOutput, StepKind};
use chimesh::render::{self, replay_frames, PlanarStyle};
use chimesh::VertexId;

fn run(domain: &str, h: f64) -> MeshOutput {
    let d = Domain::from_spec(domain, h).unwrap();
    front::mesh_polygon(
        &d,
        // The step log describes the front's own triangles (as `--frames`).
        &MeshOptions::new(h).record_steps(true).cleanup(false),
    )
    .unwrap()
}

fn steps(out: &MeshOutput) -> Vec<(StepKind, usize)> {
    out.steps.iter().map(|s| (s.kind, s.f as usize)).collect()
}

/// The front's edges as drawn: the `<line>`s of the front group.
fn front_lines(svg: &str) -> Vec<(String, String)> {
    let mut lines = svg
        .lines()
        .skip_while(|l| !l.starts_with("<g stroke=\"#1f3fbf\""));
    lines.next();
    lines
        .take_while(|l| l.starts_with("<line"))
        .map(|l| {
            let attr = |name: &str| {
                l.split(&format!(" {name}=\""))
                    .nth(1)
                    .unwrap()
                    .split('"')
                    .next()
                    .unwrap()
                    .to_string()
            };
            (
                format!("{},{}", attr("x1"), attr("y1")),
                format!("{},{}", attr("x2"), attr("y2")),
            )
        })
        .collect()
}

fn polygons(svg: &str) -> Vec<&str> {
    svg.lines()
        .filter(|l| l.starts_with("<polygon"))
        .map(|l| l.split(" fill=").next().unwrap())
        .collect()
}

#[test]
fn replayed_frames_follow_the_run() {
    for (domain, h) in [("square", 0.2), ("annulus", 0.2), ("lshape", 0.25)] {
        let out = run(domain, h);
        let boundary = out.boundary_vertex_ids();
        let steps = steps(&out);
        let n_boundary: usize = boundary.iter().map(Vec::len).sum();
        let final_svg = render::planar_svg(&out.mesh, &PlanarStyle::default());
        for every in [1, 7, 1000] {
            let replay = replay_frames(&out.mesh, &boundary, &steps, every).unwrap();
            assert_eq!(
                replay.len(),
                steps.len().div_ceil(every) + 1,
                "{domain} every {every}"
            );
            let frames: Vec<_> = replay.map(Result::unwrap).collect();
            assert_eq!(frames.len(), steps.len().div_ceil(every) + 1);
            let schedule = render::frame_steps(steps.len(), every).unwrap();
            for (k, (frame, &step)) in frames.iter().zip(&schedule).enumerate() {
                assert_eq!(frame.file_name, render::frame_file_name(k));
                let faces = if step == 0 { 0 } else { steps[step - 1].1 };
                assert_eq!(polygons(&frame.svg).len(), faces, "{domain} frame {k}");
                // The front is closed: every point is left as often as reached.
                let mut degree: BTreeMap<String, i64> = BTreeMap::new();
                for (a, b) in front_lines(&frame.svg) {
                    *degree.entry(a).or_default() += 1;
                    *degree.entry(b).or_default() -= 1;
                }
                if !degree.values().all(|&d| d == 0) {
                    std::fs::write("/tmp/render-bad-frame.svg", &frame.svg).unwrap();
                    let open: Vec<_> = degree.iter().filter(|e| *e.1 != 0).collect();
                    panic!("{domain} frame {k}: open front at {open:?}");
                }
            }
            assert_eq!(
                front_lines(&frames[0].svg).len(),
                n_boundary,
                "{domain}: first front is the boundary"
            );
            let last = &frames.last().unwrap().svg;
            assert!(
                front_lines(last).is_empty(),
                "{domain}: the front is used up"
            );
            assert_eq!(
                polygons(last),
                polygons(&final_svg),
                "{domain}: last frame is the final mesh"
            );
        }
    }
}

#[test]
fn replay_is_deterministic_and_checks_its_input() {
    let out = run("square", 0.25);
    let boundary = out.boundary_vertex_ids();
    let steps = steps(&out);
    let a: Vec<String> = replay_frames(&out.mesh, &boundary, &steps, 3)
        .unwrap()
        .map(|f| f.unwrap().svg)
        .collect();
    let b: Vec<String> = replay_frames(&out.mesh, &boundary, &steps, 3)
        .unwrap()
        .map(|f| f.unwrap().svg)
        .collect();
    assert_eq!(a, b);
    assert!(replay_frames(&out.mesh, &boundary, &steps, 0).is_err());
    assert!(
        replay_frames(&out.mesh, &boundary, &steps[..steps.len() - 1], 3).is_err(),
        "log short of the mesh"
    );
    let mut shuffled = steps.clone();
    shuffled.swap(0, steps.len() - 1);
    assert!(
        replay_frames(&out.mesh, &boundary, &shuffled, 3).is_err(),
        "face counts go down"
    );
    let bad = vec![vec![VertexId::new(0), VertexId::new(out.mesh.n_vertices())]];
    assert!(replay_frames(&out.mesh, &bad, &steps, 3).is_err());
}

/// Every partial mesh of a real run (pinched vertices included, where a
/// lone corner triangle touches the rest at one vertex): the free-loop
/// front is closed and runs against the face sides.
#[test]
fn free_loop_front_of_every_partial_mesh_is_closed() {
    let out = run("square", 0.2);
    let mesh = &out.mesh;
    let all: Vec<[u32; 3]> = mesh
        .faces()
        .map(|f| {
            let v: Vec<u32> = mesh.face_vertices(f).map(|v| v.index() as u32).collect();
            [v[0], v[1], v[2]]
        })
        .collect();
    for n in 1..=all.len() {
        let partial = chimesh::Mesh::from_triangles(mesh.positions().to_vec(), &all[..n]).unwrap();
        let front = render::front_from_free_loops(&partial);
        let sides: std::collections::BTreeSet<(u32, u32)> = all[..n]
            .iter()
            .flat_map(|t| (0..3).map(move |k| (t[k], t[(k + 1) % 3])))
            .collect();
        let mut degree: BTreeMap<usize, i64> = BTreeMap::new();
        for [a, b] in &front {
            assert!(
                sides.contains(&(b.index() as u32, a.index() as u32)),
                "{n} faces: {a}->{b} has no face on its right"
            );
            *degree.entry(a.index()).or_default() += 1;
            *degree.entry(b.index()).or_default() -= 1;
        }
        assert!(degree.values().all(|&d| d == 0), "{n} faces: open front");
        let free = partial
            .halfedges()
            .filter(|&h| partial.face(h).is_none())
            .count();
        assert_eq!(front.len(), free);
    }
}
