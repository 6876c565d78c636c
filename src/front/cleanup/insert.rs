//! Steiner points for thin triangles that no flip can repair: a point is
//! inserted by splitting the triangle that contains it and Lawson-flipping
//! towards Delaunay, the way Ruppert's refinement does, except that every
//! insertion is first tried on a copy of the neighbourhood and kept only
//! when it helps. The point is always strictly inside a triangle and only
//! interior edges are flipped, so boundary vertices and edges never change;
//! each insertion adds 1 V, 3 E and 2 F, so χ is unchanged.

use glam::DVec2;

use crate::front::quality::triangle_corners;
use crate::geom;
use crate::mesh::{FaceId, HalfEdgeId, Mesh, VertexId};

/// Faces within this many steps (across interior edges) of a thin triangle
/// form the patch insertions are tried on, at most [`PATCH_MAX`] of them.
const PATCH_DEPTH: usize = 3;
const PATCH_MAX: usize = 64;
/// Lawson flips allowed after one insertion (a few are typical).
const MAX_FLIPS: usize = 48;

/// A copy of the faces around a thin triangle: local face i is `faces[i]`
/// (face 0 the thin one), local vertex i is `verts[i]`. Faces and vertices
/// made by splits come after them, in the same order as in the mesh when
/// the same operations are replayed there.
struct Patch {
    faces: Vec<FaceId>,
    verts: Vec<VertexId>,
    local: Mesh,
}

/// One operation, in the patch's numbering.
#[derive(Clone, Copy, Debug)]
enum Op {
    Split(FaceId, DVec2),
    /// Flip the edge between these vertices (as a half-edge from the first).
    Flip(VertexId, VertexId),
}

/// The patch after some operations.
struct Trial {
    mesh: Mesh,
    ops: Vec<Op>,
}

/// What a trial did to the patch's triangles.
struct Verdict {
    /// Smallest angle among the triangles it made (radians).
    score: f64,
    /// It replaced the thin triangle and made nothing worse than the worst
    /// triangle it replaced.
    improved: bool,
    /// Its worst made triangle (or the thin one, if still there).
    worst: [VertexId; 3],
}

/// Tries Steiner points for thin triangle `f`: candidates for `f` first;
/// unless one of them clears `degrees` (the cleanup's target) with regular valences (see
/// [`Rank`]), each of them followed by a second point for the worst
/// triangle it made. Applies the best that helps (see [`Rank`]; ties to
/// the first tried) and returns the new vertices.
pub(super) fn insert_points(mesh: &mut Mesh, f: FaceId, degrees: f64) -> Option<Vec<VertexId>> {
    let clear = degrees.to_radians();
    let patch = gather(mesh, f)?;
    let mut old = triangles(&patch.local);
    let thin = *old.first()?;
    old.sort_unstable();
    let start = Trial {
        mesh: patch.local.clone(),
        ops: Vec::new(),
    };
    let mut best: Option<(Rank, Vec<Op>)> = None;
    let n_old = patch.verts.len();
    let mut firsts = Vec::new();
    for p in candidates(corners_of(&start.mesh, thin)) {
        if let Some(t) = insert(&start, p) {
            if let Some(v) = judge(&old, thin, &t.mesh) {
                consider(&mut best, &t, &v, n_old, clear);
                firsts.push((t, v.worst));
            }
        }
    }
    if best.as_ref().is_none_or(|(r, _)| !(r.clears && r.regular)) {
        for (t, worst) in &firsts {
            for p in candidates(corners_of(&t.mesh, *worst)) {
                if let Some(t2) = insert(t, p) {
                    if let Some(v) = judge(&old, thin, &t2.mesh) {
                        consider(&mut best, &t2, &v, n_old, clear);
                    }
                }
            }
        }
    }
    let (_, ops) = best?;
    replay(mesh, &patch, &ops)
}

/// How good a helpful trial is, compared in field order (larger is better):
/// whether it clears the cleanup's target, whether its new vertices all have
/// five neighbours or more (a four-valent vertex has right angles round it,
/// and even smoothing leaves its star near 41°), then its smallest angle.
#[derive(Clone, Copy, Debug, PartialEq, PartialOrd)]
struct Rank {
    clears: bool,
    regular: bool,
    score: f64,
}

/// Keeps `t` if it helps more than the best so far (ties: the first).
/// `clear` is the target angle in radians.
fn consider(best: &mut Option<(Rank, Vec<Op>)>, t: &Trial, v: &Verdict, n_old: usize, clear: f64) {
    if !v.improved {
        return;
    }
    let regular =
        (n_old..t.mesh.n_vertices()).all(|i| t.mesh.outgoing(VertexId::new(i)).count() >= 5);
    let rank = Rank {
        clears: v.score >= clear,
        regular,
        score: v.score,
    };
    if best.as_ref().is_none_or(|(r, _)| rank > *r) {
        *best = Some((rank, t.ops.clone()));
    }
}

