//! Mutations of a seed file. Byte-level ones (bit flips, inserts, deletes,
//! truncations, splices from other seeds) find what a parser does with
//! garbage; structure-aware ones (header counts, OBJ indices, property
//! types, the PLY format line, duplicated lines) get past the first check and
//! reach the readers' bodies, the mesh build, canon and the writers.

use crate::rng::Rng;

/// A mutated file and what was done to it, in order.
pub struct Mutant {
    pub bytes: Vec<u8>,
    pub ops: Vec<String>,
}

/// Mutants never grow past this: the seeds are small, and a run's cost should
/// follow from what the program does with the bytes, not from their number.
const MAX_LEN: usize = 1 << 20;

/// Applies one to four mutations to `seed`; `others` are the splice donors.
pub fn mutate(seed: &[u8], others: &[&[u8]], rng: &mut Rng) -> Mutant {
    let mut m = Mutant {
        bytes: seed.to_vec(),
        ops: Vec::new(),
    };
    // Mostly one or two mutations: each extra one makes a mutant less likely
    // to get past the header.
    let n = [1, 1, 1, 2, 2, 3, 4][rng.below(7)];
    for _ in 0..n {
        let op = mutate_once(&mut m.bytes, others, rng);
        m.ops.push(op);
        m.bytes.truncate(MAX_LEN);
    }
    m
}

/// One mutation, chosen by weight; a structural one that finds nothing to
/// edit (no header in an OBJ) falls back to a bit flip.
fn mutate_once(b: &mut Vec<u8>, others: &[&[u8]], rng: &mut Rng) -> String {
    let structural = match rng.below(20) {
        0..=2 => edit_number(b, rng),
        3 => swap_format(b, rng),
        4 => edit_type(b, rng),
        5 => duplicate_line(b, rng),
        6 => delete_line(b, rng),
        7 => copy_line(b, rng),
        8 => stretch_face(b, rng),
        9 => splice(b, others, rng),
        10 => Some(overwrite_word(b, rng)),
        11 => Some(truncate(b, rng)),
        12 | 13 => Some(insert_byte(b, rng)),
        14 | 15 => Some(delete_bytes(b, rng)),
        _ => None,
    };
    structural.unwrap_or_else(|| flip_bit(b, rng))
}

fn flip_bit(b: &mut [u8], rng: &mut Rng) -> String {
    if b.is_empty() {
        return "flip: empty file".into();
    }
    let at = rng.below(b.len());
    let bit = rng.below(8);
    b[at] ^= 1 << bit;
    format!("flip bit {bit} of byte {at}")
}

/// Bytes that change the meaning of text formats, and a few binary extremes.
const INTERESTING_BYTES: &[u8] = b"\n\r \t-+.0159eE#/\\\0\xff\x80";

/// Binary words a body field could hold at its limits: zero, all ones, the
/// signed extremes, and float NaN and infinity, little- and big-endian.
const WORDS: &[&[u8]] = &[
    &[0, 0, 0, 0],
    &[0xff, 0xff, 0xff, 0xff],
    &[0xff, 0xff, 0xff, 0x7f],
    &[0x7f, 0xff, 0xff, 0xff],
    &[0, 0, 0, 0x80],
    &[0x80, 0, 0, 0],
    &[0, 0, 0xc0, 0x7f],
    &[0x7f, 0xc0, 0, 0],
    &[0, 0, 0x80, 0x7f],
    &[0x7f, 0x80, 0, 0],
    &[0xff],
    &[0x80],
    &[0xff, 0xff],
];

/// Overwrites bytes with such a word: a binary PLY's list count, index or
/// coordinate at an extreme (a bit flip seldom gets there).
fn overwrite_word(b: &mut Vec<u8>, rng: &mut Rng) -> String {
    let word = *rng.pick(WORDS);
    let at = rng.below(b.len() + 1);
    let end = (at + word.len()).min(b.len());
    b.splice(at..end, word.iter().copied());
    format!("overwrite with {word:02x?} at {at}")
}

fn insert_byte(b: &mut Vec<u8>, rng: &mut Rng) -> String {
    let at = rng.below(b.len() + 1);
    let byte = if rng.one_in(2) {
        *rng.pick(INTERESTING_BYTES)
    } else {
        rng.next_u64() as u8
    };
    b.insert(at, byte);
    format!("insert byte {byte:#04x} at {at}")
}

fn delete_bytes(b: &mut Vec<u8>, rng: &mut Rng) -> String {
    let at = rng.below(b.len());
    let len = rng.count(2, 64, 4).min(b.len() - at.min(b.len()));
    b.drain(at..at + len);
    format!("delete {len} bytes at {at}")
}

fn truncate(b: &mut Vec<u8>, rng: &mut Rng) -> String {
    let at = rng.below(b.len() + 1);
    b.truncate(at);
    format!("truncate to {at} bytes")
}

