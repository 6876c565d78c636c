//! A rooted spanning forest of the 1-skeleton and the cycles it closes.
//!
//! Every non-forest edge `e` closes exactly one cycle with the forest (its
//! fundamental cycle); homology generators are sums of those, so the forest
//! is where chains on edges become cycles on the mesh.

use std::collections::VecDeque;

use crate::{EdgeId, Mesh, VertexId};

use super::super::HomologyOverflow;

const ROOT: u32 = u32::MAX;

/// Parent pointers of a breadth-first forest over chosen edges.
#[derive(Clone, Debug)]
pub(crate) struct RootedForest {
    /// Per vertex: the edge to its parent, or [`ROOT`].
    parent_edge: Vec<u32>,
    parent: Vec<u32>,
    depth: Vec<u32>,
}

impl RootedForest {
    /// Breadth-first search from each vertex not yet reached (in id order)
    /// along the edges `keep` accepts; with every edge kept it is a BFS
    /// spanning forest, with a forest's edges it is that forest, rooted.
    pub fn bfs(mesh: &Mesh, keep: impl Fn(EdgeId) -> bool) -> Self {
        let n = mesh.n_vertices();
        let (offsets, around) = adjacency(mesh, &keep);
        let mut forest = Self {
            parent_edge: vec![ROOT; n],
            parent: vec![ROOT; n],
            depth: vec![0; n],
        };
        let mut seen = vec![false; n];
        let mut queue = VecDeque::new();
        for root in 0..n {
            if seen[root] {
                continue;
            }
            seen[root] = true;
            queue.push_back(root as u32);
            while let Some(v) = queue.pop_front() {
                let range = offsets[v as usize] as usize..offsets[v as usize + 1] as usize;
                for &(w, e) in &around[range] {
                    if !seen[w as usize] {
                        seen[w as usize] = true;
                        forest.parent[w as usize] = v;
                        forest.parent_edge[w as usize] = e;
                        forest.depth[w as usize] = forest.depth[v as usize] + 1;
                        queue.push_back(w);
                    }
                }
            }
        }
        forest
    }

    /// Per edge: whether it is a forest edge.
    pub fn in_forest(&self, n_edges: usize) -> Vec<bool> {
        let mut flags = vec![false; n_edges];
        for &e in self.parent_edge.iter().filter(|&&e| e != ROOT) {
            flags[e as usize] = true;
        }
        flags
    }

    /// Adds `coefficient` times the fundamental cycle of `e` to `chain`:
    /// `e` from its smaller vertex to its larger, then back along the forest.
    pub fn add_fundamental_cycle(
        &self,
        mesh: &Mesh,
        e: EdgeId,
        coefficient: i64,
        chain: &mut ChainBuilder,
    ) -> Result<(), HomologyOverflow> {
        let (a, b) = mesh.edge_vertices(e);
        let (lo, hi) = (a.min(b), a.max(b));
        chain.add(e, coefficient)?;
        // Walk from hi up and from lo up until they meet: hi's side is
        // traversed child → parent, lo's side parent → child.
        let (mut x, mut y) = (hi.raw(), lo.raw());
        while x != y {
            if self.depth[x as usize] >= self.depth[y as usize] {
                let p = self.parent[x as usize];
                chain.add(self.edge_to_parent(x), coefficient * direction(x, p))?;
                x = p;
            } else {
                let p = self.parent[y as usize];
                chain.add(self.edge_to_parent(y), coefficient * direction(p, y))?;
                y = p;
            }
        }
        Ok(())
    }

    fn edge_to_parent(&self, v: u32) -> EdgeId {
        EdgeId::new(self.parent_edge[v as usize] as usize)
    }
}

/// +1 when walking `from → to` follows the edge's direction (smaller id to larger).
fn direction(from: u32, to: u32) -> i64 {
    if from <= to {
        1
    } else {
        -1
    }
}

/// Each vertex's (neighbour, edge) pairs along kept edges, in edge order.
fn adjacency(mesh: &Mesh, keep: &impl Fn(EdgeId) -> bool) -> (Vec<u32>, Vec<(u32, u32)>) {
    let n = mesh.n_vertices();
    let mut offsets = vec![0u32; n + 1];
    let kept: Vec<(VertexId, VertexId, EdgeId)> = mesh
        .edges()
        .filter(|&e| keep(e))
        .map(|e| {
            let (a, b) = mesh.edge_vertices(e);
            (a, b, e)
        })
        .collect();
    for &(a, b, _) in &kept {
        offsets[a.index() + 1] += 1;
        offsets[b.index() + 1] += 1;
    }
    for i in 1..=n {
        offsets[i] += offsets[i - 1];
    }
    let mut fill = offsets.clone();
    let mut around = vec![(0u32, 0u32); offsets[n] as usize];
    for &(a, b, e) in &kept {
        for (from, to) in [(a, b), (b, a)] {
            around[fill[from.index()] as usize] = (to.raw(), e.raw());
            fill[from.index()] += 1;
        }
    }
    (offsets, around)
}

/// An integer 1-chain being summed: coefficients per edge, dense, with the
/// list of edges touched so finishing costs only what was used.
#[derive(Clone, Debug)]
pub(crate) struct ChainBuilder {
    coefficient: Vec<i64>,
    touched: Vec<u32>,
}

impl ChainBuilder {
    pub fn new(n_edges: usize) -> Self {
        Self {
            coefficient: vec![0; n_edges],
            touched: Vec::new(),
        }
    }

    fn add(&mut self, e: EdgeId, c: i64) -> Result<(), HomologyOverflow> {
        let slot = &mut self.coefficient[e.index()];
        if *slot == 0 {
            self.touched.push(e.raw());
        }
        *slot = slot.checked_add(c).ok_or(HomologyOverflow)?;
        Ok(())
    }

    /// The nonzero terms in edge order; the builder is empty afterwards.
    pub fn take(&mut self) -> Vec<(EdgeId, i64)> {
        self.touched.sort_unstable();
        self.touched.dedup();
        let mut out = Vec::with_capacity(self.touched.len());
        for &e in &self.touched {
            let c = std::mem::take(&mut self.coefficient[e as usize]);
            if c != 0 {
                out.push((EdgeId::new(e as usize), c));
            }
        }
        self.touched.clear();
        out
    }
}
