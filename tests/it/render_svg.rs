//! Pictures: every SVG parses as XML with exactly one filled polygon per
//! face, rendering is deterministic, small pictures are snapshot-tested, and
//! the frame schedule ends on the final mesh.

use std::f64::consts::TAU;

use chimesh::front::StepKind;
use chimesh::glam::{dvec3, DVec3};
use chimesh::render::{
    front_frame, front_from_free_loops, gluing_svg, min_angle_histogram, planar_svg, view3d_svg,
    FrameInfo, GluingDiagram, PlanarStyle, Projection, ViewStyle,
};
use chimesh::surface::SurfaceKind;
use chimesh::{Mesh, VertexId};
use quick_xml::events::Event;
use quick_xml::Reader;

/// The unit square as two triangles.
fn two_triangle_square() -> Mesh {
    let p = vec![
        dvec3(0., 0., 0.),
        dvec3(1., 0., 0.),
        dvec3(1., 1., 0.),
        dvec3(0., 1., 0.),
    ];
    Mesh::from_triangles(p, &[[0, 1, 2], [0, 2, 3]]).unwrap()
}

/// Grid vertices (i, j) ↦ i·(m+1) + j over [0,1]² and its triangles in
/// row order, two per cell.
fn grid(n: u32) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let mut p = Vec::new();
    for i in 0..=n {
        for j in 0..=n {
            p.push(dvec3(
                f64::from(j) / f64::from(n),
                f64::from(i) / f64::from(n),
                0.0,
            ));
        }
    }
    let id = |i: u32, j: u32| i * (n + 1) + j;
    let mut t = Vec::new();
    for i in 0..n {
        for j in 0..n {
            t.push([id(i, j), id(i, j + 1), id(i + 1, j + 1)]);
            t.push([id(i, j), id(i + 1, j + 1), id(i + 1, j)]);
        }
    }
    (p, t)
}

/// A square with a square hole (cells of the middle removed): two boundary loops.
fn holed_square() -> Mesh {
    let (p, t) = grid(3);
    let t: Vec<[u32; 3]> = t
        .into_iter()
        .enumerate()
        .filter(|&(k, _)| k / 2 != 4)
        .map(|(_, x)| x)
        .collect();
    Mesh::from_triangles(p, &t).unwrap()
}

