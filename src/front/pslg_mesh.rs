//! Meshing a [`Pslg`]: cleaned and arranged in the unit frame, its meshed
//! faces become the front, the front conforms to every segment, and each
//! triangle gets its region.

use glam::DVec2;

use super::arrange::arrange;
use super::discretize::{parts, split_point};
use super::domain::DomainError;
use super::frame::Frame;
use super::input::FrontInput;
use super::pslg::{Pslg, PslgWarning, Region};
use super::sizing::{h_for_area, split_by_field, Feature, FieldInput, SizeField};
use super::{
    bounding_box, check_graded, estimate_from, mesh_front, MeshError, MeshOptions, MeshOutput,
};
use crate::geom;

/// How to mesh a PSLG, beyond [`MeshOptions`].
#[derive(Clone, Debug)]
pub struct PslgOptions {
    /// The advancing front's options (`h`, smoothing, cleanup, sizing, …).
    pub mesh: MeshOptions,
    /// Refuse duplicates, crossings and repeats instead of repairing them.
    pub strict: bool,
    /// Mesh the convex hull of every vertex (Triangle's `-c`).
    pub convex_hull: bool,
    /// Largest triangle area anywhere (`--max-area`).
    pub max_area: Option<f64>,
}

impl PslgOptions {
    /// The defaults at target edge length `h`: [`MeshOptions::new`], no convex hull.
    pub fn new(h: f64) -> PslgOptions {
        PslgOptions {
            mesh: MeshOptions::new(h),
            strict: false,
            convex_hull: false,
            max_area: None,
        }
    }
}

/// The mesh of a PSLG and what was said about its input.
#[derive(Clone, Debug)]
pub struct PslgOutput {
    /// The mesh; its [`crate::mesh::MeshData`] holds the constraint edges,
    /// markers, fixed vertices and each face's region (index + 1 into
    /// `regions`, 0 for none).
    pub out: MeshOutput,
    /// What was repaired or left out of the input, in the order found.
    pub warnings: Vec<PslgWarning>,
    /// The regions, with the attribute each meshed face got.
    pub regions: Vec<Region>,
    /// The input's hole points (in holes of the mesh too), for the `.poly` output.
    pub holes: Vec<DVec2>,
    /// The h the front was run at (the asked h, or less where an area limit needs it).
    pub h_used: f64,
    /// The parts meshed in parallel and merged ([`MeshOptions::threads`];
    /// 1 when meshed whole).
    pub parts: usize,
}

