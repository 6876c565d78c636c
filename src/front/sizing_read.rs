//! Reading a background size field: Triangle's `.node`/`.ele` pair whose
//! first vertex attribute is the target edge length (`--size BG`, either
//! file named; the other is found beside it).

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
    /// A file that is not a Triangle `.node`/`.ele` pair (`path` as given).
    #[error("{}: a background size field is a Triangle .node/.ele pair (name either file)", path.display())]
    Format {
        /// The file as named.
        path: PathBuf,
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

/// Reads the pair `BG.node` + `BG.ele` named by either file.
pub fn read_background(path: &Path) -> Result<Background, BackgroundReadError> {
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
    if !ext.eq_ignore_ascii_case("node") && !ext.eq_ignore_ascii_case("ele") {
        return Err(BackgroundReadError::Format {
            path: path.to_path_buf(),
        });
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
        let err = read_background(&dir.path().join("bg.ply"))
            .unwrap_err()
            .to_string();
        assert!(err.contains("a Triangle .node/.ele pair"), "{err}");
    }
}