/// Replays `ops` on the mesh; returns the vertices the splits made.
fn replay(mesh: &mut Mesh, patch: &Patch, ops: &[Op]) -> Option<Vec<VertexId>> {
    let (nv, nf) = (mesh.n_vertices(), mesh.n_faces());
    let (pv, pf) = (patch.verts.len(), patch.faces.len());
    let vertex = |x: VertexId| match patch.verts.get(x.index()) {
        Some(&v) => v,
        None => VertexId::new(nv + x.index() - pv),
    };
    let face = |x: FaceId| match patch.faces.get(x.index()) {
        Some(&g) => g,
        None => FaceId::new(nf + x.index() - pf),
    };
    let mut made = Vec::new();
    for &op in ops {
        match op {
            Op::Split(f, p) => made.push(mesh.split_face(face(f), p.extend(0.0)).ok()?),
            Op::Flip(a, b) => {
                let h = mesh.find_halfedge(vertex(a), vertex(b))?;
                // The same convex quad as in the patch, so this cannot fail.
                mesh.flip_edge(h).ok()?;
            }
        }
    }
    Some(made)
}

/// The patch around `f`, breadth first across interior edges.
fn gather(mesh: &Mesh, f: FaceId) -> Option<Patch> {
    let mut faces = vec![f];
    let mut layer = 0..1;
    for _ in 0..PATCH_DEPTH {
        let end = faces.len();
        for i in layer {
            for h in mesh.face_halfedges(faces[i]) {
                if let Some(g) = mesh.face(mesh.twin(h)) {
                    if faces.len() < PATCH_MAX && !faces.contains(&g) {
                        faces.push(g);
                    }
                }
            }
        }
        layer = end..faces.len();
    }
    let mut verts: Vec<VertexId> = Vec::new();
    let mut tris = Vec::with_capacity(faces.len());
    for &g in &faces {
        let mut t = [0u32; 3];
        let mut n = 0;
        for v in mesh.face_vertices(g) {
            let i = verts.iter().position(|&x| x == v).unwrap_or_else(|| {
                verts.push(v);
                verts.len() - 1
            });
            *t.get_mut(n)? = i as u32;
            n += 1;
        }
        if n != 3 {
            return None;
        }
        tris.push(t);
    }
    let pts = verts.iter().map(|&v| mesh.position(v)).collect();
    let mut local = Mesh::from_triangles(pts, &tris).ok()?;
    // Constraint edges stay constraints in the copy, so its flips refuse them too.
    for e in local.edges() {
        let (a, b) = local.edge_vertices(e);
        let global = mesh.find_halfedge(verts[a.index()], verts[b.index()]);
        if global.is_some_and(|h| *mesh.data().constraint.get(mesh.edge(h))) {
            local.data_mut().constraint.set(e, true);
        }
    }
    Some(Patch {
        faces,
        verts,
        local,
    })
}

/// Points worth trying for triangle `t` (anticlockwise), in order: its
/// circumcentre (Ruppert), points on the inner bisector of its shortest
/// side at several heights (Üngör's off-centres; one gives an equilateral
/// triangle on that side), its centroid, and points just across each side
/// (into the neighbour there), then points nearer across each side: in a
/// narrow wedge (a small input corner) the neighbour is a thin strip the
/// first ones overshoot, and a point just across the shared side splits
/// the strip into two fatter pairs. Last, so they win only when better.
fn candidates(t: [DVec2; 3]) -> Vec<DVec2> {
    // The point k side lengths from side i's midpoint along its normal; the
    // triangle is anticlockwise, so k > 0 is inside (left of the side).
    let at = |i: usize, k: f64| {
        let (u, w) = (t[i], t[(i + 1) % 3]);
        0.5 * (u + w) + (w - u).perp() * k
    };
    let mut out = Vec::with_capacity(18);
    out.extend(circumcentre(t));
    let side = |i: usize| t[i].distance_squared(t[(i + 1) % 3]);
    let s = (0..3).fold(0, |k, i| if side(i) < side(k) { i } else { k });
    out.extend([0.6, 0.75, 0.866, 1.0, 1.2].map(|k| at(s, k)));
    out.extend((0..3).map(|i| at(i, -0.3)));
    out.push((t[0] + t[1] + t[2]) / 3.0);
    for i in 0..3 {
        out.extend(ACROSS_NEAR.map(|k| at(i, k)));
    }
    out
}

/// Heights (in side lengths, negative: across) of the near-across candidates.
const ACROSS_NEAR: [f64; 2] = [-0.05, -0.15];

