//! Geomview's binary OFF (`OFF BINARY`): after the keyword's line, 32-bit
//! big-endian integers and floats — `[dimension]` for nOFF, the vertex,
//! face and edge counts, each vertex's floats in the text order (a colour
//! is always RGBA), and per face its degree, its indices, a colour count
//! and that many floats.
//!
//! OpenMesh writes the layout little-endian, and its faces without the
//! colour count (degree and indices only). A file whose big-endian
//! counts cannot be (negative, or more than its bytes hold) while its
//! little-endian ones fit is read little-endian, with a warning
//! ([`WarningKind::LittleEndianOff`]; `--strict` refuses it with the
//! big-endian reading's error).

use glam::DVec3;

use super::read::{value_order, Colors, Faces, Layout, Part, Vertices};
use crate::io::error::{IoError, Location};
use crate::io::warning::Quirks;
use crate::io::WarningKind;
use crate::FaceList;

/// Big-endian words from `bytes`, which start at byte `base` of the file
/// (little-endian ones when `little`: each word is then handed out reversed,
/// so every reader below decodes big-endian).
struct Words<'a> {
    bytes: &'a [u8],
    at: usize,
    base: usize,
    file: &'a str,
    little: bool,
}

impl Words<'_> {
    fn word(&mut self, what: &str) -> Result<[u8; 4], IoError> {
        let Some(w) = self.bytes.get(self.at..self.at + 4) else {
            return Err(IoError::Syntax {
                file: self.file.to_string(),
                at: self.place(),
                expected: format!("{what} (4 bytes of binary OFF)"),
                found: "the end of the file".into(),
            });
        };
        self.at += 4;
        Ok(match self.little {
            false => [w[0], w[1], w[2], w[3]],
            true => [w[3], w[2], w[1], w[0]],
        })
    }

    fn count(&mut self, what: &str) -> Result<usize, IoError> {
        let at = self.place();
        let n = i32::from_be_bytes(self.word(what)?);
        usize::try_from(n).map_err(|_| IoError::Invalid {
            file: self.file.to_string(),
            at: Some(at),
            message: format!("{what} is negative ({n})"),
        })
    }

    fn float(&mut self, what: &str) -> Result<f64, IoError> {
        Ok(f64::from(f32::from_be_bytes(self.word(what)?)))
    }

    fn place(&self) -> Location {
        Location::Byte(self.base + self.at)
    }

    fn left(&self) -> usize {
        self.bytes.len().saturating_sub(self.at)
    }

    /// Refuses `count` records of at least `min_bytes` that the rest of the
    /// file cannot hold, before anything is allocated.
    fn fits(&self, element: &str, count: usize, min_bytes: usize) -> Result<(), IoError> {
        if (count as u64).saturating_mul(min_bytes as u64) > self.left() as u64 {
            return Err(IoError::TooManyElements {
                file: self.file.to_string(),
                at: self.base + self.at,
                element: element.to_string(),
                count: count as u64,
                min_bytes,
                available: self.left(),
            });
        }
        Ok(())
    }
}

/// The vertices and faces of the binary part of an OFF file.
pub(super) fn read(
    bytes: &[u8],
    base: usize,
    layout: Layout,
    quirks: &mut Quirks,
    file: &str,
) -> Result<(Vertices, Faces), IoError> {
    let words = |little| Words {
        bytes,
        at: 0,
        base,
        file,
        little,
    };
    let mut w = words(false);
    let (nv, nf) = match counts(&mut w, layout) {
        Ok(c) => c,
        Err(big) => {
            w = words(true);
            let Ok(c) = counts(&mut w, layout) else {
                return Err(big);
            };
            let at = Some(Location::Byte(base));
            quirks.note(WarningKind::LittleEndianOff, at, None, || big)?;
            c
        }
    };
    let colours = if layout.header.colors { 4 } else { 0 };
    let vertices = vertices(&mut w, nv, layout, colours)?;
    let faces = faces(&mut w, nf, quirks)?;
    if w.left() > 0 {
        let at = Some(w.place());
        let n = w.left();
        quirks.note_many(WarningKind::TrailingBytes, at, n, None, || {
            IoError::Syntax {
                file: file.to_string(),
                at: Location::Byte(base + w.at),
                expected: "the end of the file after the last face".into(),
                found: format!("{n} more bytes"),
            }
        })?;
    }
    Ok((vertices, faces))
}

