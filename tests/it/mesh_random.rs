//! Property tests: random domains must always give a valid, audited
//! triangulation (a refusal counts as a failure here: they are bugs).

use crate::mesh_support;

use chimesh::front::{mesh_polygon, Domain, MeshOptions};
use glam::DVec2;
use proptest::prelude::*;

fn audited(h: f64) -> MeshOptions {
    MeshOptions::new(h).audit(true)
}

fn mesh_ok(d: &Domain, h: f64) -> Result<(), TestCaseError> {
    let out = mesh_polygon(d, &audited(h))
        .map_err(|e| TestCaseError::fail(format!("{e} for {d:?} at h={h}")))?;
    mesh_support::check_triangulation(d, &out);
    Ok(())
}

/// A star-shaped polygon around the origin: sorted angles, radii in [rmin, 1].
fn star(angles: &[f64], radii: &[f64]) -> Vec<DVec2> {
    let mut a: Vec<f64> = angles.to_vec();
    a.sort_by(f64::total_cmp);
    a.dedup_by(|x, y| (*x - *y).abs() < 1e-9);
    a.iter()
        .zip(radii.iter().cycle())
        .map(|(&t, &r)| DVec2::new(r * t.cos(), r * t.sin()))
        .collect()
}

fn soak_cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|c| c.parse().ok())
        .unwrap_or(default)
}

fn arb_star() -> impl Strategy<Value = Vec<DVec2>> {
    (3usize..200).prop_flat_map(|n| {
        (
            prop::collection::vec(0.0..std::f64::consts::TAU, n),
            prop::collection::vec(0.25f64..1.0, n),
        )
            .prop_map(|(a, r)| star(&a, &r))
    })
}

proptest! {
    // 40 cases in CI; PROPTEST_CASES=2000 for a long soak.
    #![proptest_config(ProptestConfig { cases: soak_cases(40), ..ProptestConfig::default() })]

    #[test]
    fn random_star_polygons(poly in arb_star(), h in 0.04f64..0.4) {
        let Ok(d) = Domain::from_loops(vec![poly]) else { return Ok(()) };
        mesh_ok(&d, h)?;
    }

    /// Spikes: alternating radii with a few very narrow teeth (down to ~5°).
    #[test]
    fn spiky_stars(n in 3usize..24, tooth in 0.05f64..0.2, h in 0.05f64..0.3, seed in 0u64..1000) {
        let mut pts = Vec::new();
        for i in 0..n {
            let base = i as f64 * std::f64::consts::TAU / n as f64;
            let width = std::f64::consts::TAU / n as f64;
            pts.push(DVec2::from_angle(base) * 0.3);
            // A tooth of opening ~ tooth·width/(1) at radius 1.
            let t = base + width * (0.3 + 0.4 * ((seed + i as u64) % 7) as f64 / 7.0);
            pts.push(DVec2::from_angle(t - tooth * width * 0.5) * 0.35);
            pts.push(DVec2::from_angle(t) * 1.0);
            pts.push(DVec2::from_angle(t + tooth * width * 0.5) * 0.35);
        }
        let Ok(d) = Domain::from_loops(vec![pts]) else { return Ok(()) };
        mesh_ok(&d, h)?;
    }

    /// A square with random non-overlapping square and triangular holes.
    #[test]
    fn random_holes(holes in prop::collection::vec((0.05f64..0.95, 0.05f64..0.95, 0.02f64..0.15, any::<bool>()), 1..8), h in 0.03f64..0.2) {
        let mut loops = vec![Domain::square(1.0).outer];
        let mut placed: Vec<(DVec2, f64)> = Vec::new();
        for (x, y, r, tri) in holes {
            let c = DVec2::new(x, y);
            if x - r < 0.01 || y - r < 0.01 || x + r > 0.99 || y + r > 0.99 { continue; }
            if placed.iter().any(|&(q, s)| q.distance(c) < (r + s) * 1.5 + 0.01) { continue; }
            placed.push((c, r));
            let k = if tri { 3 } else { 4 };
            loops.push((0..k).map(|i| c + DVec2::from_angle(i as f64 * std::f64::consts::TAU / k as f64 + 0.3) * r).collect());
        }
        let d = Domain::from_loops(loops).map_err(|e| TestCaseError::fail(e.to_string()))?;
        mesh_ok(&d, h)?;
    }

    /// Thin channels: a comb of narrow slots, some narrower than 3h.
    #[test]
    fn thin_channels(width in 0.005f64..0.2, h in 0.03f64..0.15, slots in 1usize..4) {
        let mut pts = vec![DVec2::new(0.0, 0.0), DVec2::new(1.0, 0.0)];
        // Slots hang down from the top edge, walked right to left.
        let mut x = 1.0;
        pts.push(DVec2::new(1.0, 1.0));
        let pitch = 1.0 / (slots as f64 + 1.0);
        for _ in 0..slots {
            x -= pitch;
            let w = width.min(pitch * 0.8);
            pts.push(DVec2::new(x + w / 2.0, 1.0));
            pts.push(DVec2::new(x + w / 2.0, 0.1));
            pts.push(DVec2::new(x - w / 2.0, 0.1));
            pts.push(DVec2::new(x - w / 2.0, 1.0));
        }
        pts.push(DVec2::new(0.0, 1.0));
        let d = Domain::from_loops(vec![pts]).map_err(|e| TestCaseError::fail(e.to_string()))?;
        mesh_ok(&d, h)?;
    }

    /// Segment lengths from 1 down to 1/100 on one boundary.
    #[test]
    fn wildly_different_segments(cuts in prop::collection::vec(0.0f64..1.0, 1..30), h in 0.05f64..0.3) {
        let mut xs = cuts.clone();
        // Clusters of very short segments near a few random places.
        for &c in &cuts {
            xs.push((c + 0.01).min(0.999));
        }
        xs.sort_by(f64::total_cmp);
        xs.dedup_by(|a, b| (*a - *b).abs() < 0.005);
        xs.retain(|&x| x > 0.005 && x < 0.995);
        let mut pts = vec![DVec2::new(0.0, 0.0)];
        pts.extend(xs.iter().map(|&x| DVec2::new(x, 0.0)));
        pts.extend([DVec2::new(1.0, 0.0), DVec2::new(1.0, 0.5), DVec2::new(0.0, 0.5)]);
        let d = Domain::from_loops(vec![pts]).map_err(|e| TestCaseError::fail(e.to_string()))?;
        mesh_ok(&d, h)?;
    }
}
