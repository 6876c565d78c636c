//! Polygon words: the classical description of a surface (or 2-complex) as
//! one polygon whose sides are labelled by letters, glued letter to letter.
//!
//! A letter is an ASCII letter with optional digits (`a`, `b12`); lowercase
//! walks its side forward (anticlockwise around the polygon), uppercase, a
//! trailing `'` or `^-1` backward. A name that occurs once is a boundary
//! side, twice a glued pair, three or more times an edge shared by that many
//! sides (`aaa`: the pseudo-projective plane, H₁ = Z/3).

use std::collections::BTreeMap;
use std::fmt;

use petgraph::unionfind::UnionFind;

use super::kind::SurfaceKind;

/// One side of the polygon.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Letter {
    /// Lowercase letter plus digits: `a`, `b2`.
    pub name: String,
    /// The side is walked against the polygon's anticlockwise direction.
    pub inverse: bool,
}

/// A polygon word: its sides in anticlockwise order.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Word {
    /// The letters, in order around the polygon.
    pub letters: Vec<Letter>,
}

/// A word that cannot be read, with the byte where reading stopped.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum WordError {
    /// No letter.
    #[error("the word is empty: expected letters such as `abAB`")]
    Empty,
    /// A character that is no letter, exponent or separator.
    #[error("byte {byte} of the word `{word}`: expected a letter, `'` or `^-1`, found `{found}`")]
    Unexpected {
        /// The word as given.
        word: String,
        /// The byte offset of the character.
        byte: usize,
        /// The character.
        found: char,
    },
    /// An exponent (`^-1`, `'`) with no letter before it.
    #[error("byte {byte} of the word `{word}`: `^` must be followed by `-1`")]
    BadExponent {
        /// The word as given.
        word: String,
        /// Where.
        byte: usize,
    },
    /// A preset name that is no preset (`genus-G`, `crosscaps-K`, …; the payload as given).
    #[error("unknown surface `{0}`: expected one of disk, cylinder, mobius, torus, klein, rp2, sphere, genus-G, crosscaps-K, connected-sum X Y, or a polygon word")]
    BadPreset(String),
    /// `connected-sum` given other than two surfaces (the payload: how many).
    #[error("connected-sum takes two surfaces (kinds, presets or words), got {0}")]
    ConnectedSumArity(usize),
    /// A word longer than the limit (the payload: its letters).
    #[error("the word has {0} letters; at most {MAX_LETTERS} are supported")]
    TooLong(usize),
}

/// More letters than this make a polygon whose corners need more
/// triangles than any reasonable `h` gives.
pub const MAX_LETTERS: usize = 200;

impl Word {
    /// Parses `a b A B`, `abAB`, `a b a^-1 b^-1`, `a1 b1 a1' b1'`.
    ///
    /// # Errors
    /// [`WordError`] naming the byte at fault.
    pub fn parse(text: &str) -> Result<Word, WordError> {
        let bytes = text.as_bytes();
        let mut letters: Vec<Letter> = Vec::new();
        let mut i = 0;
        while i < bytes.len() {
            let c = bytes[i];
            if c.is_ascii_whitespace() {
                i += 1;
            } else if c.is_ascii_alphabetic() {
                let start = i;
                i += 1;
                while i < bytes.len() && bytes[i].is_ascii_digit() {
                    i += 1;
                }
                letters.push(Letter {
                    name: text[start..i].to_ascii_lowercase(),
                    inverse: c.is_ascii_uppercase(),
                });
            } else if c == b'\'' || c == b'^' {
                let Some(last) = letters.last_mut() else {
                    return Err(unexpected(text, i));
                };
                if c == b'^' {
                    if !text[i + 1..].starts_with("-1") {
                        return Err(WordError::BadExponent {
                            word: text.to_string(),
                            byte: i,
                        });
                    }
                    i += 2;
                }
                last.inverse = !last.inverse;
                i += 1;
            } else {
                return Err(unexpected(text, i));
            }
        }
        Word::new(letters)
    }

    fn new(letters: Vec<Letter>) -> Result<Word, WordError> {
        match letters.len() {
            0 => Err(WordError::Empty),
            n if n > MAX_LETTERS => Err(WordError::TooLong(n)),
            _ => Ok(Word { letters }),
        }
    }

    /// `a1 b1 A1 B1 … ag bg Ag Bg`; the sphere `a A` for g = 0.
    pub fn genus(g: usize) -> Result<Word, WordError> {
        if g == 0 {
            return Word::parse("a A");
        }
        let text: Vec<String> = (1..=g).map(|i| format!("a{i} b{i} A{i} B{i}")).collect();
        Word::parse(&text.join(" "))
    }

    /// `a1 a1 … ak ak`; the sphere for k = 0.
    pub fn crosscaps(k: usize) -> Result<Word, WordError> {
        if k == 0 {
            return Word::parse("a A");
        }
        let text: Vec<String> = (1..=k).map(|i| format!("a{i} a{i}")).collect();
        Word::parse(&text.join(" "))
    }