/// Why a PSLG could not be meshed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PslgError {
    /// The graph or its file is malformed.
    #[error(transparent)]
    Input(#[from] DomainError),
    /// The advancing front refused `h` or could not finish.
    #[error(transparent)]
    Mesh(#[from] MeshError),
}

impl PslgError {
    /// Whether the input was refused (exit 2) rather than the mesher failing.
    pub fn is_bad_input(&self) -> bool {
        match self {
            PslgError::Input(_) => true,
            PslgError::Mesh(m) => m.is_bad_input(),
        }
    }
}

/// Tries at ever smaller h before an area limit is declared unmet.
const AREA_TRIES: usize = 4;

/// Meshes `g`.
pub fn mesh_pslg(g: &Pslg, opts: &PslgOptions) -> Result<PslgOutput, PslgError> {
    let h = opts.mesh.h;
    if !(h.is_finite() && h > 0.0) {
        return Err(MeshError::BadSize(h).into());
    }
    super::check_min_angle(opts.mesh.min_angle)?;
    if let Some(a) = opts.max_area {
        if !(a.is_finite() && a > 0.0) {
            return Err(DomainError::BadParameter {
                what: "maximum area",
                value: a,
            }
            .into());
        }
    }
    let all = g
        .vertices
        .iter()
        .map(|v| v.p)
        .chain(g.holes.iter().copied())
        .chain(g.regions.iter().map(|r| r.p));
    let frame = Frame::for_points(all);
    let unit = |pts: &[DVec2]| {
        frame.unit_loop(pts).ok_or(DomainError::CoordinateRange {
            max: frame.unscale(1.0),
        })
    };
    let points = unit(&g.vertices.iter().map(|v| v.p).collect::<Vec<_>>())?;
    let holes = unit(&g.holes)?;
    let region_points = unit(&g.regions.iter().map(|r| r.p).collect::<Vec<_>>())?;
    let regions: Vec<Region> = g
        .regions
        .iter()
        .zip(&region_points)
        .map(|(r, &p)| Region {
            p,
            max_area: if r.max_area > 0.0 {
                frame.scale(frame.scale(r.max_area))
            } else {
                0.0
            },
            ..*r
        })
        .collect();
    let mut warnings = Vec::new();
    let c = g.clean_with_hull(&points, opts.strict, opts.convex_hull, &mut warnings)?;
    if c.segments.is_empty() {
        return Err(DomainError::Pslg(format!(
            "{}no segments: nothing bounds a domain (use --convex-hull to mesh the hull of the points)",
            g.source.name.clone() + if g.source.name.is_empty() { "" } else { ": " }
        ))
        .into());
    }
    let arr = arrange(g, &c, &holes, &regions)?;
    report_outside(g, &c, &arr, &mut warnings)?;
    let interior: Vec<(DVec2, i64)> = arr
        .loose
        .iter()
        .filter(|&&(_, f)| arr.face_meshed(f))
        .map(|&(v, _)| (c.points[v], c.marker[v]))
        .collect();
    let global_area = opts.max_area.map(|a| frame.scale(frame.scale(a)));
    let limit_of = |region: u32| -> Option<f64> {
        let own = (region > 0)
            .then(|| regions[region as usize - 1].max_area)
            .filter(|&a| a > 0.0);
        match (own, global_area) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    };
    let hu = frame.scale(h);
    let background = super::unit_background(frame, &opts.mesh.sizing);
    // Area limits become local caps; a cap that still lets a triangle
    // through too big is tightened (by this factor) and the job rerun.
    let mut area_scale = 1.0;
    for _ in 0..AREA_TRIES {
        let unit_opts = MeshOptions {
            h: hu,
            ..opts.mesh.clone()
        };
        let field = pslg_field(
            &c,
            &arr,
            &unit_opts,
            background.as_ref(),
            &|r| limit_of(r).map(|a| h_for_area(a) * area_scale),
            regions.len(),
        );
        // Sized from the graph before any segment is divided: an absurd h
        // must be refused, not allocated.
        let estimate = estimate_graph(&c, &arr, hu, &|r| field.region_cap(r));
        let bbox = bounding_box(c.points.iter().copied());
        let estimate = check_graded(frame, bbox, frame.unscale(hu), &unit_opts, estimate, &field)?;
        let job = super::parallel::Job {
            g,
            c: &c,
            arr: &arr,
            holes: &holes,
            regions: &regions,
            field: &field,
            opts: &unit_opts,
            estimate: estimate.triangles as usize,
            split: &|c, arr, k| split_segment(c, arr, &field, k),
        };
        let (out, parts) = match super::parallel::mesh_in_parts(&job) {
            Ok(Some(done)) => done,
            Ok(None) => {
                let mut input =
                    FrontInput::from_arrangement(&c, &arr, &|k| split_segment(&c, &arr, &field, k));
                input.add_interior(&interior);
                let out = mesh_front(&input, &unit_opts, &field, job.estimate, &mut |_| {});
                (out.map_err(|e| e.unscaled(frame))?, 1)
            }
            Err(e) => return Err(e.unscaled(frame).into()),
        };
        if let Some(worst) = over_area(&out, &limit_of) {
            if worst > 1.0 {
                area_scale *= 0.9 / worst.sqrt();
                continue;
            }
        }
        let mut regions = regions.clone();
        for (r, orig) in regions.iter_mut().zip(&g.regions) {
            r.p = orig.p;
            r.max_area = orig.max_area;
        }
        return Ok(PslgOutput {
            out: super::unscale_output(out, frame),
            warnings,
            regions,
            holes: g.holes.clone(),
            h_used: h,
            parts,
        });
    }
    Err(MeshError::Internal(format!(
        "the area limits were still exceeded after {AREA_TRIES} tries at smaller sizes"
    ))
    .into())
}

/// The size field of a cleaned PSLG (unit frame): its kept segments and
/// interior points are the features, each region with an area limit
/// (`cap_of`, its size) is capped and its boundary a source.
fn pslg_field(
    c: &super::pslg::Cleaned,
    arr: &super::arrange::Arrangement,
    opts: &MeshOptions,
    background: Option<&super::sizing::Background>,
    cap_of: &dyn Fn(u32) -> Option<f64>,
    n_regions: usize,
) -> SizeField {
    let kept = |k: usize| arr.meshed(arr.cycle[2 * k]) || arr.meshed(arr.cycle[2 * k + 1]);
    let mut features: Vec<Feature> = (0..c.segments.len())
        .filter(|&k| kept(k))
        .map(|k| Feature {
            a: c.segments[k].a as u32,
            b: c.segments[k].b as u32,
        })
        .collect();
    features.extend(
        arr.loose
            .iter()
            .filter(|&&(_, f)| arr.face_meshed(f))
            .map(|&(v, _)| Feature {
                a: v as u32,
                b: v as u32,
            }),
    );
    let mut regions: Vec<(f64, Vec<(u32, u32)>)> = (0..=n_regions as u32)
        .map(|r| (cap_of(r).unwrap_or(f64::INFINITY), Vec::new()))
        .collect();
    for k in (0..c.segments.len()).filter(|&k| kept(k)) {
        let s = c.segments[k];
        for side in [arr.cycle[2 * k], arr.cycle[2 * k + 1]] {
            if arr.meshed(side) {
                let r = arr.region_of(side) as usize;
                if let Some(entry) = regions.get_mut(r) {
                    entry.1.push((s.a as u32, s.b as u32));
                }
            }
        }
    }
    SizeField::build(&FieldInput {
        h: opts.h,
        sizing: &opts.sizing,
        background,
        points: &c.points,
        features: &features,
        regions,
    })
}

/// The inner points of kept segment `k` at the field's sizes (equal parts
/// of at most h where the field is uniform).
fn split_segment(
    c: &super::pslg::Cleaned,
    arr: &super::arrange::Arrangement,
    field: &SizeField,
    k: usize,
) -> Vec<DVec2> {
    let s = c.segments[k];
    let (pa, pb) = (c.points[s.a], c.points[s.b]);
    if field.is_uniform() {
        let n = parts(pa.distance(pb), field.cap());
        return (1..n).map(|j| split_point(pa, pb, j, n)).collect();
    }
    let side = |d: usize| {
        if arr.meshed(arr.cycle[d]) {
            arr.region_of(arr.cycle[d])
        } else {
            0
        }
    };
    let (r1, r2) = (side(2 * k), side(2 * k + 1));
    split_by_field(pa, pb, &|p| field.on_segment(p, r1, r2))
}

/// The largest ratio area / limit over the triangles with a limit, if > 0.
fn over_area(out: &MeshOutput, limit_of: &dyn Fn(u32) -> Option<f64>) -> Option<f64> {
    let mesh = &out.mesh;
    let mut worst: Option<f64> = None;
    for f in mesh.faces() {
        let Some(limit) = limit_of(*mesh.data().region.get(f)) else {
            continue;
        };
        let [a, b, c] = super::quality::triangle_corners(mesh, f);
        let r = geom::triangle_area(a, b, c) / limit;
        worst = Some(worst.map_or(r, |w: f64| w.max(r)));
    }
    worst
}

/// [`super::JobEstimate`] of the meshed faces of `arr` at unit size `hu`.
///
/// A region capped at a size below `hu` (`cap_of`) counts as that much
/// more area at `hu`.
fn estimate_graph(
    c: &super::pslg::Cleaned,
    arr: &super::arrange::Arrangement,
    hu: f64,
    cap_of: &dyn Fn(u32) -> f64,
) -> super::JobEstimate {
    let area: f64 = (0..arr.cycles.len())
        .filter(|&k| arr.meshed(k))
        .map(|k| {
            let pts: Vec<DVec2> = super::arrange::walk(&arr.next, arr.cycles[k])
                .map(|d| c.points[super::arrange::Arrangement::dart_ends(c, d).0])
                .collect();
            let cap = cap_of(arr.region_of(k)).min(hu);
            geom::polygon_area(&pts) * (hu / cap).powi(2)
        })
        .sum();
    let lengths = (0..c.segments.len())
        .filter(|&k| arr.meshed(arr.cycle[2 * k]) || arr.meshed(arr.cycle[2 * k + 1]))
        .map(|k| c.points[c.segments[k].a].distance(c.points[c.segments[k].b]));
    estimate_from(
        area.max(0.0),
        lengths,
        bounding_box(c.points.iter().copied()),
        hu,
    )
}

/// Says which segments and vertices were left out (outside every meshed
/// face); refuses a graph that bounds nothing.
fn report_outside(
    g: &Pslg,
    c: &super::pslg::Cleaned,
    arr: &super::arrange::Arrangement,
    warnings: &mut Vec<PslgWarning>,
) -> Result<(), DomainError> {
    let outside: Vec<usize> = (0..c.segments.len())
        .filter(|&k| !arr.meshed(arr.cycle[2 * k]) && !arr.meshed(arr.cycle[2 * k + 1]))
        .filter(|&k| c.segments[k].input != super::pslg::HULL)
        .map(|k| c.segments[k].input)
        .collect();
    if let Some(&first) = outside.iter().min() {
        warnings.push(PslgWarning::OutsideSegments {
            at: g.source.segment(first),
            first: first + g.base,
            count: outside.len(),
        });
    }
    let outside: Vec<usize> = arr
        .loose
        .iter()
        .filter(|&&(_, f)| !arr.face_meshed(f))
        .map(|&(v, _)| c.origin[v])
        .collect();
    if let Some(&first) = outside.first() {
        warnings.push(PslgWarning::OutsideVertices {
            at: g.source.vertex(first),
            first: g.number(first),
            count: outside.len(),
        });
    }
    if !(0..arr.cycles.len()).any(|k| arr.meshed(k)) {
        return Err(DomainError::Pslg(format!(
            "{}the segments bound no area to mesh (an open outer boundary needs --convex-hull)",
            if g.source.name.is_empty() {
                String::new()
            } else {
                g.source.name.clone() + ": "
            }
        )));
    }
    Ok(())
}
