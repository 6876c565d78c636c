//! Welding a triangle soup by exact position.
//!
//! One pass over the corners with an open-addressing hash table (linear
//! probing, at most half full) whose 16-byte slots hold the key itself
//! beside the vertex id: a lookup touches one slot, mostly one cache line,
//! and never the positions array. A radix sort of the 12-byte keys would
//! make several passes over 16 bytes per corner; the table makes one. The
//! table is only a lookup: ids are handed out in order of first occurrence,
//! so its layout never reaches the output. With the slots of the triangle
//! eight ahead prefetched, a binary read and weld of the benchmark's
//! 2M-triangle torus runs at about 450 MB/s (`tools/bench-io/run --stl`);
//! without, the misses queued up and it ran at 176 MB/s.

/// A shared-vertex triangle mesh.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Welded {
    /// In order of first occurrence among the corners.
    pub positions: Vec<[f32; 3]>,
    /// One per facet, indices into `positions`.
    pub triangles: Vec<[u32; 3]>,
}

/// Why a corner list cannot be turned into triangles.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum WeldError {
    /// Not three corners per triangle.
    #[error("{corners} corners: not three per triangle")]
    Ragged {
        /// Corners given.
        corners: usize,
    },
    /// More corners than 32-bit ids can number.
    #[error("{corners} corners: more than 32-bit vertex ids can number")]
    TooMany {
        /// Corners given.
        corners: usize,
    },
}

fn check(corners: &[[f32; 3]]) -> Result<(), WeldError> {
    let n = corners.len();
    if !n.is_multiple_of(3) {
        return Err(WeldError::Ragged { corners: n });
    }
    if n > u32::MAX as usize {
        return Err(WeldError::TooMany { corners: n });
    }
    Ok(())
}

/// The unwelded form: every corner its own vertex (`positions` are the
/// corners, `triangles` are `[0, 1, 2], [3, 4, 5], …`).
///
/// # Errors
/// [`WeldError`] when `corners` are not three per triangle or too many.
pub fn soup(corners: &[[f32; 3]]) -> Result<Welded, WeldError> {
    check(corners)?;
    let mut triangles = crate::huge::vec_with_capacity(corners.len() / 3);
    triangles.extend((0..corners.len() as u32 / 3).map(|t| [3 * t, 3 * t + 1, 3 * t + 2]));
    Ok(Welded {
        positions: corners.to_vec(),
        triangles,
    })
}

/// Welds corners with equal coordinates into shared vertices: bitwise
/// equal, except that `-0.0` equals `0.0` (see the module docs). Each
/// vertex keeps its first corner's bits.
///
/// # Errors
/// [`WeldError`] when `corners` are not three per triangle or too many.
pub fn weld(corners: &[[f32; 3]]) -> Result<Welded, WeldError> {
    check(corners)?;
    // A closed mesh has about half as many vertices as facets.
    let mut table = Table::with_capacity(corners.len() / 6);
    let mut positions = crate::huge::vec_with_capacity(corners.len() / 4);
    let mut triangles = crate::huge::vec_with_capacity(corners.len() / 3);
    for (t, tri) in corners.chunks_exact(3).enumerate() {
        // Each lookup is a cache miss in a table far larger than the cache;
        // asking for the slots of a later triangle now lets the misses of
        // several triangles overlap instead of queueing one by one.
        if let Some(ahead) = corners.get(3 * (t + AHEAD)..3 * (t + AHEAD) + 3) {
            ahead.iter().for_each(|&c| table.prefetch(c));
        }
        let mut id = |c: [f32; 3]| table.id(c, &mut positions);
        triangles.push([id(tri[0]), id(tri[1]), id(tri[2])]);
    }
    Ok(Welded {
        positions,
        triangles,
    })
}

/// How many triangles ahead [`weld`] asks for the slots it will probe.
const AHEAD: usize = 8;

/// The bits a coordinate is compared by: `-0.0` as `0.0`.
#[inline(always)]
fn key(c: [f32; 3]) -> [u32; 3] {
    c.map(|x| {
        let b = x.to_bits();
        if b == 0x8000_0000 {
            0
        } else {
            b
        }
    })
}

/// A folded 64×64→128-bit multiply of the key (as in foldhash and
/// wyhash): every input bit moves every output bit, which a plain
/// multiplicative hash does not do for the high words.
#[inline(always)]
fn hash(k: [u32; 3]) -> u64 {
    let a = (u64::from(k[0]) | u64::from(k[1]) << 32) ^ 0x243F_6A88_85A3_08D3;
    let b = u64::from(k[2]) ^ 0x1319_8A2E_0370_7344;
    let m = u128::from(a) * u128::from(b | 1 << 63);
    (m as u64) ^ (m >> 64) as u64
}

/// `n` empty slots, on huge pages when large: the table is touched at
/// random, so 4 KiB pages would each fault (and miss the TLB) separately.
fn zeroed(n: usize) -> Vec<[u32; 4]> {
    let mut slots = crate::huge::vec_with_capacity(n);
    slots.resize(n, [0; 4]);
    slots
}

/// Open addressing, linear probing; a slot is `[x, y, z, id + 1]`, so that
/// zeroed memory (which the allocator gives without touching it) is empty.
struct Table {
    slots: Vec<[u32; 4]>,
    shift: u32,
    len: usize,
}