    /// The word of one of the seven square kinds, read anticlockwise from
    /// the bottom side (`x` and `y` are the free sides).
    pub fn of_kind(kind: SurfaceKind) -> Word {
        let text = match kind {
            SurfaceKind::Disk => "x",
            SurfaceKind::Cylinder => "x a y A",
            SurfaceKind::Mobius => "x a y a",
            SurfaceKind::Torus => "a b A B",
            SurfaceKind::Klein => "a b a B",
            SurfaceKind::Rp2 => "a b a b",
            SurfaceKind::Sphere => "a A",
        };
        Word::parse(text).expect("the kind words parse")
    }

    /// A kind name, `genus-G`, `crosscaps-K`, or else a word.
    ///
    /// # Errors
    /// [`WordError`] when it is none of them.
    pub fn from_spec(spec: &str) -> Result<Word, WordError> {
        // A `-` cannot be in a word: such a spec was meant as a preset.
        match Word::preset(spec) {
            Err(WordError::BadPreset(_)) if !spec.contains('-') => Word::parse(spec),
            other => other,
        }
    }

    /// `connected-sum X Y`: the two specs ([`Word::from_spec`]) concatenated
    /// ([`Word::concat`]).
    ///
    /// ```
    /// use chimesh::surface::Word;
    /// let sum = Word::connected_sum(&["torus", "rp2"])?;
    /// assert_eq!(sum.to_string(), "a b A B a1 b1 a1 b1");
    /// # Ok::<(), chimesh::surface::WordError>(())
    /// ```
    ///
    /// # Errors
    /// [`WordError::ConnectedSumArity`] unless there are two; else the first
    /// spec's error, then the second's, then the concatenation's.
    pub fn connected_sum(operands: &[impl AsRef<str>]) -> Result<Word, WordError> {
        let [x, y] = operands else {
            return Err(WordError::ConnectedSumArity(operands.len()));
        };
        Word::from_spec(x.as_ref())?.concat(&Word::from_spec(y.as_ref())?)
    }

    /// A kind name, `genus-G` or `crosscaps-K`.
    ///
    /// # Errors
    /// [`WordError::BadPreset`] for anything else.
    pub fn preset(spec: &str) -> Result<Word, WordError> {
        if let Ok(kind) = spec.parse::<SurfaceKind>() {
            return Ok(Word::of_kind(kind));
        }
        let count = |prefix: &str| {
            spec.strip_prefix(prefix).map(|n| {
                n.parse::<usize>()
                    .map_err(|_| WordError::BadPreset(spec.into()))
            })
        };
        if let Some(g) = count("genus-") {
            return Word::genus(g?);
        }
        if let Some(k) = count("crosscaps-") {
            return Word::crosscaps(k?);
        }
        Err(WordError::BadPreset(spec.into()))
    }

    /// This word with `b` circles of boundary cut out: `c d C` per circle
    /// (`d` the new free side), names fresh.
    pub fn with_boundary(&self, b: usize) -> Result<Word, WordError> {
        let mut letters = self.letters.clone();
        for _ in 0..b {
            let c = self.fresh(&letters, 'c');
            letters.push(Letter {
                name: c.clone(),
                inverse: false,
            });
            let d = self.fresh(&letters, 'd');
            letters.push(Letter {
                name: d,
                inverse: false,
            });
            letters.push(Letter {
                name: c,
                inverse: true,
            });
        }
        Word::new(letters)
    }

    /// The two words one after the other, the second's names renamed apart:
    /// the connected sum at the first corner when both are closed surfaces
    /// (the boundary connected sum when that corner lies on a free side).
    pub fn concat(&self, other: &Word) -> Result<Word, WordError> {
        let mut letters = self.letters.clone();
        let mut renamed: BTreeMap<&str, String> = BTreeMap::new();
        for l in &other.letters {
            let name = match renamed.get(l.name.as_str()) {
                Some(n) => n.clone(),
                None => {
                    let base = l.name.chars().next().unwrap_or('a');
                    let n = self.fresh(&letters, base);
                    renamed.insert(&l.name, n.clone());
                    n
                }
            };
            letters.push(Letter {
                name,
                inverse: l.inverse,
            });
        }
        Word::new(letters)
    }

    /// `base` followed by the smallest number that no letter of `taken` uses.
    fn fresh(&self, taken: &[Letter], base: char) -> String {
        (1..)
            .map(|k| format!("{base}{k}"))
            .find(|n| taken.iter().all(|l| &l.name != n))
            .expect("some number is free")
    }

    /// Occurrences of each name, in order of first occurrence.
    pub fn occurrences(&self) -> Vec<Vec<usize>> {
        let mut index: BTreeMap<&str, usize> = BTreeMap::new();
        let mut out: Vec<Vec<usize>> = Vec::new();
        for (i, l) in self.letters.iter().enumerate() {
            let k = *index.entry(&l.name).or_insert_with(|| {
                out.push(Vec::new());
                out.len() - 1
            });
            out[k].push(i);
        }
        out
    }

