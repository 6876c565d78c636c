//! A rooted spanning forest of the 1-skeleton and the cycles it closes.
//!
//! Every non-forest edge `e` closes exactly one cycle with the forest (its
//! fundamental cycle); homology generators are sums of those, so the forest
//! is where chains on edges become cycles on the mesh.

use std::collections::VecDeque;

use crate::{EdgeId, Mesh, VertexId};

use super::super::HomologyOverflow;

const ROOT: u32 = u32::MAX;

/// A breadth-first forest over an adjacency ([`Adjacency`]): per node its
/// parent, the link to it, and its depth.
#[derive(Clone, Debug)]
pub(crate) struct Rooted {
    parent: Vec<u32>,
    /// Per node: the link (an edge id) to its parent, or [`ROOT`].
    parent_edge: Vec<u32>,
    depth: Vec<u32>,
}

impl Rooted {
    /// Breadth-first search from each node not yet reached, in id order.
    pub fn bfs(adjacency: &Adjacency) -> Self {
        let n = adjacency.offsets.len() - 1;
        let mut me = Self {
            parent: vec![ROOT; n],
            parent_edge: vec![ROOT; n],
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
                for &(w, e) in adjacency.of(v) {
                    if !seen[w as usize] {
                        seen[w as usize] = true;
                        me.parent[w as usize] = v;
                        me.parent_edge[w as usize] = e;
                        me.depth[w as usize] = me.depth[v as usize] + 1;
                        queue.push_back(w);
                    }
                }
            }
        }
        me
    }

    /// Walks the tree path between `a` and `b`, calling `step(child,
    /// parent, link, on_a_side)` for each link, deeper end first.
    pub fn walk(&self, mut a: u32, mut b: u32, mut step: impl FnMut(u32, u32, u32, bool)) {
        while a != b {
            if self.depth[a as usize] >= self.depth[b as usize] {
                let p = self.parent[a as usize];
                step(a, p, self.parent_edge[a as usize], true);
                a = p;
            } else {
                let p = self.parent[b as usize];
                step(b, p, self.parent_edge[b as usize], false);
                b = p;
            }
        }
    }

    /// The links of the forest.
    pub fn links(&self) -> impl Iterator<Item = u32> + '_ {
        self.parent_edge.iter().copied().filter(|&e| e != ROOT)
    }
}

/// Undirected links between nodes in compressed rows: node `v`'s
/// (neighbour, link id) pairs in the order the links were given.
#[derive(Clone, Debug)]
pub(crate) struct Adjacency {
    offsets: Vec<u32>,
    around: Vec<(u32, u32)>,
}

impl Adjacency {
    /// `links` yields (a, b, link id); a loop (a = b) is listed once per end.
    pub fn new(n: usize, links: impl Iterator<Item = (u32, u32, u32)> + Clone) -> Self {
        let mut offsets = vec![0u32; n + 1];
        for (a, b, _) in links.clone() {
            offsets[a as usize + 1] += 1;
            offsets[b as usize + 1] += 1;
        }
        for i in 1..=n {
            offsets[i] += offsets[i - 1];
        }
        let mut fill = offsets.clone();
        let mut around = vec![(0u32, 0u32); offsets[n] as usize];
        for (a, b, e) in links {
            for (from, to) in [(a, b), (b, a)] {
                around[fill[from as usize] as usize] = (to, e);
                fill[from as usize] += 1;
            }
        }
        Self { offsets, around }
    }

    /// The mesh's edges that `keep` accepts, between vertices.
    pub fn of_mesh(mesh: &Mesh, keep: impl Fn(EdgeId) -> bool) -> Self {
        let kept: Vec<(u32, u32, u32)> = mesh
            .edges()
            .filter(|&e| keep(e))
            .map(|e| {
                let (a, b) = mesh.edge_vertices(e);
                (a.raw(), b.raw(), e.raw())
            })
            .collect();
        Self::new(mesh.n_vertices(), kept.into_iter())
    }

    pub fn of(&self, v: u32) -> &[(u32, u32)] {
        &self.around[self.offsets[v as usize] as usize..self.offsets[v as usize + 1] as usize]
    }

    pub fn n_nodes(&self) -> usize {
        self.offsets.len() - 1
    }
}

/// A breadth-first spanning forest of the 1-skeleton over chosen edges.
#[derive(Clone, Debug)]
pub(crate) struct RootedForest {
    tree: Rooted,
}

impl RootedForest {
    /// With every edge kept it is a BFS spanning forest; with a forest's
    /// edges it is that forest, rooted at each component's smallest vertex.
    pub fn bfs(mesh: &Mesh, keep: impl Fn(EdgeId) -> bool) -> Self {
        Self {
            tree: Rooted::bfs(&Adjacency::of_mesh(mesh, keep)),
        }
    }

    /// Per edge: whether it is a forest edge.
    pub fn in_forest(&self, n_edges: usize) -> Vec<bool> {
        let mut flags = vec![false; n_edges];
        self.tree.links().for_each(|e| flags[e as usize] = true);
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
        let (lo, hi): (VertexId, VertexId) = (a.min(b), a.max(b));
        chain.add(e, coefficient)?;
        // hi's side is walked child → parent, lo's side parent → child.
        let mut result = Ok(());
        self.tree
            .walk(hi.raw(), lo.raw(), |child, parent, link, from_hi| {
                let sign = if from_hi {
                    direction(child, parent)
                } else {
                    direction(parent, child)
                };
                if result.is_ok() {
                    result = chain.add(EdgeId::new(link as usize), coefficient * sign);
                }
            });
        result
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
