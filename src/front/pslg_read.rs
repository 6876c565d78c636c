//! Triangle's `.poly` and `.node` files read in full into a [`Pslg`]:
//!
//! ```text
//! <#vertices> <dimension (2)> <#attributes> <#boundary markers (0 or 1)>
//! <vertex #> <x> <y> [attributes] [boundary marker]
//! <#segments> <#boundary markers (0 or 1)>
//! <segment #> <endpoint> <endpoint> [boundary marker]
//! <#holes>
//! <hole #> <x> <y>
//! [<#regional attributes>
//!  <region #> <x> <y> <attribute> <maximum area>]
//! ```
//!
//! A `.poly` declaring 0 vertices takes them from the `.node` file of the
//! same name; a `.node` file alone is a point set. Numbering starts at the
//! first vertex's number (0 or 1) and every later list follows it. Every
//! line must have exactly its fields (`#` starts a comment): nothing in a
//! file is skipped without an error saying so.

use std::path::Path;

use glam::DVec2;

use super::domain::DomainError;
use super::poly::Lines;
use super::pslg::{Pslg, PslgSegment, PslgSource, PslgVertex, Region};

/// Whether a file read was a `.node` point set (to be meshed as its hull).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PslgKind {
    /// A `.poly` file: vertices, segments, holes, regions.
    Poly,
    /// A `.node` file: points only (meshed as their convex hull).
    PointSet,
}

impl Pslg {
    /// Reads a `.poly` (with its `.node` companion when it lists no
    /// vertices) or a bare `.node` file.
    pub fn read(path: &Path) -> Result<(Pslg, PslgKind), DomainError> {
        let text = read_text(path)?;
        let name = path.display().to_string();
        if path.extension().is_some_and(|e| e == "node") {
            return Ok((Pslg::parse_node(&text, &name)?, PslgKind::PointSet));
        }
        let node = path.with_extension("node");
        let companion = || -> Result<(String, String), DomainError> {
            Ok((read_text(&node)?, node.display().to_string()))
        };
        Ok((
            Pslg::parse_poly_with(&text, &name, &companion)?,
            PslgKind::Poly,
        ))
    }

    /// Parses a `.node` file: vertices only.
    pub fn parse_node(text: &str, name: &str) -> Result<Pslg, DomainError> {
        let mut lines = Lines::new(text, name);
        let mut g = Pslg {
            source: PslgSource {
                name: name.to_string(),
                ..PslgSource::default()
            },
            ..Pslg::default()
        };
        read_vertices(&mut lines, &mut g, false)?;
        expect_end(&mut lines, "the vertices")?;
        Ok(g)
    }

    /// Parses a `.poly` file's text; `companion` yields the `.node` file's
    /// text and name when the vertex count is 0.
    pub fn parse_poly_with(
        text: &str,
        name: &str,
        companion: &dyn Fn() -> Result<(String, String), DomainError>,
    ) -> Result<Pslg, DomainError> {
        if text
            .split('\n')
            .all(|l| l.split('#').next().unwrap_or("").trim().is_empty())
        {
            return Err(DomainError::Empty(name.to_string()));
        }
        let mut lines = Lines::new(text, name);
        let mut g = Pslg {
            source: PslgSource {
                name: name.to_string(),
                ..PslgSource::default()
            },
            ..Pslg::default()
        };
        if !read_vertices(&mut lines, &mut g, true)? {
            let (node_text, node_name) = companion()?;
            let nodes = Pslg::parse_node(&node_text, &node_name)?;
            g.vertices = nodes.vertices;
            g.base = nodes.base;
            g.n_attributes = nodes.n_attributes;
            g.source.vertex_lines = nodes.source.vertex_lines;
        }
        read_segments(&mut lines, &mut g)?;
        read_holes(&mut lines, &mut g)?;
        read_regions(&mut lines, &mut g)?;
        expect_end(&mut lines, "the regional attributes")?;
        Ok(g)
    }
}

fn read_text(path: &Path) -> Result<String, DomainError> {
    std::fs::read_to_string(path).map_err(|source| DomainError::Io {
        path: path.display().to_string(),
        source,
    })
}

/// Exactly `n` fields on a line, or an error naming it.
fn exact(
    lines: &Lines,
    line: usize,
    toks: &[&str],
    n: usize,
    what: &str,
) -> Result<(), DomainError> {
    if toks.len() != n {
        return Err(lines.err(
            line,
            format!(
                "expected {what} ({n} fields), found {} field(s)",
                toks.len()
            ),
        ));
    }
    Ok(())
}