fn circumcentre([a, b, c]: [DVec2; 3]) -> Option<DVec2> {
    let (b, c) = (b - a, c - a);
    let d = 2.0 * b.perp_dot(c);
    if d == 0.0 {
        return None;
    }
    let (lb, lc) = (b.length_squared(), c.length_squared());
    let x = DVec2::new(c.y * lb - b.y * lc, b.x * lc - c.x * lb) / d;
    let p = a + x;
    p.is_finite().then_some(p)
}

/// `p` inserted into the trial's mesh: the triangle strictly containing it
/// split, then Lawson's flips. `None` when no triangle contains `p` in its
/// interior (outside the patch, or on an edge) or the flips run long.
fn insert(t: &Trial, p: DVec2) -> Option<Trial> {
    let inside = |g: FaceId| {
        let [a, b, c] = triangle_corners(&t.mesh, g);
        geom::orient2d(a, b, p) > 0.0
            && geom::orient2d(b, c, p) > 0.0
            && geom::orient2d(c, a, p) > 0.0
    };
    let located = t.mesh.faces().find(|&g| inside(g))?;
    let mut mesh = t.mesh.clone();
    let mut ops = t.ops.clone();
    let vp = mesh.split_face(located, p.extend(0.0)).ok()?;
    ops.push(Op::Split(located, p));
    lawson_flips(&mut mesh, vp, &mut ops)?;
    Some(Trial { mesh, ops })
}

/// Lawson's flips after inserting `vp`: each side opposite `vp` whose far
/// vertex lies inside the circle of its triangle with `vp` is flipped (a
/// strictly convex quad only), and the two sides it uncovers are checked in
/// turn. `None` past [`MAX_FLIPS`].
fn lawson_flips(m: &mut Mesh, vp: VertexId, ops: &mut Vec<Op>) -> Option<()> {
    let mut stack: Vec<HalfEdgeId> = m.outgoing(vp).map(|h| m.next(h)).collect();
    let mut flips = 0;
    while let Some(h) = stack.pop() {
        let Ok((c, d)) = m.flip_opposites(h) else {
            continue;
        };
        if c != vp || m.find_halfedge(c, d).is_some() {
            continue;
        }
        let p = |v| m.position(v).truncate();
        let (a, b) = (m.origin(h), m.dest(h));
        let (pa, pb, pc, pd) = (p(a), p(b), p(c), p(d));
        let convex = geom::orient2d(pd, pc, pa) > 0.0 && geom::orient2d(pc, pd, pb) > 0.0;
        if !convex || geom::incircle(pa, pb, pc, pd) <= 0.0 {
            continue;
        }
        if flips == MAX_FLIPS {
            return None;
        }
        let t = m.twin(h);
        let uncovered = [m.next(t), m.prev(t)];
        m.flip_edge(h).ok()?;
        flips += 1;
        ops.push(Op::Flip(a, b));
        stack.extend(uncovered);
    }
    Some(())
}

/// Compares the triangles of `m` with the patch's (`old`, sorted).
fn judge(old: &[[VertexId; 3]], thin: [VertexId; 3], m: &Mesh) -> Option<Verdict> {
    let mut new = triangles(m);
    new.sort_unstable();
    let absent = |set: &[[VertexId; 3]], t: &[VertexId; 3]| set.binary_search(t).is_err();
    let angle = |t: &[VertexId; 3]| {
        let [a, b, c] = corners_of(m, *t);
        (
            geom::triangle_min_angle(a, b, c),
            geom::orient2d(a, b, c) > 0.0,
        )
    };
    let mut destroyed = f64::INFINITY;
    for t in old.iter().filter(|t| absent(&new, t)) {
        destroyed = destroyed.min(angle(t).0);
    }
    let thin_gone = absent(&new, &thin);
    let (mut score, mut worst, mut anticlockwise) = (f64::INFINITY, thin, true);
    let made = new.iter().filter(|t| absent(old, t));
    for t in made.chain((!thin_gone).then_some(&thin)) {
        let (a, ok) = angle(t);
        anticlockwise &= ok;
        if a < score {
            (score, worst) = (a, *t);
        }
    }
    Some(Verdict {
        score,
        improved: thin_gone && anticlockwise && score > destroyed + 1e-9,
        worst,
    })
}

/// The faces of `m` as vertex triples, each rotated to start at its
/// smallest id (orientation kept), in face order.
fn triangles(m: &Mesh) -> Vec<[VertexId; 3]> {
    m.faces()
        .map(|f| {
            let h = m.face_halfedge(f);
            let mut t = [m.origin(h), m.origin(m.next(h)), m.origin(m.prev(h))];
            let k = (0..3).fold(0, |k, i| if t[i] < t[k] { i } else { k });
            t.rotate_left(k);
            t
        })
        .collect()
}

fn corners_of(m: &Mesh, t: [VertexId; 3]) -> [DVec2; 3] {
    t.map(|v| m.position(v).truncate())
}
