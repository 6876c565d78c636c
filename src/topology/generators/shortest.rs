//! A shortest basis of H₁(·; Z/2) of a surface: Erickson & Whittlesey's
//! greedy (SODA 2005).
//!
//! For every basepoint x, the loop σ(x, e) of an edge e = uv off x's
//! shortest-path tree is path(x, u) + e + path(v, x), of length
//! d(x, u) + |e| + d(v, x). The greedy over all loops sorted by length, keeping
//! each loop independent in homology of those kept, gives a shortest basis.
//! Two things keep it affordable:
//! - a loop's class is read in O(g/64): tree–cotree gives a reference basis
//!   and dual cocycles (each leftover edge plus its cotree path, which
//!   pairs to 1 with its own cycle and 0 with every other), so a loop's
//!   coordinates are the parities of its edges' cocycle memberships, summed
//!   down the shortest-path tree once per basepoint;
//! - per basepoint only the loops its own greedy keeps can be kept by the
//!   global one (a loop spanned by shorter loops at x is spanned by shorter
//!   loops overall), at most b₁ per basepoint.
//!
//! The cost is O(V·E log E), quadratic like the paper's algorithm, so it is
//! refused above [`MAX_VERTICES`] vertices.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use crate::{EdgeId, Mesh};

use super::super::components::Components;
use super::forest::{Adjacency, Rooted, RootedForest};
use super::tree_cotree::tree_cotree;

/// The largest mesh `--shortest` takes (a few seconds here).
pub const MAX_VERTICES: usize = 5000;

/// Why no shortest basis was computed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ShortestError {
    /// The mesh is not a manifold surface.
    #[error("a shortest homology basis needs a manifold mesh (this one has singular edges or vertices, degenerate or duplicate faces, or isolated vertices)")]
    NotManifold,
    /// Too many vertices for the all-pairs search.
    #[error("the mesh has {vertices} vertices; the shortest basis costs O(V·E log E) and is limited to {MAX_VERTICES}")]
    TooLarge {
        /// Vertices of the mesh.
        vertices: usize,
    },
    /// An edge length that is not finite and non-negative.
    #[error("edge {edge} has length {length}: lengths must be finite and not negative")]
    BadLength {
        /// The edge.
        edge: usize,
        /// Its length.
        length: f64,
    },
    /// Not one length per edge (lengths given, edges there are).
    #[error("{0} edge lengths for {1} edges")]
    WrongCount(usize, usize),
}

/// A basis of H₁(·; Z/2), shortest for `lengths` (one per edge), each cycle
/// with its length, shortest first.
///
/// # Errors
/// [`ShortestError`].
pub fn shortest_basis(
    mesh: &Mesh,
    lengths: &[f64],
) -> Result<Vec<(f64, Vec<EdgeId>)>, ShortestError> {
    check(mesh, lengths)?;
    let components = Components::of(mesh);
    let cocycles = Cocycles::new(mesh, &components);
    let graph = Graph::new(mesh, lengths);
    let mut candidates = Vec::new();
    for x in 0..mesh.n_vertices() as u32 {
        let tree = graph.shortest_paths(x, &cocycles);
        candidates.extend(tree.greedy_loops(&graph, &cocycles));
    }
    candidates.sort_by(|a, b| {
        a.length
            .total_cmp(&b.length)
            .then((a.x, a.edge).cmp(&(b.x, b.edge)))
    });
    let mut basis = Independence::new(cocycles.words);
    let mut out = Vec::new();
    for c in candidates {
        if out.len() == cocycles.count {
            break;
        }
        if basis.insert(c.class.clone()) {
            let tree = graph.shortest_paths(c.x, &cocycles);
            out.push((c.length, tree.loop_edges(&graph, c.edge)));
        }
    }
    Ok(out)
}

fn check(mesh: &Mesh, lengths: &[f64]) -> Result<(), ShortestError> {
    if lengths.len() != mesh.n_edges() {
        return Err(ShortestError::WrongCount(lengths.len(), mesh.n_edges()));
    }
    if let Some((edge, &length)) = lengths
        .iter()
        .enumerate()
        .find(|(_, l)| !(l.is_finite() && **l >= 0.0))
    {
        return Err(ShortestError::BadLength { edge, length });
    }
    if !super::is_manifold(mesh) {
        return Err(ShortestError::NotManifold);
    }
    if mesh.n_vertices() > MAX_VERTICES {
        return Err(ShortestError::TooLarge {
            vertices: mesh.n_vertices(),
        });
    }
    Ok(())
}

/// Per edge, the set of reference cocycles containing it (a bit row).
struct Cocycles {
    count: usize,
    words: usize,
    bits: Vec<u64>,
}