/// Copies 1–256 bytes of another seed into this one, inserted or overwriting.
fn splice(b: &mut Vec<u8>, others: &[&[u8]], rng: &mut Rng) -> Option<String> {
    let donor = *rng.pick(others);
    if donor.is_empty() {
        return None;
    }
    let from = rng.below(donor.len());
    let len = (1 + rng.below(256)).min(donor.len() - from);
    let chunk = &donor[from..from + len];
    let at = rng.below(b.len() + 1);
    if rng.one_in(2) {
        b.splice(at..at, chunk.iter().copied());
        Some(format!("splice {len} donor bytes in at {at}"))
    } else {
        let end = (at + len).min(b.len());
        b.splice(at..end, chunk.iter().copied());
        Some(format!("splice {len} donor bytes over {at}..{end}"))
    }
}

/// Byte ranges of the lines of `b` (without their `\n`).
fn lines(b: &[u8]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut start = 0;
    for (i, &c) in b.iter().enumerate() {
        if c == b'\n' {
            out.push((start, i));
            start = i + 1;
        }
    }
    if start < b.len() {
        out.push((start, b.len()));
    }
    out
}

/// Repeats a line: a few times, or (one time in eight) thousands of times,
/// where anything quadratic in the number of equal elements shows.
fn duplicate_line(b: &mut Vec<u8>, rng: &mut Rng) -> Option<String> {
    let ls = lines(b);
    let &(s, e) = ls.get(rng.below(ls.len()))?;
    let copies = rng.count(3, 3000, 8);
    let mut line = b[s..e].to_vec();
    line.push(b'\n');
    let at = (e + 1).min(b.len());
    let block: Vec<u8> = line.repeat(copies);
    b.splice(at..at, block);
    Some(format!("duplicate the line at byte {s} {copies} times"))
}

fn delete_line(b: &mut Vec<u8>, rng: &mut Rng) -> Option<String> {
    let ls = lines(b);
    let &(s, e) = ls.get(rng.below(ls.len()))?;
    b.drain(s..(e + 1).min(b.len()));
    Some(format!("delete the line at byte {s}"))
}

/// Copies a line to the start of another: a face among the vertices, a
/// vertex among the faces, a header line into the body.
fn copy_line(b: &mut Vec<u8>, rng: &mut Rng) -> Option<String> {
    let ls = lines(b);
    let &(s, e) = ls.get(rng.below(ls.len()))?;
    let &(to, _) = ls.get(rng.below(ls.len()))?;
    let mut line = b[s..e].to_vec();
    line.push(b'\n');
    b.splice(to..to, line);
    Some(format!("copy the line at byte {s} to byte {to}"))
}

/// Repeats the corner list of a face k times: `f 1 2 3` becomes
/// `f 1 2 3 1 2 3 …`, and an ascii PLY `3 0 1 2` becomes `3k 0 1 2 0 1 2 …`.
/// Periodic faces of many corners are where canonical rotation can go
/// quadratic.
fn stretch_face(b: &mut Vec<u8>, rng: &mut Rng) -> Option<String> {
    let faces: Vec<(usize, usize)> = lines(b)
        .into_iter()
        .filter(|&(s, e)| b[s..e].starts_with(b"f ") || ply_list_line(&b[s..e]).is_some())
        .collect();
    let &(s, e) = faces.get(rng.below(faces.len()))?;
    let k = 1 + rng.count(8, 10_000, 4);
    let line = String::from_utf8_lossy(&b[s..e]).into_owned();
    let words: Vec<&str> = line.split_whitespace().collect();
    let (head, corners) = match ply_list_line(&b[s..e]) {
        Some(n) => ((n * k).to_string(), &words[1..]),
        None => ("f".to_string(), &words[1..]),
    };
    let body = corners.join(" ");
    let stretched = format!("{head}{}", format!(" {body}").repeat(k));
    b.splice(s..e, stretched.into_bytes());
    Some(format!("stretch the face at byte {s} {k} times"))
}

/// `n` when a line is `n i1 … in` with n ≥ 3 integers (an ascii PLY face).
fn ply_list_line(line: &[u8]) -> Option<usize> {
    let text = std::str::from_utf8(line).ok()?;
    let words: Vec<&str> = text.split_whitespace().collect();
    let n: usize = words.first()?.parse().ok()?;
    let all_ints = words.iter().all(|w| w.parse::<i64>().is_ok());
    (n >= 3 && words.len() == n + 1 && all_ints).then_some(n)
}

/// Lines that start with `prefix`, as byte ranges.
fn lines_starting(b: &[u8], prefix: &[u8]) -> Vec<(usize, usize)> {
    lines(b)
        .into_iter()
        .filter(|&(s, e)| b[s..e].starts_with(prefix))
        .collect()
}

/// Replaces `b[s..e]` by `with` and says so.
fn replace(b: &mut Vec<u8>, (s, e): (usize, usize), with: &[u8]) -> String {
    let was = String::from_utf8_lossy(&b[s..e]).into_owned();
    b.splice(s..e, with.iter().copied());
    format!("`{was}` -> `{}` at byte {s}", String::from_utf8_lossy(with))
}

const FORMATS: &[&[u8]] = &[
    b"format ascii 1.0",
    b"format binary_little_endian 1.0",
    b"format binary_big_endian 1.0",
];

