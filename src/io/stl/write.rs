//! STL writers: binary and ASCII, from a shared-vertex triangle mesh.
//! Both are deterministic: the same mesh gives the same bytes.

use super::binary::{header_looks_ascii, HEADER, PREAMBLE, RECORD};
use super::Solid;

/// The binary header chimesh writes unless given another: `chimesh` and
/// spaces. It must not begin with `solid`, or readers that look only at the
/// first word would take the file for ASCII.
pub const BINARY_HEADER: [u8; HEADER] = {
    let mut h = [b' '; HEADER];
    let name = b"chimesh";
    let mut i = 0;
    while i < name.len() {
        h[i] = name[i];
        i += 1;
    }
    h
};

/// What the writers write: triangles over shared positions (polygons must
/// be triangulated by the caller) and what STL can carry beside them.
#[derive(Clone, Copy, Debug)]
pub struct StlMesh<'a> {
    /// Vertex positions.
    pub positions: &'a [[f32; 3]],
    /// Triangles as indices into `positions`.
    pub triangles: &'a [[u32; 3]],
    /// One per triangle; `None` computes them ([`facet_normal`]).
    pub normals: Option<&'a [[f32; 3]]>,
    /// Binary only: one per triangle; `None` writes zeros.
    pub attributes: Option<&'a [u16]>,
    /// ASCII only: consecutive blocks covering all triangles in order;
    /// empty writes one solid without a name.
    pub solids: &'a [Solid],
    /// Binary only; `None`, or one beginning with `solid`, writes
    /// [`BINARY_HEADER`].
    pub header: Option<&'a [u8; HEADER]>,
}

impl<'a> StlMesh<'a> {
    /// Just the geometry: normals computed, zero attributes, no names.
    pub fn new(positions: &'a [[f32; 3]], triangles: &'a [[u32; 3]]) -> Self {
        StlMesh {
            positions,
            triangles,
            normals: None,
            attributes: None,
            solids: &[],
            header: None,
        }
    }
}

/// Why a mesh cannot be written as STL.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum StlWriteError {
    /// A triangle names a vertex past the positions.
    #[error("triangle {triangle} names vertex {index}, but there are {vertices} vertices")]
    IndexOutOfRange {
        /// The triangle.
        triangle: usize,
        /// The index it names.
        index: u32,
        /// Vertices there are.
        vertices: usize,
    },
    /// Not one normal (or attribute) per triangle.
    #[error("{count} {what} for {triangles} triangles")]
    CountMismatch {
        /// What was given (`normals`, `attributes`).
        what: &'static str,
        /// How many.
        count: usize,
        /// Triangles there are.
        triangles: usize,
    },
    /// More triangles than binary STL's u32 count holds.
    #[error("{triangles} triangles: more than a binary STL count (u32) can hold")]
    TooManyFacets {
        /// Triangles given.
        triangles: usize,
    },
    /// Solids that do not cover the triangles in order.
    #[error(
        "solid {solid} covers facets {start}..{end}, but the solids before it end at {expected}"
    )]
    SolidsNotConsecutive {
        /// The solid.
        solid: usize,
        /// Its first facet.
        start: u32,
        /// One past its last facet.
        end: u32,
        /// Where the solids before it end.
        expected: u32,
    },
    /// A solid name with a line end in it.
    #[error("solid {solid}'s name holds a line end, which ends a name in ASCII STL")]
    NameWithLineEnd {
        /// The solid.
        solid: usize,
    },
}

/// The unit normal of triangle `abc` by the right-hand rule: the cross
/// product in f64, normalised, rounded to f32; zero for a degenerate or
/// non-finite triangle.
pub fn facet_normal(a: [f32; 3], b: [f32; 3], c: [f32; 3]) -> [f32; 3] {
    let sub = |p: [f32; 3], q: [f32; 3]| {
        [
            f64::from(p[0]) - f64::from(q[0]),
            f64::from(p[1]) - f64::from(q[1]),
            f64::from(p[2]) - f64::from(q[2]),
        ]
    };
    let (u, v) = (sub(b, a), sub(c, a));
    let n = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    if len > 0.0 && len.is_finite() {
        n.map(|x| (x / len) as f32)
    } else {
        [0.0; 3]
    }
}

/// Checks indices and the lengths of the optional columns.
fn check(mesh: &StlMesh) -> Result<(), StlWriteError> {
    let triangles = mesh.triangles.len();
    if u32::try_from(triangles).is_err() {
        return Err(StlWriteError::TooManyFacets { triangles });
    }
    let columns = [
        ("normals", mesh.normals.map(<[_]>::len)),
        ("attributes", mesh.attributes.map(<[_]>::len)),
    ];
    for (what, count) in columns {
        match count {
            Some(count) if count != triangles => {
                return Err(StlWriteError::CountMismatch {
                    what,
                    count,
                    triangles,
                })
            }
            _ => {}
        }
    }
    let vertices = mesh.positions.len();
    for (triangle, t) in mesh.triangles.iter().enumerate() {
        if let Some(&index) = t.iter().find(|&&i| i as usize >= vertices) {
            return Err(StlWriteError::IndexOutOfRange {
                triangle,
                index,
                vertices,
            });
        }
    }
    Ok(())
}