/// The dimension (nOFF) and the counts, refused when the bytes cannot hold
/// them; `w` is left at the first vertex.
fn counts(w: &mut Words, layout: Layout) -> Result<(usize, usize), IoError> {
    if layout.header.dimension {
        let at = w.place();
        let dim = w.count("the dimension of nOFF")?;
        if dim != 3 {
            return Err(IoError::Invalid {
                file: w.file.to_string(),
                at: Some(at),
                message: format!(
                    "nOFF of dimension {dim}: chimesh holds three-dimensional positions"
                ),
            });
        }
    }
    let nv = w.count("the vertex count")?;
    let nf = w.count("the face count")?;
    w.count("the edge count")?;
    let colours = if layout.header.colors { 4 } else { 0 };
    let vertex_bytes = 4 * (layout.plain_values() + colours);
    w.fits("vertex", nv, vertex_bytes)?;
    // A face holds at least its degree and its colour count (OpenMesh's
    // little-endian ones a degree and an index), after the vertices.
    let faces_at = w.at + vertex_bytes * nv;
    let after = Words { at: faces_at, ..*w };
    after.fits("face", nf, 8)?;
    Ok((nv, nf))
}

fn vertices(w: &mut Words, n: usize, layout: Layout, colours: usize) -> Result<Vertices, IoError> {
    let h = layout.header;
    let mut v = Vertices {
        positions: Vec::with_capacity(n),
        ..Vertices::default()
    };
    v.colors.channels = colours;
    for i in 0..n {
        let what = format!("vertex {i} of {n}");
        let mut p = [0.0; 3];
        for c in &mut p {
            let at = w.place();
            *c = w.float(&what)?;
            if !c.is_finite() {
                return Err(IoError::Invalid {
                    file: w.file.to_string(),
                    at: Some(at),
                    message: format!("vertex {i} has a coordinate that is not finite ({c})"),
                });
            }
        }
        v.positions.push(DVec3::from_array(p));
        if h.homogeneous {
            v.w.push(w.float(&what)?);
        }
        for part in value_order(h) {
            match part {
                Part::Normal if h.normals => {
                    for axis in &mut v.normals {
                        axis.push(w.float(&what)?);
                    }
                }
                Part::Normal => {}
                Part::Color => {
                    for _ in 0..colours {
                        let x = w.float(&what)?;
                        v.colors.push(b"0.0", x, 0);
                    }
                }
            }
        }
        if h.texcoords {
            for axis in &mut v.texcoords {
                axis.push(w.float(&what)?);
            }
        }
    }
    Ok(v)
}

fn faces(w: &mut Words, n: usize, quirks: &mut Quirks) -> Result<Faces, IoError> {
    let mut faces = Faces {
        list: FaceList::default(),
        colors: Colors::default(),
        first_line: 0,
    };
    let mut corners = Vec::new();
    for i in 0..n {
        let what = format!("face {i} of {n}");
        let start = w.place();
        let degree = w.count(&what)?;
        w.fits("face corner", degree, 4)?;
        corners.clear();
        for _ in 0..degree {
            let at = w.place();
            let index = i32::from_be_bytes(w.word(&what)?);
            let index = u32::try_from(index).map_err(|_| IoError::Invalid {
                file: w.file.to_string(),
                at: Some(at),
                message: format!("face {i} has a negative vertex index ({index})"),
            })?;
            corners.push(index);
        }
        // OpenMesh's little-endian faces end at their indices.
        let given = if w.little { 0 } else { w.count(&what)? };
        w.fits("face colour value", given, 4)?;
        let values: Vec<f64> = (0..given)
            .map(|_| w.float(&what))
            .collect::<Result<_, _>>()?;
        let channels = face_channels(w, i, given, start, quirks)?;
        if i == 0 {
            faces.colors.channels = channels;
        } else if channels != faces.colors.channels {
            return Err(IoError::Invalid {
                file: w.file.to_string(),
                at: Some(start),
                message: format!(
                    "face {i} has {channels} colour values, face 0 has {} (every face has a colour or none does)",
                    faces.colors.channels
                ),
            });
        }
        if degree < 3 {
            quirks.note(WarningKind::ShortFace, Some(start), None, || {
                IoError::Invalid {
                    file: w.file.to_string(),
                    at: Some(start),
                    message: format!("face {i} has {degree} vertices, fewer than three"),
                }
            })?;
            continue;
        }
        values
            .iter()
            .take(channels)
            .for_each(|&x| faces.colors.push(b"0.0", x, 0));
        faces.list.push(&corners);
    }
    Ok(faces)
}

/// The colour channels a face's `given` values make: 0, 3 or 4; one value
/// is a colormap index (read past, warned).
fn face_channels(
    w: &Words,
    i: usize,
    given: usize,
    start: Location,
    quirks: &mut Quirks,
) -> Result<usize, IoError> {
    match given {
        0 | 3 | 4 => Ok(given),
        1 => {
            quirks.note(WarningKind::ColormapIndex, Some(start), None, || {
                IoError::Invalid {
                    file: w.file.to_string(),
                    at: Some(start),
                    message: format!("face {i} gives a colormap index, not a colour"),
                }
            })?;
            Ok(0)
        }
        n => Err(IoError::Invalid {
            file: w.file.to_string(),
            at: Some(start),
            message: format!("face {i} has {n} colour values (expected 0, 3 or 4)"),
        }),
    }
}