/// Declares another encoding than the body has.
fn swap_format(b: &mut Vec<u8>, rng: &mut Rng) -> Option<String> {
    let ls = lines_starting(b, b"format ");
    let &(s, e) = ls.first()?;
    let end = if b[s..e].ends_with(b"\r") { e - 1 } else { e };
    let with = *rng.pick(FORMATS);
    Some(format!("format line {}", replace(b, (s, end), with)))
}

const TYPES: &[&str] = &[
    "char", "uchar", "short", "ushort", "int", "uint", "float", "double", "int8", "uint8", "int16",
    "uint16", "int32", "uint32", "float32", "float64",
];

/// Changes one type word of a PLY `property` line (the scalar, a list's
/// count or a list's item type).
fn edit_type(b: &mut Vec<u8>, rng: &mut Rng) -> Option<String> {
    let words: Vec<(usize, usize)> = lines_starting(b, b"property ")
        .into_iter()
        .flat_map(|(s, e)| words_in(b, s, e))
        .filter(|&(s, e)| TYPES.iter().any(|t| t.as_bytes() == &b[s..e]))
        .collect();
    let &span = words.get(rng.below(words.len()))?;
    let with = rng.pick(TYPES).as_bytes();
    Some(format!("property type {}", replace(b, span, with)))
}

fn words_in(b: &[u8], s: usize, e: usize) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut i = s;
    while i < e {
        while i < e && b[i].is_ascii_whitespace() {
            i += 1;
        }
        let start = i;
        while i < e && !b[i].is_ascii_whitespace() {
            i += 1;
        }
        if start < i {
            out.push((start, i));
        }
    }
    out
}

/// Integer tokens (digits with an optional leading `-`) inside `b[s..e]`.
fn integers_in(b: &[u8], s: usize, e: usize) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut i = s;
    while i < e {
        if b[i].is_ascii_digit() {
            let start = if i > s && b[i - 1] == b'-' { i - 1 } else { i };
            while i < e && b[i].is_ascii_digit() {
                i += 1;
            }
            out.push((start, i));
        } else {
            i += 1;
        }
    }
    out
}

/// Replaces a number: half the time one in a PLY `element` line or an OBJ
/// face (the counts and indices everything downstream trusts), otherwise any
/// number in the file.
fn edit_number(b: &mut Vec<u8>, rng: &mut Rng) -> Option<String> {
    let targeted: Vec<(usize, usize)> = [&b"element "[..], b"f "]
        .iter()
        .flat_map(|p| lines_starting(b, p))
        .flat_map(|(s, e)| integers_in(b, s, e))
        .collect();
    let numbers = if !targeted.is_empty() && rng.one_in(2) {
        targeted
    } else {
        integers_in(b, 0, b.len())
    };
    let &span = numbers.get(rng.below(numbers.len()))?;
    let old: i128 = std::str::from_utf8(&b[span.0..span.1])
        .ok()
        .and_then(|t| t.parse().ok())
        .unwrap_or(0);
    let with = new_number(old, rng);
    Some(format!("number {}", replace(b, span, with.as_bytes())))
}

/// Off-by-one and sign changes, another small index, type boundaries, and tokens that are not
/// integers at all. No mid-sized magnitudes (hundreds to tens of
/// thousands): in a .poly coordinate they ask the mesher for a legitimately
/// huge mesh, which is slow by right, not by bug.
fn new_number(old: i128, rng: &mut Rng) -> String {
    const FIXED: &[&str] = &[
        "0",
        "1",
        "-1",
        "2147483647",
        "2147483648",
        "-2147483648",
        "4294967295",
        "4294967296",
        "18446744073709551615",
        "99999999999999999999999",
        "1e300",
        "nan",
        "inf",
        "-0",
        "",
    ];
    match rng.below(8) {
        0 => old.saturating_add(1).to_string(),
        1 => old.saturating_sub(1).to_string(),
        2 => old.saturating_neg().to_string(),
        3 => old.saturating_mul(2).to_string(),
        // Another index of the same file, most likely: new topology
        // (pinches, duplicates, degenerate faces) that still reads.
        4 | 5 => rng.below(old.clamp(4, 64) as usize + 1).to_string(),
        _ => rng.pick(FIXED).to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_same_seed_gives_the_same_mutants() {
        let seed =
            b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1\n2\n3\n";
        let others: [&[u8]; 1] = [b"v 1 2 3\nf 1 2 3\n"];
        let run = |s| {
            let mut rng = Rng::for_mutant(s, 7);
            let m = mutate(seed, &others, &mut rng);
            (m.bytes, m.ops)
        };
        assert_eq!(run(1), run(1));
        assert_ne!(run(1), run(2));
    }

    #[test]
    fn a_number_edit_replaces_a_whole_token() {
        let mut b = b"element vertex 12\n".to_vec();
        let span = integers_in(&b, 0, b.len())[0];
        replace(&mut b, span, b"7");
        assert_eq!(b, b"element vertex 7\n");
    }
}
