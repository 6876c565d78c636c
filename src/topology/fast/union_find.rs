//! Disjoint sets over `u32` indices, plain and with a parity per element.
//!
//! Roots are always the smallest index of their set (union by index, path
//! halving), so every result is a function of the unions alone: no rank
//! ties, no hashing.

/// Disjoint sets of `0..n`.
pub struct DisjointSets {
    parent: Vec<u32>,
}

impl DisjointSets {
    /// `n` singletons.
    pub fn new(n: usize) -> Self {
        let mut parent = crate::huge::vec_with_capacity(n);
        parent.extend(0..n as u32);
        Self { parent }
    }

    /// The root of `x`'s set, halving the path on the way.
    pub fn find(&mut self, mut x: u32) -> u32 {
        loop {
            let p = self.parent[x as usize];
            if p == x {
                return x;
            }
            let grand = self.parent[p as usize];
            self.parent[x as usize] = grand;
            x = grand;
        }
    }

    /// Merges `b`'s set into the set whose root is `root`; returns the
    /// merged set's root (saves the find of `root` for a run of unions
    /// with one vertex).
    pub fn union_root(&mut self, root: u32, b: u32) -> u32 {
        let rb = self.find(b);
        let (lo, hi) = if root < rb { (root, rb) } else { (rb, root) };
        self.parent[hi as usize] = lo;
        lo
    }

    /// Merges the sets of `a` and `b`; false when they were one already.
    pub fn union(&mut self, a: u32, b: u32) -> bool {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra == rb {
            return false;
        }
        let (lo, hi) = if ra < rb { (ra, rb) } else { (rb, ra) };
        self.parent[hi as usize] = lo;
        true
    }
}

/// Disjoint sets where each element carries a bit relative to its root:
/// the 2-colouring behind orientability (colour = reverse the face or not).
pub struct ParitySets {
    parent: Vec<u32>,
    /// Colour of each element XOR the colour of its parent.
    parity: Vec<u8>,
}

impl ParitySets {
    /// `n` singletons.
    pub fn new(n: usize) -> Self {
        Self {
            parent: (0..n as u32).collect(),
            parity: vec![0; n],
        }
    }

    /// The root of `x` and `x`'s colour relative to it; compresses the path.
    fn find(&mut self, x: u32) -> (u32, u8) {
        let (mut root, mut bit) = (x, 0);
        while self.parent[root as usize] != root {
            bit ^= self.parity[root as usize];
            root = self.parent[root as usize];
        }
        // Second walk: point every element of the path at the root.
        let (mut cur, mut cur_bit) = (x, bit);
        while self.parent[cur as usize] != cur {
            let next = self.parent[cur as usize];
            let next_bit = cur_bit ^ self.parity[cur as usize];
            self.parent[cur as usize] = root;
            self.parity[cur as usize] = cur_bit;
            (cur, cur_bit) = (next, next_bit);
        }
        (root, bit)
    }

    /// Asks for colour(a) XOR colour(b) = `differ`; false when the sets
    /// already fix the opposite (a contradiction: no 2-colouring).
    pub fn relate(&mut self, a: u32, b: u32, differ: bool) -> bool {
        let ((ra, pa), (rb, pb)) = (self.find(a), self.find(b));
        let want = u8::from(differ);
        if ra == rb {
            return pa ^ pb == want;
        }
        let (lo, hi) = if ra < rb { (ra, rb) } else { (rb, ra) };
        self.parent[hi as usize] = lo;
        self.parity[hi as usize] = pa ^ pb ^ want;
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unions_merge_and_report_cycles() {
        let mut s = DisjointSets::new(5);
        assert!(s.union(3, 1));
        assert!(s.union(1, 4));
        assert!(!s.union(4, 3));
        assert_eq!((s.find(4), s.find(0), s.find(2)), (1, 0, 2));
        // A run of unions with 4: the root follows the merged set.
        let four = s.find(4);
        let root = s.union_root(four, 0);
        assert_eq!((root, s.union_root(root, 2)), (0, 0));
        assert_eq!((s.find(3), s.find(2)), (0, 0));
    }

    #[test]
    fn an_odd_cycle_has_no_two_colouring() {
        let mut s = ParitySets::new(4);
        assert!(s.relate(0, 1, true));
        assert!(s.relate(1, 2, true));
        // 0 and 2 have the same colour: consistent, then contradicted.
        assert!(s.relate(2, 0, false));
        assert!(!s.relate(0, 2, true));
        assert!(s.relate(3, 2, false));
        assert!(!s.relate(3, 1, false));
    }
}
