//! Finitely generated abelian groups Z^r ⊕ Z/t₁ ⊕ … ⊕ Z/t_k in invariant
//! factor form (t₁ | t₂ | … | t_k, all > 1), and their text form.

use std::fmt;

/// An invariant factor exceeded u128.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("an invariant factor exceeds 128 bits")]
pub struct TorsionOverflow;

/// A finitely generated abelian group: Z^rank ⊕ Z/t₁ ⊕ … ⊕ Z/tₖ.
#[derive(Clone, Debug, Default, PartialEq, Eq, Hash)]
pub struct AbelianGroup {
    /// The free rank r.
    pub rank: u64,
    /// Invariant factors, ascending, each dividing the next.
    pub torsion: Vec<u128>,
}

impl AbelianGroup {
    /// Z^rank, no torsion.
    pub fn free(rank: u64) -> Self {
        Self {
            rank,
            torsion: Vec::new(),
        }
    }

    /// Z^rank ⊕ ⊕ Z/dᵢ for any nonzero dᵢ (units are dropped), normalized to
    /// invariant factors.
    pub fn from_diagonal(
        rank: u64,
        diagonal: impl IntoIterator<Item = u128>,
    ) -> Result<Self, TorsionOverflow> {
        let mut d: Vec<u128> = diagonal.into_iter().filter(|&x| x > 1).collect();
        d.sort_unstable();
        if d.windows(2).any(|w| w[1] % w[0] != 0) {
            // (a, b) → (gcd, lcm) leaves the group unchanged; sweeping each
            // entry against all later ones makes it their gcd, hence a chain.
            for i in 0..d.len() {
                for j in i + 1..d.len() {
                    let g = gcd(d[i], d[j]);
                    let l = (d[i] / g).checked_mul(d[j]).ok_or(TorsionOverflow)?;
                    (d[i], d[j]) = (g, l);
                }
            }
            d.retain(|&x| x > 1);
        }
        Ok(Self { rank, torsion: d })
    }

    /// The dimension of this group tensored with Z/p.
    pub fn dim_mod(&self, p: u128) -> u64 {
        self.rank + self.p_torsion(p)
    }

    /// The number of cyclic torsion summands of order divisible by p: the
    /// dimension of Tor(G, Z/p).
    pub fn p_torsion(&self, p: u128) -> u64 {
        self.torsion.iter().filter(|&&t| t % p == 0).count() as u64
    }
}

fn gcd(mut a: u128, mut b: u128) -> u128 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

impl fmt::Display for AbelianGroup {
    /// `0`, `Z`, `Z^2`, `Z/2`, `Z + Z/2`, `Z^3 + (Z/2)^2 + Z/4`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut parts = Vec::new();
        match self.rank {
            0 => {}
            1 => parts.push("Z".to_string()),
            r => parts.push(format!("Z^{r}")),
        }
        for run in self.torsion.chunk_by(|a, b| a == b) {
            match run.len() {
                1 => parts.push(format!("Z/{}", run[0])),
                n => parts.push(format!("(Z/{})^{n}", run[0])),
            }
        }
        if parts.is_empty() {
            write!(f, "0")
        } else {
            write!(f, "{}", parts.join(" + "))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn group(rank: u64, d: &[u128]) -> AbelianGroup {
        AbelianGroup::from_diagonal(rank, d.iter().copied()).unwrap()
    }

    #[test]
    fn text_forms() {
        assert_eq!(group(0, &[]).to_string(), "0");
        assert_eq!(group(1, &[]).to_string(), "Z");
        assert_eq!(group(2, &[]).to_string(), "Z^2");
        assert_eq!(group(0, &[2]).to_string(), "Z/2");
        assert_eq!(group(1, &[1, 2, 1]).to_string(), "Z + Z/2");
        assert_eq!(group(3, &[2, 2, 4]).to_string(), "Z^3 + (Z/2)^2 + Z/4");
    }

    #[test]
    fn diagonal_entries_become_invariant_factors() {
        // Z/2 ⊕ Z/3 ≅ Z/6; Z/4 ⊕ Z/6 ≅ Z/2 ⊕ Z/12.
        assert_eq!(group(0, &[3, 2]).torsion, vec![6]);
        assert_eq!(group(0, &[6, 4]).torsion, vec![2, 12]);
        assert_eq!(group(0, &[2, 3, 5, 4]).torsion, vec![2, 60]);
    }

    #[test]
    fn dimensions_over_prime_fields() {
        let klein_h1 = group(1, &[2]);
        assert_eq!(klein_h1.dim_mod(2), 2);
        assert_eq!(klein_h1.dim_mod(3), 1);
        assert_eq!(group(0, &[6]).p_torsion(3), 1);
        assert_eq!(group(1, &[2, 3]).to_string(), "Z + Z/6");
    }
}