/// A coarse torus (R = 2, r = 0.7) of n × m quads split into triangles.
fn torus(n: u32, m: u32) -> Mesh {
    let mut p = Vec::new();
    for i in 0..n {
        let u = TAU * f64::from(i) / f64::from(n);
        for j in 0..m {
            let v = TAU * f64::from(j) / f64::from(m);
            let rho = 2.0 + 0.7 * v.cos();
            p.push(dvec3(rho * u.cos(), rho * u.sin(), 0.7 * v.sin()));
        }
    }
    let id = |i: u32, j: u32| (i % n) * m + (j % m);
    let mut t = Vec::new();
    for i in 0..n {
        for j in 0..m {
            t.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
            t.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    Mesh::from_triangles(p, &t).unwrap()
}

/// What the parser saw in a document.
#[derive(Debug, Default)]
struct Parsed {
    /// `points` of every `<polygon>` whose fill is not `none`.
    filled_polygons: Vec<String>,
    /// Polygons with no fill or `fill="none"`.
    other_polygons: usize,
    elements: usize,
}

/// Parses the whole document, failing the test on any XML error.
fn parse(svg: &str) -> Parsed {
    let mut reader = Reader::from_str(svg);
    reader.config_mut().check_end_names = true;
    let mut out = Parsed::default();
    let mut depth = 0i64;
    let mut saw_root = false;
    loop {
        let ev = reader
            .read_event()
            .unwrap_or_else(|e| panic!("XML error at {}: {e}", reader.buffer_position()));
        let (el, opens) = match &ev {
            Event::Start(e) => (Some(e.clone()), true),
            Event::Empty(e) => (Some(e.clone()), false),
            Event::End(_) => {
                depth -= 1;
                (None, false)
            }
            Event::Eof => break,
            _ => (None, false),
        };
        if let Some(e) = el {
            out.elements += 1;
            if depth == 0 {
                assert!(!saw_root, "one root element");
                assert_eq!(e.name().as_ref(), b"svg");
                saw_root = true;
            }
            if opens {
                depth += 1;
            }
            if e.name().as_ref() == b"polygon" {
                let attr = |name: &[u8]| {
                    e.attributes()
                        .map(|a| a.unwrap())
                        .find(|a| a.key.as_ref() == name)
                        .map(|a| String::from_utf8(a.value.to_vec()).unwrap())
                };
                match attr(b"fill") {
                    Some(f) if f != "none" => {
                        out.filled_polygons.push(attr(b"points").expect("points"))
                    }
                    _ => out.other_polygons += 1,
                }
            }
        }
    }
    assert_eq!(depth, 0, "every element closed");
    assert!(saw_root);
    out
}

fn assert_one_polygon_per_face(svg: &str, mesh: &Mesh) -> Parsed {
    let parsed = parse(svg);
    assert_eq!(parsed.filled_polygons.len(), mesh.n_faces());
    assert_eq!(parsed.other_polygons, 0);
    parsed
}

/// The frame data of a finished or partial grid run (one triangle a step).
fn frame_info(mesh: &Mesh, step: usize, first_new_face: usize) -> FrameInfo {
    let cases = (0..mesh.n_faces())
        .map(|f| StepKind::ALL[f % StepKind::ALL.len()])
        .collect();
    let front = front_from_free_loops(mesh);
    FrameInfo {
        step,
        total_steps: Some(18),
        shortest: front.first().copied(),
        front,
        face_cases: cases,
        first_new_face,
        bounds: None,
    }
}

#[test]
fn planar_svg_has_one_polygon_per_face() {
    let style = PlanarStyle {
        labels: true,
        title: Some("test".into()),
        ..Default::default()
    };
    for mesh in [
        two_triangle_square(),
        holed_square(),
        Mesh::from_triangles(grid(30).0, &grid(30).1).unwrap(),
    ] {
        let svg = planar_svg(&mesh, &style);
        let parsed = assert_one_polygon_per_face(&svg, &mesh);
        assert!(parsed.elements > mesh.n_faces());
        assert_eq!(svg, planar_svg(&mesh, &style), "deterministic");
    }
}

#[test]
fn planar_draws_each_boundary_loop_bold() {
    let mesh = holed_square();
    assert_eq!(mesh.boundary_loops().len(), 2);
    let svg = planar_svg(&mesh, &PlanarStyle::default());
    let bold = svg
        .lines()
        .filter(|l| l.starts_with("<path") && l.contains("stroke=\"#101010\""))
        .count();
    assert_eq!(bold, 2, "outer boundary and hole");
    assert!(svg.contains("boundary loops 2"));
}

#[test]
fn planar_legend_holds_the_histogram() {
    let mesh = two_triangle_square();
    let hist = min_angle_histogram(&mesh);
    assert_eq!(hist.counts[8], 2, "two right isosceles triangles in 40–45°");
    let svg = planar_svg(&mesh, &PlanarStyle::default());
    for i in 0..12 {
        let label = format!("{}–{}°", 5 * i, 5 * i + 5);
        assert!(
            svg.contains(&format!(">{label}</text>")),
            "legend row {label}"
        );
    }
}

#[test]
fn labels_are_left_out_of_large_meshes_visibly() {
    let (p, t) = grid(40);
    let mesh = Mesh::from_triangles(p, &t).unwrap();
    let svg = planar_svg(
        &mesh,
        &PlanarStyle {
            labels: true,
            ..Default::default()
        },
    );
    assert!(svg.contains("labels left out: 3200 faces"));
    assert!(!svg.contains(">v0</text>"));
    let small = planar_svg(
        &two_triangle_square(),
        &PlanarStyle {
            labels: true,
            ..Default::default()
        },
    );
    assert!(small.contains(">v3</text>") && small.contains(">f1</text>"));
}

#[test]
fn non_finite_coordinates_still_give_valid_svg_with_a_warning() {
    let p = vec![
        dvec3(0., 0., 0.),
        dvec3(1., 0., 0.),
        dvec3(f64::NAN, 1., 0.),
    ];
    let mesh = Mesh::from_triangles(p, &[[0, 1, 2]]).unwrap();
    let svg = planar_svg(&mesh, &PlanarStyle::default());
    assert_one_polygon_per_face(&svg, &mesh);
    assert!(svg.contains("warning: 1 vertices with non-finite coordinates"));
    assert!(svg.contains("undefined angle: 1"));
    let v = view3d_svg(&mesh, &ViewStyle::default());
    assert_one_polygon_per_face(&v, &mesh);
}

#[test]
fn view3d_has_one_polygon_per_face_and_is_deterministic() {
    let mesh = torus(24, 12);
    for wireframe in [false, true] {
        for projection in [Projection::Perspective, Projection::Orthographic] {
            let style = ViewStyle {
                wireframe,
                projection,
                ..Default::default()
            };
            let svg = view3d_svg(&mesh, &style);
            assert_one_polygon_per_face(&svg, &mesh);
            assert_eq!(svg, view3d_svg(&mesh, &style));
        }
    }
}

#[test]
fn view3d_paints_far_faces_first() {
    // Two parallel squares, the near one (towards the default eye) drawn last.
    let mut p = Vec::new();
    for z in [0.0, 1.0] {
        p.extend([
            dvec3(0., 0., z),
            dvec3(1., 0., z),
            dvec3(1., 1., z),
            dvec3(0., 1., z),
        ]);
    }
    let mesh = Mesh::from_triangles(p, &[[4, 5, 6], [4, 6, 7], [0, 1, 2], [0, 2, 3]]).unwrap();
    let svg = view3d_svg(
        &mesh,
        &ViewStyle {
            tint_back_faces: false,
            ..Default::default()
        },
    );
    assert_eq!(svg.matches("<polygon").count(), 4);
    // The camera looks down from above: the lower square (faces 2, 3) is
    // farther and must be painted first, although it comes later in id order.
    let first = svg.lines().find(|l| l.starts_with("<polygon")).unwrap();
    let last = svg.lines().rfind(|l| l.starts_with("<polygon")).unwrap();
    let y_of = |l: &str| -> f64 {
        let pts = l
            .split("points=\"")
            .nth(1)
            .unwrap()
            .split('"')
            .next()
            .unwrap();
        pts.split(' ')
            .map(|xy| xy.split(',').nth(1).unwrap().parse::<f64>().unwrap())
            .sum::<f64>()
    };
    assert!(
        y_of(first) > y_of(last),
        "the lower square sits lower on screen and is painted first"
    );
}

#[test]
fn gluing_diagrams_for_every_kind() {
    let (p, t) = grid(4);
    let mesh = Mesh::from_triangles(p, &t).unwrap();
    for kind in SurfaceKind::ALL {
        // Class ids: glue the left and right columns for a visible seam.
        let classes: Vec<u32> = (0..mesh.n_vertices() as u32)
            .map(|v| if v % 5 == 4 { v - 4 } else { v })
            .collect();
        let diagram = GluingDiagram::for_kind(kind).with_classes(classes);
        let svg = gluing_svg(&mesh, &diagram).unwrap();
        assert_one_polygon_per_face(&svg, &mesh);
        assert_eq!(svg, gluing_svg(&mesh, &diagram).unwrap());
        let arrows = diagram.sides.iter().flatten().count();
        let heads = svg
            .lines()
            .filter(|l| l.starts_with("<path") && l.contains("stroke-linejoin"))
            .count();
        let doubles = diagram
            .sides
            .iter()
            .flatten()
            .filter(|a| a.group == chimesh::render::ArrowGroup::Double)
            .count();
        assert_eq!(
            heads,
            arrows + doubles,
            "{kind:?}: one head per single arrow, two per double"
        );
        // 5 seam classes of 2 vertices each.
        assert_eq!(svg.matches("<circle").count(), 10, "{kind:?}");
    }
    let bad = GluingDiagram::for_kind(SurfaceKind::Torus).with_classes(vec![0; 3]);
    assert!(gluing_svg(&mesh, &bad).is_err());
}

/// The online counterpart of [`chimesh::render::replay_frames`], kept here
/// because only this test drives frames step by step: it checks that
/// [`FrameSchedule`]'s rule, applied while a run goes on, gives the frames
/// the schedule promises.
mod recorder {
    use chimesh::front::StepKind;
    use chimesh::render::{
        frame_file_name, front_frame, Bounds, Frame, FrameError, FrameInfo, FrameSchedule,
    };
    use chimesh::{Mesh, VertexId};

    /// Follows a meshing run step by step and renders its frames on a
    /// [`FrameSchedule`]: the mesher reports each step's case and how many
    /// faces it added; the recorder keeps the per-face cases, knows when a
    /// frame is due, and which faces are new since the last frame.
    #[derive(Clone, Debug)]
    pub struct FrameRecorder {
        schedule: FrameSchedule,
        steps: usize,
        face_cases: Vec<StepKind>,
        last_frame: Option<usize>,
        first_new_face: usize,
        frames: usize,
        bounds: Option<Bounds>,
    }

    impl FrameRecorder {
        /// A recorder taking a frame every `every` steps, all frames showing
        /// `bounds` (pass the domain's box so frames do not jump).
        ///
        /// # Errors
        /// [`FrameError::ZeroInterval`] for `every == 0`.
        pub fn new(every: usize, bounds: Option<Bounds>) -> Result<Self, FrameError> {
            Ok(FrameRecorder {
                schedule: FrameSchedule::new(every)?,
                steps: 0,
                face_cases: Vec::new(),
                last_frame: None,
                first_new_face: 0,
                frames: 0,
                bounds,
            })
        }

        /// Records one step that added `faces_added` faces (with the next face ids).
        pub fn step(&mut self, case: StepKind, faces_added: usize) {
            self.steps += 1;
            self.face_cases
                .extend(std::iter::repeat_n(case, faces_added));
        }

        /// Steps recorded so far.
        pub fn steps(&self) -> usize {
            self.steps
        }

        /// Frames rendered so far.
        pub fn frames(&self) -> usize {
            self.frames
        }

        /// Whether the state now is a scheduled frame not yet taken (after
        /// 0, K, 2K, … steps).
        pub fn due(&self) -> bool {
            self.schedule.captures_after(self.steps) && self.last_frame != Some(self.steps)
        }

        /// Whether the run, ending now, still needs its final frame.
        pub fn final_due(&self) -> bool {
            self.last_frame != Some(self.steps)
        }

        /// Renders the current state as the next frame. `front` and `shortest`
        /// as in [`FrameInfo`]; `total_steps` when known (e.g. on the final frame).
        ///
        /// # Errors
        /// [`FrameError`] when the mesh's face count differs from the faces
        /// recorded, or the front names a vertex the mesh lacks.
        pub fn capture(
            &mut self,
            mesh: &Mesh,
            front: Vec<[VertexId; 2]>,
            shortest: Option<[VertexId; 2]>,
            total_steps: Option<usize>,
        ) -> Result<Frame, FrameError> {
            let info = FrameInfo {
                step: self.steps,
                total_steps,
                front,
                shortest,
                face_cases: std::mem::take(&mut self.face_cases),
                first_new_face: self.first_new_face,
                bounds: self.bounds,
            };
            let svg = front_frame(mesh, &info);
            self.face_cases = info.face_cases;
            let svg = svg?;
            self.last_frame = Some(self.steps);
            self.first_new_face = mesh.n_faces();
            let file_name = frame_file_name(self.frames);
            self.frames += 1;
            Ok(Frame { file_name, svg })
        }
    }
}
use recorder::FrameRecorder;

/// Meshes the 3×3 grid one triangle per step, taking frames with a
/// [`FrameRecorder`] as the mesher will.
fn simulated_run(every: usize) -> (Vec<(usize, String)>, Mesh) {
    let (p, t) = grid(3);
    let mut rec = FrameRecorder::new(every, None).unwrap();
    let mut mesh = Mesh::new();
    for &x in &p {
        mesh.add_vertex(x);
    }
    let mut frames = Vec::new();
    let take = |mesh: &Mesh, rec: &mut FrameRecorder, frames: &mut Vec<(usize, String)>| {
        let front = front_from_free_loops(mesh);
        let step = rec.steps();
        let frame = rec
            .capture(mesh, front.clone(), front.first().copied(), Some(t.len()))
            .unwrap();
        assert_eq!(
            frame.file_name,
            chimesh::render::frame_file_name(frames.len())
        );
        frames.push((step, frame.svg));
    };
    assert!(rec.due(), "the initial state is a frame");
    take(&mesh, &mut rec, &mut frames);
    assert!(!rec.due(), "no frame twice");
    for (k, tri) in t.iter().enumerate() {
        let vs: Vec<VertexId> = tri.iter().map(|&i| VertexId::new(i as usize)).collect();
        mesh.add_face(&vs).unwrap();
        rec.step(StepKind::ALL[k % 6], 1);
        if rec.due() {
            take(&mesh, &mut rec, &mut frames);
        }
    }
    if rec.final_due() {
        take(&mesh, &mut rec, &mut frames);
    }
    assert!(!rec.final_due());
    assert_eq!(rec.frames(), frames.len());
    (frames, mesh)
}

#[test]
fn frames_follow_the_schedule_and_end_on_the_final_mesh() {
    let (p, t) = grid(3);
    let final_mesh = Mesh::from_triangles(p, &t).unwrap();
    let final_polygons = parse(&planar_svg(&final_mesh, &PlanarStyle::default())).filled_polygons;
    for every in [1, 4, 5, 18, 40] {
        let (frames, mesh) = simulated_run(every);
        assert_eq!(frames.len(), t.len().div_ceil(every) + 1, "every {every}");
        let steps: Vec<usize> = frames.iter().map(|f| f.0).collect();
        assert_eq!(steps, chimesh::render::frame_steps(t.len(), every).unwrap());
        for (step, svg) in &frames {
            let parsed = parse(svg);
            assert_eq!(parsed.filled_polygons.len(), *step, "one triangle per step");
        }
        let last = parse(&frames.last().unwrap().1);
        assert_eq!(
            last.filled_polygons, final_polygons,
            "the last frame shows the final mesh"
        );
        assert_eq!(mesh.n_faces(), final_mesh.n_faces());
    }
}

#[test]
fn frame_data_must_fit_the_mesh() {
    let mesh = two_triangle_square();
    let mut info = frame_info(&mesh, 2, 0);
    info.face_cases.pop();
    assert!(front_frame(&mesh, &info).is_err());
    let mut info = frame_info(&mesh, 2, 0);
    info.shortest = Some([VertexId::new(0), VertexId::new(9)]);
    let err = front_frame(&mesh, &info).unwrap_err().to_string();
    assert!(err.contains("vertex 9"), "{err}");
    let mut info = frame_info(&mesh, 2, 0);
    info.first_new_face = 3;
    assert!(front_frame(&mesh, &info).is_err());
}

// Snapshots: small pictures, reviewed by reading the .snap files.

#[test]
fn snapshot_planar_square() {
    let svg = planar_svg(
        &two_triangle_square(),
        &PlanarStyle {
            labels: true,
            ..Default::default()
        },
    );
    insta::assert_snapshot!(svg);
}

#[test]
fn snapshot_torus_view() {
    let svg = view3d_svg(
        &torus(8, 5),
        &ViewStyle {
            wireframe: true,
            ..Default::default()
        },
    );
    insta::assert_snapshot!(svg);
}

#[test]
fn snapshot_torus_gluing_diagram() {
    let svg = gluing_svg(
        &two_triangle_square(),
        &GluingDiagram::for_kind(SurfaceKind::Torus).with_classes(vec![0; 4]),
    )
    .unwrap();
    insta::assert_snapshot!(svg);
}

#[test]
fn snapshot_front_frame() {
    let mesh = two_triangle_square();
    let mut info = frame_info(&mesh, 2, 1);
    info.face_cases = vec![StepKind::Close, StepKind::Finish];
    insta::assert_snapshot!(front_frame(&mesh, &info).unwrap());
}

mod properties {
    use super::*;
    use proptest::prelude::*;

    /// A jittered n×n grid with some cells removed (holes, several
    /// components, bow-tie vertices) and random heights.
    fn random_mesh() -> impl Strategy<Value = Mesh> {
        (2u32..9).prop_flat_map(|n| {
            let cells = (n * n) as usize;
            let pts = ((n + 1) * (n + 1)) as usize;
            (
                Just(n),
                proptest::collection::vec(any::<bool>(), cells),
                proptest::collection::vec((-0.3f64..0.3, -0.3f64..0.3, -1.0f64..1.0), pts),
            )
                .prop_map(|(n, keep, jitter)| {
                    let (mut p, t) = grid(n);
                    for (q, (dx, dy, z)) in p.iter_mut().zip(jitter) {
                        *q += dvec3(dx / f64::from(n), dy / f64::from(n), z);
                    }
                    let t: Vec<[u32; 3]> = t
                        .into_iter()
                        .enumerate()
                        .filter(|(k, _)| keep[k / 2])
                        .map(|(_, x)| x)
                        .collect();
                    Mesh::from_triangles(p, &t).unwrap()
                })
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(48))]

        #[test]
        fn every_picture_parses_with_one_polygon_per_face(mesh in random_mesh(), labels in any::<bool>(), wire in any::<bool>()) {
            let planar = planar_svg(&mesh, &PlanarStyle { labels, ..Default::default() });
            assert_one_polygon_per_face(&planar, &mesh);
            prop_assert_eq!(&planar, &planar_svg(&mesh, &PlanarStyle { labels, ..Default::default() }));
            let view = view3d_svg(&mesh, &ViewStyle { wireframe: wire, ..Default::default() });
            assert_one_polygon_per_face(&view, &mesh);
            let cases = vec![StepKind::AdvanceTwo; mesh.n_faces()];
            let front = front_from_free_loops(&mesh);
            let info = FrameInfo { step: 1, front, face_cases: cases, ..Default::default() };
            assert_one_polygon_per_face(&front_frame(&mesh, &info).unwrap(), &mesh);
            let diagram = GluingDiagram::for_kind(SurfaceKind::Klein).with_classes((0..mesh.n_vertices() as u32).map(|v| v / 2).collect());
            assert_one_polygon_per_face(&gluing_svg(&mesh, &diagram).unwrap(), &mesh);
            let bold = planar.lines().filter(|l| l.starts_with("<path") && l.contains("stroke=\"#101010\"")).count();
            prop_assert_eq!(bold, mesh.boundary_loops().len());
        }

        #[test]
        fn histogram_counts_every_face_in_its_bin(mesh in random_mesh()) {
            let h = min_angle_histogram(&mesh);
            prop_assert_eq!(h.total() as usize, mesh.n_faces());
            for f in mesh.faces() {
                let a = chimesh::mesh::quality::face_min_angle(&mesh, f).unwrap();
                let bin = chimesh::render::Histogram::bin_of(a);
                prop_assert!(a >= 5.0 * bin as f64 - 1e-6 && a <= 5.0 * (bin + 1) as f64 + 1e-6);
            }
        }
    }
}