/// Reads the vertex list; `false` when the header declares 0 vertices and
/// `allow_empty` (a `.poly` whose vertices are in its `.node`).
fn read_vertices(lines: &mut Lines, g: &mut Pslg, allow_empty: bool) -> Result<bool, DomainError> {
    let (line, head) = lines.next(
        "the vertex header `<#vertices> 2 <#attributes> <#markers>`",
        1,
    )?;
    if head.len() > 4 {
        exact(lines, line, &head, 4, "the vertex header")?;
    }
    let n = lines.int(line, head[0], "the vertex count")?;
    if let Some(dim) = head.get(1) {
        if lines.int(line, dim, "the dimension")? != 2 {
            return Err(lines.err(line, format!("dimension must be 2, found {dim}")));
        }
    }
    let n_attr = match head.get(2) {
        Some(t) => lines.int(line, t, "the attribute count")?,
        None => 0,
    };
    let markers = match head.get(3) {
        Some(t) => match lines.int(line, t, "the marker count")? {
            m @ (0 | 1) => m,
            m => return Err(lines.err(line, format!("the marker count must be 0 or 1, found {m}"))),
        },
        None => 0,
    };
    if n == 0 {
        if allow_empty {
            return Ok(false);
        }
        return Err(lines.err(line, "vertex count 0: a .node file must list its vertices"));
    }
    g.n_attributes = n_attr;
    let fields = 3 + n_attr + markers;
    for i in 0..n {
        let (line, toks) = lines.next("a vertex line `<#> <x> <y> [attributes] [marker]`", 3)?;
        exact(
            lines,
            line,
            &toks,
            fields,
            "a vertex line `<#> <x> <y> [attributes] [marker]`",
        )?;
        g.base = lines.vertex_number(line, toks[0], i, g.base)?;
        let p = DVec2::new(
            lines.float(line, toks[1], "x")?,
            lines.float(line, toks[2], "y")?,
        );
        let attributes = toks[3..3 + n_attr]
            .iter()
            .map(|t| lines.float(line, t, "a vertex attribute"))
            .collect::<Result<_, _>>()?;
        let marker = match markers {
            1 => marker(lines, line, toks[3 + n_attr])?,
            _ => 0,
        };
        g.vertices.push(PslgVertex {
            p,
            attributes,
            marker,
        });
        g.source.vertex_lines.push(line);
    }
    Ok(true)
}

fn marker(lines: &Lines, line: usize, tok: &str) -> Result<i64, DomainError> {
    tok.parse::<i64>().map_err(|_| {
        lines.err(
            line,
            format!("expected a boundary marker (an integer), found `{tok}`"),
        )
    })
}

fn read_segments(lines: &mut Lines, g: &mut Pslg) -> Result<(), DomainError> {
    let (line, head) = lines.next("the segment header `<#segments> <#markers>`", 1)?;
    if head.len() > 2 {
        exact(lines, line, &head, 2, "the segment header")?;
    }
    let n = lines.int(line, head[0], "the segment count")?;
    let markers = match head.get(1) {
        Some(t) => lines.int(line, t, "the marker count")?.min(1),
        None => 0,
    };
    let nv = g.vertices.len();
    for i in 0..n {
        let (line, toks) = lines.next("a segment line `<#> <endpoint> <endpoint> [marker]`", 3)?;
        exact(
            lines,
            line,
            &toks,
            3 + markers,
            "a segment line `<#> <endpoint> <endpoint> [marker]`",
        )?;
        let id = lines.int(line, toks[0], "the segment number")?;
        if id != g.base + i {
            return Err(lines.err(
                line,
                format!("expected segment number {}, found {id}", g.base + i),
            ));
        }
        let end = |tok: &str| -> Result<usize, DomainError> {
            let k = lines.int(line, tok, "a vertex number")?;
            if k < g.base || k - g.base >= nv {
                return Err(lines.err(
                    line,
                    format!(
                        "segment {id} names vertex {k}, but vertices run {}..{}",
                        g.base,
                        g.base + nv - 1
                    ),
                ));
            }
            Ok(k - g.base)
        };
        let (a, b) = (end(toks[1])?, end(toks[2])?);
        let marker = match markers {
            1 => marker(lines, line, toks[3])?,
            _ => 0,
        };
        g.segments.push(PslgSegment { a, b, marker });
        g.source.segment_lines.push(line);
    }
    Ok(())
}

fn read_holes(lines: &mut Lines, g: &mut Pslg) -> Result<(), DomainError> {
    // Triangle requires the hole count, but a file that stops after its
    // segments plainly has no holes.
    let header = ("the hole header `<#holes>`", "the hole count");
    optional_section(lines, header, |lines| {
        let (line, toks) = lines.next("a hole line `<#> <x> <y>`", 3)?;
        exact(lines, line, &toks, 3, "a hole line `<#> <x> <y>`")?;
        lines.int(line, toks[0], "the hole number")?;
        g.holes.push(DVec2::new(
            lines.float(line, toks[1], "x")?,
            lines.float(line, toks[2], "y")?,
        ));
        g.source.hole_lines.push(line);
        Ok(())
    })
}

