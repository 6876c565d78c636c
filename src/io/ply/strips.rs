//! PLY `tristrips`: the element MeshLab, the Stanford repository and
//! Cyberware scans store faces in (`element tristrips 1`, `property list
//! int int vertex_indices`, `-1` restarting a strip). The reader decodes the
//! strips into triangles appended to the face list after the `face`
//! element's faces, in a separate pass that runs only when the element
//! exists, so the binary fast paths stay as they are.

use crate::io::attributes::{Column, Element, Property, PropertyData, PropertyKind, Scalar};

/// The element name and list property that hold triangle strips.
pub(crate) const ELEMENT: &str = "tristrips";
const INDICES: &str = "vertex_indices";

/// A `tristrips` element the reader turned into triangles of
/// `Document::faces`. The element itself leaves the table (writers write
/// its triangles as faces); what else it held stays here, to be named.
#[derive(Clone, Debug, PartialEq)]
pub struct Strips {
    /// Strips (runs between restarts) with at least one vertex.
    pub strips: usize,
    /// Triangles appended to the face list, starting at face `first_face`.
    pub triangles: usize,
    /// The first face decoded from the strips (they follow the `face` element's faces).
    pub first_face: usize,
    /// Triangles with a repeated vertex, skipped (they still count for the
    /// alternation of the winding).
    pub degenerate: usize,
    /// The element without its `vertex_indices`: per-strip properties a
    /// triangle cannot carry.
    pub rest: Element,
    /// Properties of the `face` element that got a zero (or an empty list)
    /// for each strip triangle, so that every face has a value.
    pub padded: Vec<String>,
}

impl Strips {
    /// `element tristrips (1 strip, 1234 triangles)`, for conversion reports.
    pub fn describe(&self) -> String {
        let plural =
            |n: usize, one: &str, many: &str| format!("{n} {}", if n == 1 { one } else { many });
        let mut parts = vec![
            plural(self.strips, "strip", "strips"),
            plural(self.triangles, "triangle", "triangles"),
        ];
        if self.degenerate > 0 {
            parts.push(format!("{} degenerate skipped", self.degenerate));
        }
        format!("element {ELEMENT} ({})", parts.join(", "))
    }
}

/// Whether `p` is the strip list: integer items named `vertex_indices`.
fn is_strip_list(p: &Property) -> bool {
    p.name == INDICES
        && matches!(p.kind, PropertyKind::List { item, .. } if !item.scalar.is_float())
}

/// The value that restarts a strip: -1, or the largest value of an
/// unsigned item type (-1 as written by a tool that declared `uint`).
fn is_restart(values: &Column, i: usize) -> bool {
    let x = values.get_f64(i);
    x == -1.0 || (x == u32::MAX as f64 && values.scalar() == Scalar::U32)
}

/// One triangle of a strip: its corners and the list position of the first
/// vertex of its window (for error places).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct StripTriangle {
    pub corners: [u32; 3],
    pub position: usize,
}

/// What decoding one list gave.
#[derive(Default)]
struct Tally {
    strips: usize,
    degenerate: usize,
}

/// The non-degenerate triangles of the strip list `values[range]`:
/// triangle k of a strip (k from the strip's start after each restart) is
/// (v_k, v_k+1, v_k+2) for even k and (v_k+1, v_k, v_k+2) for odd k, so that
/// neighbours share their edge with opposite directions (a consistently
/// oriented surface). Indices are cast as face indices are (-2 becomes a
/// value past any vertex, for `check` to report).
fn decode_list(
    values: &Column,
    range: std::ops::Range<usize>,
    tally: &mut Tally,
    mut emit: impl FnMut(StripTriangle),
) {
    let index = |i: usize| values.get_f64(i) as i64 as u32;
    let mut start = range.start;
    while start < range.end {
        let end = (start..range.end)
            .find(|&i| is_restart(values, i))
            .unwrap_or(range.end);
        tally.strips += usize::from(end > start);
        for k in 0..(end - start).saturating_sub(2) {
            let at = start + k;
            let (a, b, c) = (index(at), index(at + 1), index(at + 2));
            if a == b || b == c || a == c {
                tally.degenerate += 1;
                continue;
            }
            let corners = if k % 2 == 0 { [a, b, c] } else { [b, a, c] };
            emit(StripTriangle {
                corners,
                position: at - range.start,
            });
        }
        start = end + 1;
    }
}