    /// The polygon's corners glued into vertices: corner `i` is where
    /// letter `i` starts. Returns the class of each corner (numbered by
    /// first corner).
    pub fn corner_classes(&self) -> Vec<usize> {
        let n = self.letters.len();
        let mut uf = UnionFind::<usize>::new(n);
        // A letter's tail and head corners, in the letter's own direction.
        let ends = |i: usize| {
            let (a, b) = (i, (i + 1) % n);
            if self.letters[i].inverse {
                (b, a)
            } else {
                (a, b)
            }
        };
        for occ in self.occurrences() {
            for &j in &occ[1..] {
                let (a, b) = (ends(occ[0]), ends(j));
                uf.union(a.0, b.0);
                uf.union(a.1, b.1);
            }
        }
        let labels = uf.into_labeling();
        let mut number: BTreeMap<usize, usize> = BTreeMap::new();
        labels
            .iter()
            .map(|r| {
                let next = number.len();
                *number.entry(*r).or_insert(next)
            })
            .collect()
    }

    /// χ of the glued complex: corner classes − distinct letters + 1 face.
    pub fn euler_characteristic(&self) -> i64 {
        let vertices = self.corner_classes().into_iter().max().map_or(0, |m| m + 1);
        vertices as i64 - self.occurrences().len() as i64 + 1
    }
}

fn unexpected(text: &str, byte: usize) -> WordError {
    WordError::Unexpected {
        word: text.to_string(),
        byte,
        found: text[byte..].chars().next().unwrap_or('?'),
    }
}

impl fmt::Display for Word {
    /// Letters separated by spaces, inverses in uppercase: `a1 b1 A1 B1`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, l) in self.letters.iter().enumerate() {
            if i > 0 {
                f.write_str(" ")?;
            }
            if l.inverse {
                f.write_str(&l.name.to_ascii_uppercase())?;
            } else {
                f.write_str(&l.name)?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_spelling_of_the_torus_is_the_same_word() {
        let want = Word::parse("abAB").unwrap();
        for text in ["a b A B", "a b a^-1 b^-1", "a b a' b'", " ab\tAB "] {
            assert_eq!(Word::parse(text).unwrap(), want, "{text}");
        }
        assert_eq!(want.to_string(), "a b A B");
        assert_eq!(Word::parse("a1 b12 A1'").unwrap().to_string(), "a1 b12 a1");
    }

    #[test]
    fn bad_words_name_the_byte() {
        assert_eq!(Word::parse("  "), Err(WordError::Empty));
        assert_eq!(
            Word::parse("ab+c"),
            Err(WordError::Unexpected {
                word: "ab+c".into(),
                byte: 2,
                found: '+'
            })
        );
        assert!(matches!(
            Word::parse("a^2"),
            Err(WordError::BadExponent { byte: 1, .. })
        ));
        assert!(matches!(
            Word::parse("'a"),
            Err(WordError::Unexpected { byte: 0, .. })
        ));
        assert!(matches!(
            Word::from_spec("genus-x"),
            Err(WordError::BadPreset(_))
        ));
        assert!(matches!(
            Word::preset("donut"),
            Err(WordError::BadPreset(_))
        ));
        assert_eq!(Word::from_spec("donut").unwrap().letters.len(), 5);
    }

    #[test]
    fn library_errors_name_no_command_line_flag() {
        // The CLI adds its flags (#19): the library is used without one.
        let messages = [
            Word::preset("genus-x").unwrap_err().to_string(),
            crate::surface::SurfaceError::InvalidH { h: 0.0 }.to_string(),
            Word::parse("ab+").unwrap_err().to_string(),
        ];
        for m in messages {
            assert!(!m.contains("--"), "{m}");
        }
    }

    #[test]
    fn euler_characteristics_of_the_classics() {
        let chi = |s: &str| Word::from_spec(s).unwrap().euler_characteristic();
        assert_eq!(chi("genus-3"), -4);
        assert_eq!(chi("crosscaps-3"), -1);
        assert_eq!(chi("aaa"), 1);
        assert_eq!(chi("a"), 1);
        for kind in SurfaceKind::ALL {
            assert_eq!(chi(kind.name()), kind.euler_characteristic(), "{kind}");
        }
        let torus_with_hole = Word::genus(1).unwrap().with_boundary(1).unwrap();
        assert_eq!(torus_with_hole.to_string(), "a1 b1 A1 B1 c1 d1 C1");
        assert_eq!(torus_with_hole.euler_characteristic(), -1);
    }

    #[test]
    fn concatenation_renames_apart() {
        let t = Word::of_kind(SurfaceKind::Torus);
        let sum = t.concat(&t).unwrap();
        assert_eq!(sum.to_string(), "a b A B a1 b1 A1 B1");
        assert_eq!(sum.euler_characteristic(), -2);
    }
}
