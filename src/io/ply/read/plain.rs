//! The ascii body's quick path. Nearly every ascii PLY record is plain:
//! values separated by single spaces, ending at the line end. Such records
//! of an all-scalar element (vertices) or of a face element holding only
//! its vertex-index list are read here without the general path's
//! per-property dispatch. Anything else (tabs, double spaces, a bad value,
//! a short line) makes [`Body::plain_record`] consume nothing and return
//! false, and the general path reads the record, or reports what is wrong
//! with it in its usual words.
//!
//! The two commonest elements, `float x y z` vertices and faces of
//! single-digit counts with `int` or `uint` indices, are read a whole run
//! of LF-ended records at a time, with nothing decided per record; the run
//! stops at the first record it does not take (ending otherwise, a blank
//! line, a long count) and leaves that one to the per-record paths.

use super::{int_token, number_token, Body, Role, Sink};
use crate::io::attributes::{PropertyKind, Scalar};
use crate::io::number;
use crate::io::ply::header::ElementDecl;

/// Beyond this many scalars per record, the general path reads them.
const MAX_SCALARS: usize = 16;

/// What a plain record of an element holds, decided once per element.
pub(super) enum Shape {
    Scalars(Vec<Scalar>),
    FaceIndices { count: Scalar, item: Scalar },
}

impl Shape {
    pub(super) fn of(decl: &ElementDecl, roles: &[Role]) -> Option<Shape> {
        let kinds: Vec<PropertyKind> = decl.properties.iter().map(|p| p.kind).collect();
        match (kinds.as_slice(), roles) {
            ([PropertyKind::List { count, item }], [Role::FaceIndices]) => {
                Some(Shape::FaceIndices {
                    count: count.scalar,
                    item: item.scalar,
                })
            }
            _ => {
                let scalars = kinds.iter().map(|k| match k {
                    PropertyKind::Scalar(t) => Some(t.scalar),
                    PropertyKind::List { .. } => None,
                });
                let scalars: Option<Vec<Scalar>> = scalars.collect();
                scalars
                    .filter(|s| (1..=MAX_SCALARS).contains(&s.len()))
                    .map(Shape::Scalars)
            }
        }
    }
}

/// Whether `pos` is at the end of a record's line (LF, CRLF or the end).
fn line_ends(b: &[u8], pos: usize) -> bool {
    match b.get(pos) {
        None | Some(b'\n') => true,
        Some(b'\r') => matches!(b.get(pos + 1), None | Some(b'\n')),
        _ => false,
    }
}

/// Steps over the single space before a value.
fn separator(b: &[u8], pos: &mut usize) -> bool {
    let ok = b.get(*pos) == Some(&b' ');
    *pos += 1;
    ok
}