impl Cocycles {
    fn new(mesh: &Mesh, components: &Components) -> Self {
        let (forest, leftover) = tree_cotree(mesh, components);
        let count = leftover.len();
        let words = count.div_ceil(64).max(1);
        let mut bits = vec![0u64; mesh.n_edges() * words];
        let dual = DualTree::new(mesh, components, &forest, &leftover);
        for (k, &l) in leftover.iter().enumerate() {
            let set =
                |e: EdgeId, bits: &mut [u64]| bits[e.index() * words + k / 64] ^= 1 << (k % 64);
            set(l, &mut bits);
            let (a, b) = dual.ends(mesh, l);
            for e in dual.path(a, b) {
                set(e, &mut bits);
            }
        }
        Self { count, words, bits }
    }

    fn of(&self, e: EdgeId) -> &[u64] {
        &self.bits[e.index() * self.words..(e.index() + 1) * self.words]
    }
}

/// The cotree, rooted: dual nodes are faces, then one outside node per component.
struct DualTree {
    n_faces: usize,
    tree: Rooted,
    /// Per vertex: its component, which names a free side's outside node.
    vertex_component: Vec<u32>,
}

impl DualTree {
    fn new(
        mesh: &Mesh,
        components: &Components,
        forest: &RootedForest,
        leftover: &[EdgeId],
    ) -> Self {
        let mut skip = forest.in_forest(mesh.n_edges());
        leftover.iter().for_each(|e| skip[e.index()] = true);
        let vertex_component: Vec<u32> = mesh
            .vertices()
            .map(|v| components.of_vertex(v) as u32)
            .collect();
        let n_faces = mesh.n_faces();
        let links: Vec<(u32, u32, u32)> = mesh
            .edges()
            .filter(|e| !skip[e.index()])
            .map(|e| {
                let (a, b) = dual_ends(mesh, n_faces, &vertex_component, e);
                (a, b, e.index() as u32)
            })
            .collect();
        let n = n_faces + components.count();
        Self {
            n_faces,
            tree: Rooted::bfs(&Adjacency::new(n, links.into_iter())),
            vertex_component,
        }
    }

    fn ends(&self, mesh: &Mesh, e: EdgeId) -> (u32, u32) {
        dual_ends(mesh, self.n_faces, &self.vertex_component, e)
    }

    /// The primal edges crossed by the cotree path between two dual nodes.
    fn path(&self, a: u32, b: u32) -> Vec<EdgeId> {
        let mut out = Vec::new();
        self.tree
            .walk(a, b, |_, _, link, _| out.push(EdgeId::new(link as usize)));
        out
    }
}

/// The dual nodes on either side of `e`: its faces, or for a free side the
/// outside node of the component.
fn dual_ends(mesh: &Mesh, n_faces: usize, vertex_component: &[u32], e: EdgeId) -> (u32, u32) {
    let h = mesh.edge_halfedge(e);
    let node = |h| match mesh.face(h) {
        Some(f) => f.index() as u32,
        None => n_faces as u32 + vertex_component[mesh.origin(h).index()],
    };
    (node(h), node(mesh.twin(h)))
}

/// The 1-skeleton with lengths.
struct Graph {
    adjacency: Adjacency,
    lengths: Vec<f64>,
    ends: Vec<(u32, u32)>,
}

impl Graph {
    fn new(mesh: &Mesh, lengths: &[f64]) -> Self {
        let ends: Vec<(u32, u32)> = mesh
            .edges()
            .map(|e| {
                let (a, b) = mesh.edge_vertices(e);
                (a.index() as u32, b.index() as u32)
            })
            .collect();
        Self {
            adjacency: Adjacency::of_mesh(mesh, |_| true),
            lengths: lengths.to_vec(),
            ends,
        }
    }

    fn neighbours(&self, v: u32) -> &[(u32, u32)] {
        self.adjacency.of(v)
    }

    /// Dijkstra from `x`, ties by vertex id; each vertex's class vector is
    /// its tree path's cocycle parities.
    fn shortest_paths(&self, x: u32, cocycles: &Cocycles) -> PathTree {
        let n = self.adjacency.n_nodes();
        let w = cocycles.words;
        let mut tree = PathTree {
            x,
            dist: vec![f64::INFINITY; n],
            parent_edge: vec![u32::MAX; n],
            class: vec![0u64; n * w],
            words: w,
        };
        let mut heap = BinaryHeap::new();
        tree.dist[x as usize] = 0.0;
        heap.push(Entry(0.0, x));
        let mut done = vec![false; n];
        while let Some(Entry(d, v)) = heap.pop() {
            if done[v as usize] {
                continue;
            }
            done[v as usize] = true;
            if let Some(pe) = tree.parent(v) {
                let p = self.other(pe, v);
                for k in 0..w {
                    tree.class[v as usize * w + k] =
                        tree.class[p as usize * w + k] ^ cocycles.of(EdgeId::new(pe as usize))[k];
                }
            }
            for &(u, e) in self.neighbours(v) {
                let nd = d + self.lengths[e as usize];
                if nd < tree.dist[u as usize] {
                    tree.dist[u as usize] = nd;
                    tree.parent_edge[u as usize] = e;
                    heap.push(Entry(nd, u));
                }
            }
        }
        tree
    }

