//! Reading a background size field (`--size BG`): Triangle's `.node`/`.ele`
//! pair whose first vertex attribute is the target edge length (either
//! file named; the other is found beside it), or any triangle mesh chimesh
//! reads in the plane z = 0 with the size per vertex: the PLY vertex
//! property `size`, or the fourth number of OBJ's `v x y z w` (OBJ has no
//! named vertex properties).

use std::path::{Path, PathBuf};

use glam::DVec2;

use super::sizing::Background;

/// Why a background field file could not be read.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum BackgroundReadError {
    /// The file cannot be read.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's error.
        source: std::io::Error,
    },
    /// A malformed line.
    #[error("{}:{line}: {message}", path.display())]
    Syntax {
        /// The file.
        path: PathBuf,
        /// The line, from 1.
        line: usize,
        /// What was expected.
        message: String,
    },
    /// A background field that does not hold together.
    #[error("{}: {source}", path.display())]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        source: super::sizing::BackgroundError,
    },
    /// A background mesh file that chimesh cannot read.
    #[error("{}: {source}", path.display())]
    Mesh {
        /// The file.
        path: PathBuf,
        /// The reader's error.
        source: crate::io::IoError,
    },
    /// A background mesh without a size per vertex.
    #[error("{}: no size per vertex: a background mesh gives the target edge length as the vertex property `size` (PLY) or as w in `v x y z w` (OBJ)", path.display())]
    NoSize {
        /// The file.
        path: PathBuf,
    },
    /// A background mesh face that is not a triangle.
    #[error("{}: {}face {face} has {corners} corners: a background mesh is made of triangles", path.display(), at.map(|a| format!("{a}: ")).unwrap_or_default())]
    NotTriangle {
        /// The file.
        path: PathBuf,
        /// Where the face starts in the file, when it can be found again.
        at: Option<crate::io::Location>,
        /// The face, from 0.
        face: usize,
        /// Its number of corners.
        corners: usize,
    },
    /// A background mesh vertex off the plane z = 0.
    #[error("{}: vertex {vertex} is at z = {z}: a background mesh lies in the plane z = 0", path.display())]
    NotPlanar {
        /// The file.
        path: PathBuf,
        /// The vertex, from 0.
        vertex: usize,
        /// Its z coordinate.
        z: f64,
    },
}

/// The non-blank, non-comment lines of a file with their line numbers,
/// split into words.
struct Rows {
    path: PathBuf,
    rows: Vec<(usize, Vec<String>)>,
    at: usize,
}