impl Table {
    /// Room for `n` keys before growing.
    fn with_capacity(n: usize) -> Table {
        let slots = (2 * n).next_power_of_two().max(64);
        Table {
            slots: zeroed(slots),
            shift: 64 - slots.trailing_zeros(),
            len: 0,
        }
    }

    /// Asks the CPU to bring the first slot `c` would probe into the cache.
    #[inline(always)]
    fn prefetch(&self, c: [f32; 3]) {
        let i = (hash(key(c)) >> self.shift) as usize;
        #[cfg(target_arch = "x86_64")]
        // SAFETY: a prefetch is only a hint: it never faults and changes no
        // memory; `i` is in bounds anyway (the shift leaves log2(len) bits).
        unsafe {
            use std::arch::x86_64::{_mm_prefetch, _MM_HINT_T0};
            _mm_prefetch::<_MM_HINT_T0>(self.slots.as_ptr().add(i).cast());
        }
        #[cfg(not(target_arch = "x86_64"))]
        let _ = i;
    }

    /// The id of `c`'s vertex, appending `c` to `positions` if it is new.
    #[inline(always)]
    fn id(&mut self, c: [f32; 3], positions: &mut Vec<[f32; 3]>) -> u32 {
        let k = key(c);
        let mask = self.slots.len() - 1;
        let mut i = (hash(k) >> self.shift) as usize;
        loop {
            let s = self.slots[i];
            if s[3] == 0 {
                break;
            }
            if [s[0], s[1], s[2]] == k {
                return s[3] - 1;
            }
            i = (i + 1) & mask;
        }
        // At most u32::MAX corners (checked), so the id fits.
        let id = positions.len() as u32;
        positions.push(c);
        self.slots[i] = [k[0], k[1], k[2], id + 1];
        self.len += 1;
        if 2 * self.len > self.slots.len() {
            self.grow();
        }
        id
    }

    fn grow(&mut self) {
        let old = std::mem::take(&mut self.slots);
        let slots = 2 * old.len();
        self.slots = zeroed(slots);
        self.shift -= 1;
        let mask = slots - 1;
        for s in old.into_iter().filter(|s| s[3] != 0) {
            let mut i = (hash([s[0], s[1], s[2]]) >> self.shift) as usize;
            while self.slots[i][3] != 0 {
                i = (i + 1) & mask;
            }
            self.slots[i] = s;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use std::collections::BTreeMap;

    /// The obvious weld, for comparison.
    fn naive(corners: &[[f32; 3]]) -> Welded {
        let mut ids = BTreeMap::new();
        let mut w = Welded::default();
        for t in corners.chunks_exact(3) {
            let mut id = |c: [f32; 3]| {
                let k = key(c);
                *ids.entry(k).or_insert_with(|| {
                    w.positions.push(c);
                    w.positions.len() as u32 - 1
                })
            };
            let tri = [id(t[0]), id(t[1]), id(t[2])];
            w.triangles.push(tri);
        }
        w
    }

    /// Coordinates from a small set, so that corners repeat, with signed
    /// zeros and a NaN among them.
    fn coordinate() -> impl Strategy<Value = f32> {
        prop_oneof![
            Just(0.0f32),
            Just(-0.0f32),
            Just(f32::NAN),
            (-3i32..3).prop_map(|i| i as f32 * 0.5),
            any::<f32>(),
        ]
    }

    proptest! {
        #[test]
        fn agrees_with_a_btreemap_weld(
            corners in proptest::collection::vec([coordinate(), coordinate(), coordinate()], 0..300)
                .prop_map(|mut c| { c.truncate(c.len() / 3 * 3); c })
        ) {
            let ours = weld(&corners).unwrap();
            let theirs = naive(&corners);
            prop_assert_eq!(&ours.triangles, &theirs.triangles);
            let bits = |w: &Welded| w.positions.iter().map(|p| p.map(f32::to_bits)).collect::<Vec<_>>();
            prop_assert_eq!(bits(&ours), bits(&theirs));
        }
    }

    #[test]
    fn grows_past_its_first_capacity_and_keeps_first_occurrence_order() {
        // Every corner distinct: the table starts sized for a sixth of them.
        let corners: Vec<[f32; 3]> = (0..3000).map(|i| [i as f32, 0.0, 1.0]).collect();
        let w = weld(&corners).unwrap();
        assert_eq!(w.positions, corners);
        assert_eq!(w.triangles[999], [2997, 2998, 2999]);
    }

    #[test]
    fn signed_zeros_weld_and_keep_the_first_bits() {
        let c = [[-0.0, 0.0, 1.0], [0.0, 0.0, 1.0], [1.0, 1.0, 1.0]];
        let w = weld(&c).unwrap();
        assert_eq!(w.triangles, [[0, 0, 1]]);
        assert_eq!(w.positions[0][0].to_bits(), (-0.0f32).to_bits());
    }

    #[test]
    fn soup_numbers_every_corner() {
        let c = [[1.0, 2.0, 3.0]; 6];
        let s = soup(&c).unwrap();
        assert_eq!(s.positions.len(), 6);
        assert_eq!(s.triangles, [[0, 1, 2], [3, 4, 5]]);
        assert_eq!(weld(&c).unwrap().triangles, [[0, 0, 0], [0, 0, 0]]);
    }

    #[test]
    fn ragged_corners_are_refused() {
        assert_eq!(
            weld(&[[0.0; 3]; 4]).unwrap_err().to_string(),
            "4 corners: not three per triangle"
        );
        assert!(soup(&[[0.0; 3]; 2]).is_err());
    }
}