/// Every triangle of the element's strip list, with the record it is in.
pub(crate) fn each_triangle(
    element: &Element,
    mut emit: impl FnMut(usize, StripTriangle),
) -> Option<()> {
    let p = element.properties.iter().find(|p| is_strip_list(p))?;
    let PropertyData::List { offsets, values } = &p.data else {
        return None;
    };
    let mut tally = Tally::default();
    for (record, w) in offsets.windows(2).enumerate() {
        decode_list(values, w[0] as usize..w[1] as usize, &mut tally, |t| {
            emit(record, t)
        });
    }
    Some(())
}

/// Takes the first `tristrips` element with a strip list out of
/// `elements`, appends its triangles to the face list (`offsets`,
/// `indices`), and pads the other properties of the face element at
/// `face` (if any) so every face has a value.
pub(crate) fn decode(
    elements: &mut Vec<Element>,
    face: Option<usize>,
    offsets: &mut Vec<u32>,
    indices: &mut Vec<u32>,
) -> Option<Strips> {
    let k = elements
        .iter()
        .position(|e| e.name == ELEMENT && e.properties.iter().any(is_strip_list))?;
    let first_face = offsets.len() - 1;
    let mut tally = Tally::default();
    let mut rest = elements.remove(k);
    let at = rest.properties.iter().position(is_strip_list)?;
    let list = rest.properties.remove(at);
    if let PropertyData::List { offsets: o, values } = &list.data {
        for w in o.windows(2) {
            decode_list(values, w[0] as usize..w[1] as usize, &mut tally, |t| {
                indices.extend_from_slice(&t.corners);
                offsets.push(indices.len() as u32);
            });
        }
    }
    let triangles = offsets.len() - 1 - first_face;
    let face = face.map(|f| if f > k { f - 1 } else { f });
    let padded = face.map_or_else(Vec::new, |f| pad(&mut elements[f], triangles));
    Some(Strips {
        strips: tally.strips,
        triangles,
        first_face,
        degenerate: tally.degenerate,
        rest,
        padded,
    })
}

/// Gives each face property besides the indices `n` more values: 0 for a
/// scalar, an empty list for a list. Returns the properties padded.
fn pad(face: &mut Element, n: usize) -> Vec<String> {
    let mut names = Vec::new();
    for p in &mut face.properties {
        match &mut p.data {
            PropertyData::Scalar(c) => (0..n).for_each(|_| c.push_f64(0.0)),
            PropertyData::List { offsets, .. } => {
                let last = offsets.last().copied().unwrap_or(0);
                offsets.extend(std::iter::repeat_n(last, n));
            }
            // The PLY reader makes no per-corner pools.
            PropertyData::Position(_) | PropertyData::FaceIndices | PropertyData::Corner(_) => {
                continue
            }
        }
        names.push(p.name.clone());
    }
    names
}

#[cfg(test)]
mod tests {
    use super::*;

    fn triangles(list: &[i32]) -> (Vec<[u32; 3]>, Tally) {
        let values = Column::I32(list.to_vec());
        let mut tally = Tally::default();
        let mut out = Vec::new();
        decode_list(&values, 0..list.len(), &mut tally, |t| out.push(t.corners));
        (out, tally)
    }

    #[test]
    fn windings_alternate_and_restarts_reset_the_parity() {
        let (t, tally) = triangles(&[0, 1, 2, 3, 4, -1, 5, 6, 7, 8]);
        assert_eq!(t, [[0, 1, 2], [2, 1, 3], [2, 3, 4], [5, 6, 7], [7, 6, 8]]);
        assert_eq!((tally.strips, tally.degenerate), (2, 0));
    }

    #[test]
    fn degenerate_triangles_are_skipped_but_keep_the_parity() {
        // 0 1 2 | 1 2 2 (skip, odd) | 2 2 3 (skip, even) | 2 3 4 (odd)
        let (t, tally) = triangles(&[0, 1, 2, 2, 3, 4]);
        assert_eq!(t, [[0, 1, 2], [3, 2, 4]]);
        assert_eq!(tally.degenerate, 2);
    }

    #[test]
    fn short_empty_and_trailing_restarts_give_nothing() {
        assert_eq!(triangles(&[]).0, Vec::<[u32; 3]>::new());
        let (t, tally) = triangles(&[-1, 0, 1, -1, -1, 0, 1, 2, -1]);
        assert_eq!(t, [[0, 1, 2]]);
        assert_eq!(tally.strips, 2);
    }

    #[test]
    fn unsigned_lists_restart_at_their_largest_value() {
        let values = Column::U32(vec![0, 1, 2, u32::MAX, 3, 4, 5]);
        let mut out = Vec::new();
        decode_list(&values, 0..7, &mut Tally::default(), |t| {
            out.push(t.corners)
        });
        assert_eq!(out, [[0, 1, 2], [3, 4, 5]]);
    }
}