fn read_regions(lines: &mut Lines, g: &mut Pslg) -> Result<(), DomainError> {
    let header = ("the region header `<#regions>`", "the region count");
    optional_section(lines, header, |lines| {
        let what = "a region line `<#> <x> <y> <attribute> <maximum area>`";
        let (line, toks) = lines.next(what, 5)?;
        exact(lines, line, &toks, 5, what)?;
        lines.int(line, toks[0], "the region number")?;
        g.regions.push(Region {
            p: DVec2::new(
                lines.float(line, toks[1], "x")?,
                lines.float(line, toks[2], "y")?,
            ),
            attribute: lines.float(line, toks[3], "the regional attribute")?,
            max_area: lines.float(line, toks[4], "the maximum area")?,
        });
        g.source.region_lines.push(line);
        Ok(())
    })
}

/// A section that may be missing at the end of the file: a header line
/// holding one count (`header` = what the header and the count are), then
/// that many lines, each read by `item`.
fn optional_section<'a>(
    lines: &mut Lines<'a>,
    (header, count): (&str, &str),
    mut item: impl FnMut(&mut Lines<'a>) -> Result<(), DomainError>,
) -> Result<(), DomainError> {
    let Some((line, head)) = optional(lines, header)? else {
        return Ok(());
    };
    exact(lines, line, &head, 1, header)?;
    let n = lines.int(line, head[0], count)?;
    for _ in 0..n {
        item(lines)?;
    }
    Ok(())
}

/// The next line, or `None` at the end of the file.
fn optional<'a>(
    lines: &mut Lines<'a>,
    what: &str,
) -> Result<Option<(usize, Vec<&'a str>)>, DomainError> {
    match lines.next(what, 1) {
        Ok(x) => Ok(Some(x)),
        Err(DomainError::Parse { message, .. })
            if message.starts_with("unexpected end of file") =>
        {
            Ok(None)
        }
        Err(e) => Err(e),
    }
}

fn expect_end(lines: &mut Lines, after: &str) -> Result<(), DomainError> {
    if let Some((line, _)) = optional(lines, "the end of the file")? {
        return Err(lines.err(
            line,
            format!("unexpected content after {after} (Triangle's format ends there)"),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn no_node() -> Result<(String, String), DomainError> {
        Err(DomainError::Pslg("no companion".into()))
    }

    #[test]
    fn reads_markers_attributes_regions() {
        let text = "4 2 1 1\n1 0 0 0.5 3\n2 1 0 0.5 3\n3 1 1 0.5 0\n4 0 1 0.5 0\n\
                    4 1\n1 1 2 5\n2 2 3 0\n3 3 4 0\n4 4 1 0\n0\n1\n1 0.5 0.5 7 0.01\n";
        let g = Pslg::parse_poly_with(text, "t.poly", &no_node).unwrap();
        assert_eq!(g.base, 1);
        assert_eq!(g.vertices[0].marker, 3);
        assert_eq!(g.vertices[0].attributes, vec![0.5]);
        assert_eq!(
            g.segments[0],
            PslgSegment {
                a: 0,
                b: 1,
                marker: 5
            }
        );
        assert_eq!(g.regions[0].attribute, 7.0);
        assert_eq!(g.source.region_lines, vec![13]);
    }

    #[test]
    fn a_poly_without_vertices_takes_its_node_file() {
        let node = || {
            Ok((
                "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n".to_string(),
                "t.node".to_string(),
            ))
        };
        let g = Pslg::parse_poly_with("0 2 0 0\n3 0\n0 0 1\n1 1 2\n2 2 0\n0\n", "t.poly", &node)
            .unwrap();
        assert_eq!(g.vertices.len(), 3);
        assert_eq!(g.source.vertex_lines, vec![2, 3, 4]);
        let err = Pslg::parse_poly_with("0 2 0 0\n0 0\n", "t.poly", &no_node).unwrap_err();
        assert!(err.to_string().contains("no companion"), "{err}");
    }

    #[test]
    fn errors_name_the_line() {
        let err = |t: &str| {
            Pslg::parse_poly_with(t, "t.poly", &no_node)
                .unwrap_err()
                .to_string()
        };
        assert!(
            err("3 2 0 0\n0 0 0\n1 1 0\n2 0 1 9\n").contains("t.poly:4: expected a vertex line")
        );
        assert!(err("3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n1 0\n0 0 5\n")
            .contains("t.poly:6: segment 0 names vertex 5"));
        assert!(err("3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n0 0\n0\n0\nextra\n")
            .contains("t.poly:8: unexpected content"));
        assert!(err("3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n0 0\n0\n1\n0 1 1 1\n")
            .contains("t.poly:8: expected a region line"));
    }
}
