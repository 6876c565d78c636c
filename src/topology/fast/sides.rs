//! The sides of a triangle list sorted by edge: a counting sort by the
//! smaller vertex (one pass over the faces to count, one to scatter), each
//! bucket then sorted by its entries' packed keys. No hashing, and every
//! entry is one `u64`: `hi << 32 | side << 1 | leaves_lo`.

use crate::FaceList;

/// Side `s` is face `s / 3`'s side from corner `s % 3` to the next corner.
pub struct Sides {
    /// Bucket `lo` (sides whose smaller vertex is `lo`) is
    /// `entries[ends[lo - 1]..ends[lo]]` (from 0 for `lo = 0`).
    ends: Vec<u32>,
    /// Packed [`Side`]s (kept as `u64` so the allocation is zeroed by
    /// the allocator, not by a pass of its own).
    entries: Vec<u64>,
}

/// One sorted side: its id and whether it runs lo → hi.
#[derive(Clone, Copy)]
pub struct Side(u64);

impl Side {
    pub fn id(self) -> u32 {
        (self.0 as u32) >> 1
    }

    pub fn face(self) -> u32 {
        self.id() / 3
    }

    pub fn leaves_lo(self) -> bool {
        self.0 & 1 == 1
    }

    /// The corners of this side's face at its lo and at its hi vertex.
    pub fn corners(self) -> (u32, u32) {
        let s = self.id();
        let next = s - s % 3 + (s % 3 + 1) % 3;
        if self.leaves_lo() {
            (s, next)
        } else {
            (next, s)
        }
    }
}

impl Sides {
    /// The sorted sides of `faces` over `n_vertices`, or `None` unless every
    /// face is a triangle of three distinct in-range vertices and the ids
    /// fit (the caller then takes the general path, which reports why).
    pub fn of(n_vertices: usize, faces: &FaceList) -> Option<Sides> {
        let corners = faces.indices();
        let fits = n_vertices < u32::MAX as usize && corners.len() < (u32::MAX / 2) as usize;
        let triangles = faces
            .offsets()
            .iter()
            .enumerate()
            .all(|(i, &o)| o as usize == 3 * i);
        if !fits || !triangles {
            return None;
        }
        let mut ends = vec![0u32; n_vertices];
        for t in corners.chunks_exact(3) {
            let (a, b, c) = (t[0], t[1], t[2]);
            let n = n_vertices as u32;
            if a >= n || b >= n || c >= n || a == b || b == c || c == a {
                return None;
            }
            for lo in [a.min(b), b.min(c), c.min(a)] {
                ends[lo as usize] += 1;
            }
        }
        let mut sum = 0;
        for e in &mut ends {
            sum += *e;
            *e = sum - *e;
        }
        // `ends` now holds each bucket's start; scattering advances it to
        // the bucket's end.
        let mut entries = super::huge_filled(corners.len(), 0u64);
        for (f, t) in corners.chunks_exact(3).enumerate() {
            let s = 3 * f as u64;
            for (j, (v, w)) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])]
                .into_iter()
                .enumerate()
            {
                let (lo, hi) = (v.min(w), v.max(w));
                let slot = &mut ends[lo as usize];
                entries[*slot as usize] =
                    (u64::from(hi) << 32) | ((s + j as u64) << 1) | u64::from(v == lo);
                *slot += 1;
            }
        }
        Some(Sides { ends, entries })
    }

    /// Each edge as `(lo, hi, its sides)`, in (lo, hi) order; stops at
    /// the first `None` from `visit`.
    pub fn for_each_edge(
        &mut self,
        mut visit: impl FnMut(u32, u32, EdgeSides) -> Option<()>,
    ) -> Option<()> {
        let mut start = 0;
        for (lo, &end) in self.ends.iter().enumerate() {
            let bucket = &mut self.entries[start as usize..end as usize];
            start = end;
            // Buckets hold a few sides each: the standard library's sort
            // is an insertion sort at these lengths.
            bucket.sort_unstable();
            let mut rest = &bucket[..];
            while let Some(&first) = rest.first() {
                let n = rest.iter().take_while(|&&e| e >> 32 == first >> 32).count();
                let sides = match rest[..n] {
                    [_] => EdgeSides::One,
                    [s, t] => EdgeSides::Two(Side(s), Side(t)),
                    _ => EdgeSides::More,
                };
                visit(lo as u32, (first >> 32) as u32, sides)?;
                rest = &rest[n..];
            }
        }
        Some(())
    }
}

/// The sides along one edge, by id.
#[derive(Clone, Copy)]
pub enum EdgeSides {
    /// A boundary edge.
    One,
    /// An interior edge.
    Two(Side, Side),
    /// A singular edge (on three faces or more).
    More,
}