/// Facet `t`'s normal (given or computed) and corners; `check` has run.
#[inline(always)]
fn facet(mesh: &StlMesh, t: usize) -> ([f32; 3], [[f32; 3]; 3]) {
    let corners = mesh.triangles[t].map(|i| mesh.positions[i as usize]);
    let normal = match mesh.normals {
        Some(n) => n[t],
        None => facet_normal(corners[0], corners[1], corners[2]),
    };
    (normal, corners)
}

/// Binary STL bytes (little-endian, 50 bytes a facet).
///
/// # Errors
/// [`StlWriteError`] for an index out of range, a column of the wrong
/// length, or more than `u32::MAX` triangles.
pub fn write_binary(mesh: &StlMesh) -> Result<Vec<u8>, StlWriteError> {
    check(mesh)?;
    let n = mesh.triangles.len();
    let mut out = Vec::with_capacity(PREAMBLE + RECORD * n);
    let header = mesh
        .header
        .filter(|h| !header_looks_ascii(h))
        .unwrap_or(&BINARY_HEADER);
    out.extend_from_slice(header);
    out.extend_from_slice(&(n as u32).to_le_bytes());
    for t in 0..n {
        let (normal, corners) = facet(mesh, t);
        for v in std::iter::once(normal).chain(corners) {
            for x in v {
                out.extend_from_slice(&x.to_le_bytes());
            }
        }
        let attribute = mesh.attributes.map_or(0, |a| a[t]);
        out.extend_from_slice(&attribute.to_le_bytes());
    }
    Ok(out)
}

/// ASCII STL text: one `solid` block per [`StlMesh::solids`] entry,
/// coordinates in shortest round-trip form (so they read back bit-exactly).
///
/// # Errors
/// As [`write_binary`]; also solids that do not cover the triangles in
/// order, or a name holding a line end.
pub fn write_ascii(mesh: &StlMesh) -> Result<Vec<u8>, StlWriteError> {
    check(mesh)?;
    let n = mesh.triangles.len() as u32;
    let unnamed = [Solid {
        name: String::new(),
        facets: 0..n,
    }];
    let solids = if mesh.solids.is_empty() {
        &unnamed[..]
    } else {
        mesh.solids
    };
    check_solids(solids, n)?;
    // About 250 bytes a facet at typical lengths.
    let mut out = Vec::with_capacity(256 * n as usize + 64);
    let mut ryu = ryu::Buffer::new();
    let mut triple = |out: &mut Vec<u8>, v: [f32; 3]| {
        for x in v {
            out.push(b' ');
            out.extend_from_slice(ryu.format(x).as_bytes());
        }
        out.push(b'\n');
    };
    for solid in solids {
        named(&mut out, b"solid", &solid.name);
        for t in solid.facets.clone() {
            let (normal, corners) = facet(mesh, t as usize);
            out.extend_from_slice(b"  facet normal");
            triple(&mut out, normal);
            out.extend_from_slice(b"    outer loop\n");
            for c in corners {
                out.extend_from_slice(b"      vertex");
                triple(&mut out, c);
            }
            out.extend_from_slice(b"    endloop\n  endfacet\n");
        }
        named(&mut out, b"endsolid", &solid.name);
    }
    Ok(out)
}

/// `keyword name` (or just the keyword) and a line end. The name is
/// trimmed, as the reader trims it.
fn named(out: &mut Vec<u8>, keyword: &[u8], name: &str) {
    let name = name.trim_ascii();
    out.extend_from_slice(keyword);
    if !name.is_empty() {
        out.push(b' ');
        out.extend_from_slice(name.as_bytes());
    }
    out.push(b'\n');
}

/// Solids must cover `0..n` consecutively, with names a reader gets back.
fn check_solids(solids: &[Solid], n: u32) -> Result<(), StlWriteError> {
    let mut expected = 0;
    for (i, s) in solids.iter().enumerate() {
        if s.facets.start != expected || s.facets.end < s.facets.start {
            return Err(StlWriteError::SolidsNotConsecutive {
                solid: i,
                start: s.facets.start,
                end: s.facets.end,
                expected,
            });
        }
        if s.name.contains(['\n', '\r']) {
            return Err(StlWriteError::NameWithLineEnd { solid: i });
        }
        expected = s.facets.end;
    }
    if expected != n {
        return Err(StlWriteError::CountMismatch {
            what: "facets in the solids",
            count: expected as usize,
            triangles: n as usize,
        });
    }
    Ok(())
}