impl Body<'_> {
    /// Reads records from `i` (the cursor at its first value) while they
    /// are plain, up to `records`; returns how many it read (0 having
    /// consumed nothing).
    pub(super) fn plain_records(
        &mut self,
        shape: &Shape,
        sinks: &mut [Sink],
        i: usize,
        records: usize,
    ) -> usize {
        let run = match (shape, &*sinks) {
            (Shape::Scalars(types), [Sink::Position(x), Sink::Position(y), Sink::Position(z)])
                if types.iter().all(|t| t.is_float()) =>
            {
                self.position_run(types, [*x, *y, *z], i, records)
            }
            (
                Shape::FaceIndices {
                    item: Scalar::I32 | Scalar::U32,
                    ..
                },
                _,
            ) => self.face_run(i, records),
            _ => 0,
        };
        if run > 0 {
            run
        } else {
            usize::from(self.plain_record(shape, sinks, i))
        }
    }

    /// Records `i..records` of three floats that are the x, y, z of the
    /// positions, as long as they are plain and end in LF (left under the
    /// cursor, as after [`Body::plain_record`]).
    fn position_run(
        &mut self,
        types: &[Scalar],
        axes: [usize; 3],
        mut i: usize,
        records: usize,
    ) -> usize {
        let b = self.bytes;
        let start = i;
        let records = records.min(self.positions.len());
        'records: while i < records {
            let mut pos = self.pos + usize::from(i > start);
            let mut v = [0.0; 3];
            for (k, (x, &s)) in v.iter_mut().zip(types).enumerate() {
                let Some((value, n)) = number_token(&b[pos..], s) else {
                    break 'records;
                };
                *x = value;
                pos += n;
                let after = if k < 2 { b' ' } else { b'\n' };
                if b.get(pos) != Some(&after) {
                    break 'records;
                }
                // The LF stays for the next record (or for whatever follows).
                pos += usize::from(k < 2);
            }
            for (a, x) in axes.into_iter().zip(v) {
                self.positions[i][a] = x;
            }
            self.step_to(pos, i > start);
            i += 1;
        }
        i - start
    }

    /// Moves the cursor to the LF ending the record just read: where
    /// [`Body::plain_record`] leaves it, so that whatever follows the run
    /// (the next element's size check above all) sees the same cursor.
    /// `over_lf`: the record followed an earlier one's LF, which the run
    /// stepped over and now counts.
    fn step_to(&mut self, lf: usize, over_lf: bool) {
        self.pos = lf;
        self.line += usize::from(over_lf);
    }

    /// Records `i..records` of a face element holding only its index list
    /// (of `int` or `uint`), as long as each is a single-digit count and
    /// that many indices of at most nine digits, single-space separated
    /// and ending in LF: every such index fits either type.
    fn face_run(&mut self, i: usize, records: usize) -> usize {
        let b = self.bytes;
        let mut read = 0;
        'records: while i + read < records {
            let start = self.pos + usize::from(read > 0);
            let Some(n) = b.get(start).map(|c| c.wrapping_sub(b'0')) else {
                break;
            };
            if n > 9 {
                break;
            }
            let before = self.indices.len();
            let mut pos = start + 1;
            for _ in 0..n {
                let index = (b.get(pos) == Some(&b' '))
                    .then(|| number::short_uint(b, pos + 1))
                    .flatten();
                match index {
                    Some((v, end)) => {
                        self.indices.push(v);
                        pos = end;
                    }
                    None => {
                        self.indices.truncate(before);
                        break 'records;
                    }
                }
            }
            if b.get(pos) != Some(&b'\n') {
                self.indices.truncate(before);
                break;
            }
            self.offsets.push(self.indices.len() as u32);
            self.step_to(pos, read > 0);
            read += 1;
        }
        read
    }

    /// Reads record `i` (the cursor at its first value) if it is plain;
    /// returns false, having consumed and stored nothing, otherwise.
    pub(super) fn plain_record(&mut self, shape: &Shape, sinks: &mut [Sink], i: usize) -> bool {
        let b = self.bytes;
        let mut pos = self.pos;
        match shape {
            Shape::Scalars(types) => {
                let mut values = [0.0; MAX_SCALARS];
                for (k, &s) in types.iter().enumerate() {
                    if k > 0 && !separator(b, &mut pos) {
                        return false;
                    }
                    let Some((x, n)) = number_token(&b[pos..], s) else {
                        return false;
                    };
                    values[k] = x;
                    pos += n;
                }
                if !line_ends(b, pos) {
                    return false;
                }
                for (sink, &x) in sinks.iter_mut().zip(&values) {
                    match sink {
                        Sink::Position(a) => self.positions[i][*a] = x,
                        Sink::Scalar(col) => col.push_f64(x),
                        _ => unreachable!("scalar shapes have scalar sinks"),
                    }
                }
            }
            Shape::FaceIndices { count, item } => {
                let n = int_token(&b[pos..], *count).and_then(|(n, len)| {
                    pos += len;
                    usize::try_from(n).ok()
                });
                let Some(n) = n else {
                    return false;
                };
                let before = self.indices.len();
                for _ in 0..n {
                    let v = separator(b, &mut pos)
                        .then(|| int_token(&b[pos..], *item))
                        .flatten();
                    let Some((v, len)) = v else {
                        self.indices.truncate(before);
                        return false;
                    };
                    self.indices.push(v as u32);
                    pos += len;
                }
                if !line_ends(b, pos) {
                    self.indices.truncate(before);
                    return false;
                }
                self.offsets.push(self.indices.len() as u32);
            }
        }
        self.pos = pos;
        true
    }
}

#[cfg(test)]
mod tests {
    use crate::io::ply::read_ply;

    const HEADER: &str = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n\
                          property float y\nproperty float z\nproperty uchar q\n\
                          element face 2\nproperty list uchar int vertex_indices\nend_header\n";

    #[test]
    fn plain_and_irregular_records_read_the_same() {
        let plain = format!("{HEADER}1 2.5 -3 7\n0 0 1e3 0\n4 5 6 255\n3 0 1 2\n4 2 1 0 1\n");
        // Tabs, double spaces, CRLF, a leading `+` and trailing blanks:
        // each record here goes through the general path instead.
        let irregular =
            format!("{HEADER}1\t2.5 -3 7\r\n0  0 1e3 0\n4 5 6 +255 \n3 0 1 2\r\n4 2 1  0 1\n");
        let a = read_ply(plain.as_bytes(), "a.ply").unwrap();
        let b = read_ply(irregular.as_bytes(), "b.ply").unwrap();
        assert_eq!(a.positions, b.positions);
        assert_eq!(a.faces, b.faces);
        assert_eq!(a.attributes, b.attributes);
        assert_eq!(a.faces.face(1), [2, 1, 0, 1]);
    }

    #[test]
    fn a_bad_value_is_reported_by_the_general_path() {
        let text = format!("{HEADER}1 2 3 7\n0 0 x 0\n4 5 6 1\n3 0 1 2\n3 2 1 0\n");
        let e = read_ply(text.as_bytes(), "t.ply").unwrap_err().to_string();
        assert_eq!(
            e,
            "t.ply: line 12: expected a number (float) for property `z` of vertex 1 (of 3), \
             found `x 0`"
        );
        let text = format!("{HEADER}1 2 3 7\n0 0 0 0\n4 5 6 1\n3 0 1\n3 2 1 0\n");
        let e = read_ply(text.as_bytes(), "t.ply").unwrap_err().to_string();
        assert!(
            e.starts_with("t.ply: line 14: expected an integer (int)"),
            "{e}"
        );
    }
}