impl Rows {
    fn read(path: &Path) -> Result<Rows, BackgroundReadError> {
        let text = std::fs::read_to_string(path).map_err(|source| BackgroundReadError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let rows = text
            .lines()
            .enumerate()
            .filter_map(|(i, l)| {
                let l = l.split('#').next().unwrap_or("");
                let words: Vec<String> = l.split_whitespace().map(str::to_string).collect();
                (!words.is_empty()).then_some((i + 1, words))
            })
            .collect();
        Ok(Rows {
            path: path.to_path_buf(),
            rows,
            at: 0,
        })
    }

    fn error(&self, line: usize, message: String) -> BackgroundReadError {
        BackgroundReadError::Syntax {
            path: self.path.clone(),
            line,
            message,
        }
    }

    /// The next row, with at least `n` words (`what` names them for the error).
    fn next(&mut self, n: usize, what: &str) -> Result<(usize, Vec<String>), BackgroundReadError> {
        let last = self.rows.last().map_or(1, |r| r.0);
        let Some(row) = self.rows.get(self.at).cloned() else {
            return Err(self.error(last, format!("the file ends where {what} was expected")));
        };
        self.at += 1;
        if row.1.len() < n {
            return Err(self.error(
                row.0,
                format!("expected {what} ({n} numbers), found {} words", row.1.len()),
            ));
        }
        Ok(row)
    }

    fn number<T: std::str::FromStr>(
        &self,
        line: usize,
        word: &str,
        what: &str,
    ) -> Result<T, BackgroundReadError> {
        word.parse()
            .map_err(|_| self.error(line, format!("expected {what}, found `{word}`")))
    }
}

/// Reads a background field: the pair `BG.node` + `BG.ele` named by
/// either file, or any other file as a triangle mesh in the plane z = 0
/// (any format chimesh reads) whose vertices carry the size: the PLY
/// vertex property `size`, or OBJ's `v x y z size`.
pub fn read_background(path: &Path) -> Result<Background, BackgroundReadError> {
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
    if !ext.eq_ignore_ascii_case("node") && !ext.eq_ignore_ascii_case("ele") {
        return read_mesh_background(path);
    }
    let (node, ele) = (path.with_extension("node"), path.with_extension("ele"));
    let (points, sizes, base) = read_node(&node)?;
    let triangles = read_ele(&ele, base, points.len())?;
    let bg = Background {
        points,
        sizes,
        triangles,
    };
    bg.check()
        .map_err(|source| BackgroundReadError::Invalid { path: ele, source })?;
    Ok(bg)
}

/// Reads a triangle mesh in the plane z = 0 (any format chimesh reads)
/// whose vertices carry the target edge length: the vertex property
/// `size`, or OBJ's `w`.
pub fn read_mesh_background(path: &Path) -> Result<Background, BackgroundReadError> {
    let doc = crate::io::read(path).map_err(|source| BackgroundReadError::Mesh {
        path: path.to_path_buf(),
        source,
    })?;
    let sizes = vertex_sizes(&doc).ok_or_else(|| BackgroundReadError::NoSize {
        path: path.to_path_buf(),
    })?;
    if let Some((vertex, p)) = doc.positions.iter().enumerate().find(|(_, p)| p.z != 0.0) {
        return Err(BackgroundReadError::NotPlanar {
            path: path.to_path_buf(),
            vertex,
            z: p.z,
        });
    }
    let mut triangles = Vec::with_capacity(doc.faces.len());
    for (face, corners) in doc.faces.iter().enumerate() {
        let &[a, b, c] = corners else {
            // Read again only on this error path, to say where the face is.
            let at = std::fs::read(path)
                .ok()
                .and_then(|bytes| crate::io::locate_face(&bytes, face));
            return Err(BackgroundReadError::NotTriangle {
                path: path.to_path_buf(),
                at,
                face,
                corners: corners.len(),
            });
        };
        triangles.push([a, b, c]);
    }
    let bg = Background {
        points: doc.positions.iter().map(|p| p.truncate()).collect(),
        sizes,
        triangles,
    };
    bg.check().map_err(|source| BackgroundReadError::Invalid {
        path: path.to_path_buf(),
        source,
    })?;
    Ok(bg)
}

/// The size of each vertex: the scalar property `size` of the element
/// holding the positions, else its `w` (OBJ's `v x y z w`, 4OFF's fourth
/// coordinate; the readers store both as the vertex property `w`).
fn vertex_sizes(doc: &crate::io::Document) -> Option<Vec<f64>> {
    let vertex = doc.attributes.vertex()?;
    let col = vertex.scalar("size").or_else(|| vertex.scalar("w"))?;
    Some((0..col.len()).map(|i| col.get_f64(i)).collect())
}

/// Points, their first attribute (the size) and the first vertex number.
fn read_node(path: &Path) -> Result<(Vec<DVec2>, Vec<f64>, usize), BackgroundReadError> {
    let mut rows = Rows::read(path)?;
    let (line, head) = rows.next(1, "the header `vertices 2 attributes markers`")?;
    let n: usize = rows.number(line, &head[0], "a vertex count")?;
    let attrs: usize = match head.get(2) {
        Some(w) => rows.number(line, w, "an attribute count")?,
        None => 0,
    };
    if attrs == 0 {
        return Err(rows.error(
            line,
            "no vertex attributes: the first attribute must be the target edge length".into(),
        ));
    }
    let mut points = Vec::with_capacity(n.min(rows.rows.len()));
    let mut sizes = Vec::with_capacity(n.min(rows.rows.len()));
    let mut base = 0;
    for i in 0..n {
        let (line, w) = rows.next(4, "a vertex `number x y size`")?;
        let id: usize = rows.number(line, &w[0], "a vertex number")?;
        if i == 0 {
            base = id;
        }
        if id != base + i {
            return Err(rows.error(line, format!("expected vertex {}, found {id}", base + i)));
        }
        let x: f64 = rows.number(line, &w[1], "an x coordinate")?;
        let y: f64 = rows.number(line, &w[2], "a y coordinate")?;
        let s: f64 = rows.number(line, &w[3], "a size")?;
        if !(x.is_finite() && y.is_finite()) {
            return Err(rows.error(line, "coordinates must be finite".into()));
        }
        points.push(DVec2::new(x, y));
        sizes.push(s);
    }
    Ok((points, sizes, base))
}

fn read_ele(
    path: &Path,
    base: usize,
    n_points: usize,
) -> Result<Vec<[u32; 3]>, BackgroundReadError> {
    let mut rows = Rows::read(path)?;
    let (line, head) = rows.next(1, "the header `triangles corners attributes`")?;
    let n: usize = rows.number(line, &head[0], "a triangle count")?;
    let mut out = Vec::with_capacity(n.min(rows.rows.len()));
    for _ in 0..n {
        let (line, w) = rows.next(4, "a triangle `number a b c`")?;
        let mut t = [0u32; 3];
        for k in 0..3 {
            let v: usize = rows.number(line, &w[k + 1], "a vertex number")?;
            let Some(i) = v.checked_sub(base).filter(|&i| i < n_points) else {
                return Err(rows.error(
                    line,
                    format!(
                        "vertex {v} is not in the .node file (numbers {base}..{})",
                        base + n_points
                    ),
                ));
            };
            t[k] = i as u32;
        }
        out.push(t);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p
    }

    #[test]
    fn a_node_ele_pair_reads_and_errors_name_the_line() {
        let dir = tempfile::tempdir().unwrap();
        write(
            dir.path(),
            "bg.node",
            "# sizes\n3 2 1 0\n1 0 0 0.01\n2 1 0 0.1\n3 0 1 0.1\n",
        );
        let ele = write(dir.path(), "bg.ele", "1 3 0\n1 1 2 3\n");
        let bg = read_background(&ele).unwrap();
        assert_eq!(bg.triangles, vec![[0, 1, 2]]);
        assert_eq!(bg.sizes, vec![0.01, 0.1, 0.1]);
        write(dir.path(), "bg.ele", "1 3 0\n1 1 2 4\n");
        let err = read_background(&ele).unwrap_err().to_string();
        assert!(
            err.ends_with("bg.ele:2: vertex 4 is not in the .node file (numbers 1..4)"),
            "{err}"
        );
        write(dir.path(), "bg.node", "3 2 0 0\n1 0 0\n");
        let err = read_background(&ele).unwrap_err().to_string();
        assert!(err.contains("bg.node:1: no vertex attributes"), "{err}");
    }

    const PLY_HEAD: &str = "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\n\
        property double y\nproperty double z\n";

    /// A PLY with `size` per vertex reads as its triangles and sizes; OBJ's
    /// `w` is the size there.
    #[test]
    fn a_ply_or_obj_mesh_with_sizes_reads() {
        let dir = tempfile::tempdir().unwrap();
        let body = "element face 2\nproperty list uchar int vertex_indices\nend_header\n\
            0 0 0 0.01\n1 0 0 0.02\n1 1 0 0.03\n0 1 0 0.04\n3 0 1 2\n3 0 2 3\n";
        let text = format!("{PLY_HEAD}property float size\n{body}");
        let ply = write(dir.path(), "bg.ply", &text);
        let bg = read_background(&ply).unwrap();
        assert_eq!(bg.triangles, vec![[0, 1, 2], [0, 2, 3]]);
        assert_eq!(
            bg.sizes,
            vec![
                0.01f32 as f64,
                0.02f32 as f64,
                0.03f32 as f64,
                0.04f32 as f64
            ]
        );
        assert_eq!(bg.points[2], DVec2::new(1.0, 1.0));
        let obj = write(
            dir.path(),
            "bg.obj",
            "v 0 0 0 0.1\nv 1 0 0 0.2\nv 0 1 0 0.3\nf 1 2 3\n",
        );
        let bg = read_background(&obj).unwrap();
        assert_eq!(bg.sizes, vec![0.1, 0.2, 0.3]);
        assert_eq!(bg.triangles, vec![[0, 1, 2]]);
    }

    /// Each way a mesh is not a background field has its own message,
    /// naming the file (and the face's line where it is a face's fault).
    #[test]
    fn a_mesh_background_says_what_is_missing() {
        let dir = tempfile::tempdir().unwrap();
        let tris = "element face 2\nproperty list uchar int vertex_indices\nend_header\n";
        let no_size = format!("{PLY_HEAD}{tris}0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n");
        let p = write(dir.path(), "a.ply", &no_size);
        let err = read_background(&p).unwrap_err().to_string();
        assert!(err.contains("a.ply: no size per vertex"), "{err}");
        let quad = format!(
            "{PLY_HEAD}property float size\nelement face 1\n\
             property list uchar int vertex_indices\nend_header\n\
             0 0 0 1\n1 0 0 1\n1 1 0 1\n0 1 0 1\n4 0 1 2 3\n"
        );
        let p = write(dir.path(), "b.ply", &quad);
        let err = read_background(&p).unwrap_err().to_string();
        assert!(
            err.ends_with(
                "b.ply: line 15: face 0 has 4 corners: a background mesh is made of triangles"
            ),
            "{err}"
        );
        let lifted = format!(
            "{PLY_HEAD}property float size\n{tris}0 0 0 1\n1 0 0.5 1\n1 1 0 1\n0 1 0 1\n3 0 1 2\n3 0 2 3\n"
        );
        let p = write(dir.path(), "c.ply", &lifted);
        let err = read_background(&p).unwrap_err().to_string();
        assert!(err.contains("c.ply: vertex 1 is at z = 0.5"), "{err}");
        let bad = format!(
            "{PLY_HEAD}property float size\n{tris}0 0 0 1\n1 0 0 -1\n1 1 0 1\n0 1 0 1\n3 0 1 2\n3 0 2 3\n"
        );
        let p = write(dir.path(), "d.ply", &bad);
        let err = read_background(&p).unwrap_err().to_string();
        assert!(
            err.contains("d.ply: background point 1 has size -1"),
            "{err}"
        );
        let err = read_background(&dir.path().join("none.ply"))
            .unwrap_err()
            .to_string();
        assert!(err.contains("none.ply"), "{err}");
    }
}
