//! SplitMix64: tiny, fast, and the same sequence on every machine, which is
//! all a mutation fuzzer needs (no dependency to build).

pub struct Rng(u64);

impl Rng {
    /// The generator of mutant `index` of a session: each mutant can be
    /// replayed alone (`--only`) without generating the ones before it.
    pub fn for_mutant(seed: u64, index: u64) -> Self {
        let mut r = Rng(seed ^ index.wrapping_mul(0xD1B5_4A32_D192_ED03));
        r.next_u64();
        r
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `0..n`; 0 when `n` is 0.
    pub fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            return 0;
        }
        (self.next_u64() % n as u64) as usize
    }

    /// True with probability `1 / n`.
    pub fn one_in(&mut self, n: usize) -> bool {
        self.below(n) == 0
    }

    /// In `1..=few`, or one time in `rarely` in `1..=many`: mostly small
    /// edits, now and then a large one.
    pub fn count(&mut self, few: usize, many: usize, rarely: usize) -> usize {
        let most = if self.one_in(rarely) { many } else { few };
        1 + self.below(most)
    }

    pub fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
}