    fn other(&self, e: u32, v: u32) -> u32 {
        let (a, b) = self.ends[e as usize];
        if a == v {
            b
        } else {
            a
        }
    }
}

/// A heap entry: smallest distance first, then smallest vertex.
#[derive(PartialEq)]
struct Entry(f64, u32);
impl Eq for Entry {}
impl Ord for Entry {
    fn cmp(&self, other: &Self) -> Ordering {
        other.0.total_cmp(&self.0).then(other.1.cmp(&self.1))
    }
}
impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// A shortest-path tree from `x` with each vertex's class vector.
struct PathTree {
    x: u32,
    dist: Vec<f64>,
    parent_edge: Vec<u32>,
    class: Vec<u64>,
    words: usize,
}

/// A loop σ(x, e) and its class.
struct Candidate {
    length: f64,
    x: u32,
    edge: u32,
    class: Vec<u64>,
}

impl PathTree {
    fn parent(&self, v: u32) -> Option<u32> {
        let e = self.parent_edge[v as usize];
        (e != u32::MAX).then_some(e)
    }

    fn class_of(&self, v: u32) -> &[u64] {
        &self.class[v as usize * self.words..(v as usize + 1) * self.words]
    }

    /// x's own greedy: its non-tree loops by length, kept while independent.
    fn greedy_loops(&self, graph: &Graph, cocycles: &Cocycles) -> Vec<Candidate> {
        let mut loops: Vec<Candidate> = (0..graph.ends.len() as u32)
            .filter(|&e| {
                let (a, b) = graph.ends[e as usize];
                self.parent(a) != Some(e)
                    && self.parent(b) != Some(e)
                    && self.dist[a as usize].is_finite()
            })
            .map(|e| {
                let (a, b) = graph.ends[e as usize];
                let class = (0..self.words)
                    .map(|k| {
                        self.class_of(a)[k]
                            ^ self.class_of(b)[k]
                            ^ cocycles.of(EdgeId::new(e as usize))[k]
                    })
                    .collect();
                Candidate {
                    length: self.dist[a as usize]
                        + graph.lengths[e as usize]
                        + self.dist[b as usize],
                    x: self.x,
                    edge: e,
                    class,
                }
            })
            .collect();
        loops.sort_by(|a, b| a.length.total_cmp(&b.length).then(a.edge.cmp(&b.edge)));
        let mut basis = Independence::new(self.words);
        let mut kept = Vec::new();
        for c in loops {
            if kept.len() == cocycles.count {
                break;
            }
            if basis.insert(c.class.clone()) {
                kept.push(c);
            }
        }
        kept
    }

    /// The edges of σ(x, e) mod 2 (paths that share a stretch cancel there).
    fn loop_edges(&self, graph: &Graph, e: u32) -> Vec<EdgeId> {
        let mut edges = vec![e];
        let (a, b) = graph.ends[e as usize];
        for mut v in [a, b] {
            while let Some(pe) = self.parent(v) {
                edges.push(pe);
                v = graph.other(pe, v);
            }
        }
        edges.sort_unstable();
        let mut out = Vec::new();
        for run in edges.chunk_by(|p, q| p == q) {
            if run.len() % 2 == 1 {
                out.push(EdgeId::new(run[0] as usize));
            }
        }
        out
    }
}

/// Vectors over GF(2) in echelon form by leading bit.
struct Independence {
    rows: Vec<(usize, Vec<u64>)>,
    words: usize,
}

impl Independence {
    fn new(words: usize) -> Self {
        Self {
            rows: Vec::new(),
            words,
        }
    }

    /// Adds `v` when it is not in the span; returns whether it was added.
    fn insert(&mut self, mut v: Vec<u64>) -> bool {
        for (lead, row) in &self.rows {
            if v[lead / 64] >> (lead % 64) & 1 == 1 {
                for k in 0..self.words {
                    v[k] ^= row[k];
                }
            }
        }
        let lead = (0..self.words * 64).find(|&i| v[i / 64] >> (i % 64) & 1 == 1);
        match lead {
            Some(lead) => {
                self.rows.push((lead, v));
                true
            }
            None => false,
        }
    }
}
