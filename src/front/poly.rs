//! Reader for Triangle's `.poly` format (a planar straight-line graph):
//!
//! ```text
//! <#vertices> 2 <#attributes> <#boundary markers (0 or 1)>
//! <vertex #> <x> <y> [attributes] [marker]      (numbered from 0 or 1)
//! <#segments> <#boundary markers (0 or 1)>
//! <segment #> <endpoint> <endpoint> [marker]
//! <#holes>
//! <hole #> <x> <y>
//! ```
//!
//! `#` starts a comment. The segments must form closed loops: one outer
//! boundary and holes, each hole marked by a hole point inside it.

use glam::DVec2;

use super::domain::{check_and_classify, normalize, unit_loops, Domain, DomainError, SegmentRef};
use super::pslg::Pslg;
use crate::geom;

pub(super) struct Lines<'a> {
    source: &'a str,
    iter: Box<dyn Iterator<Item = (usize, Vec<&'a str>)> + 'a>,
    last_line: usize,
}

impl<'a> Lines<'a> {
    pub(super) fn new(text: &'a str, source: &'a str) -> Self {
        let iter = text.lines().enumerate().filter_map(|(i, l)| {
            let l = l.split('#').next().unwrap_or("");
            let toks: Vec<&str> = l.split_whitespace().collect();
            (!toks.is_empty()).then_some((i + 1, toks))
        });
        Lines {
            source,
            iter: Box::new(iter),
            last_line: 0,
        }
    }

    pub(super) fn err(&self, line: usize, message: impl Into<String>) -> DomainError {
        DomainError::Parse {
            source_name: self.source.to_string(),
            line,
            message: message.into(),
        }
    }

    /// The next non-empty line, which must have at least `min` tokens.
    pub(super) fn next(
        &mut self,
        what: &str,
        min: usize,
    ) -> Result<(usize, Vec<&'a str>), DomainError> {
        match self.iter.next() {
            Some((line, toks)) => {
                self.last_line = line;
                if toks.len() < min {
                    return Err(self.err(
                        line,
                        format!(
                            "expected {what} ({min} fields), found {} field(s)",
                            toks.len()
                        ),
                    ));
                }
                Ok((line, toks))
            }
            None => Err(self.err(
                self.last_line + 1,
                format!("unexpected end of file, expected {what}"),
            )),
        }
    }

    /// Checks the number of vertex `i` of the file: the first is 0 or 1 and
    /// sets the base, each later one is the base plus `i`. Returns the base.
    pub(super) fn vertex_number(
        &self,
        line: usize,
        tok: &str,
        i: usize,
        base: usize,
    ) -> Result<usize, DomainError> {
        let id = self.int(line, tok, "the vertex number")?;
        if i == 0 {
            if id > 1 {
                return Err(self.err(
                    line,
                    format!("vertices must be numbered from 0 or 1, first is {id}"),
                ));
            }
            return Ok(id);
        }
        if id != base + i {
            return Err(self.err(
                line,
                format!("expected vertex number {}, found {id}", base + i),
            ));
        }
        Ok(base)
    }

    pub(super) fn int(&self, line: usize, tok: &str, what: &str) -> Result<usize, DomainError> {
        tok.parse::<usize>().map_err(|_| {
            self.err(
                line,
                format!("expected {what} (a non-negative integer), found `{tok}`"),
            )
        })
    }

    pub(super) fn float(&self, line: usize, tok: &str, what: &str) -> Result<f64, DomainError> {
        let v = tok
            .parse::<f64>()
            .map_err(|_| self.err(line, format!("expected {what} (a number), found `{tok}`")))?;
        if !v.is_finite() {
            return Err(DomainError::NonFinite {
                source_name: self.source.to_string(),
                line,
            });
        }
        Ok(v)
    }
}

/// A `.poly` read by the PSLG reader (one parser for both), then traced
/// into the closed loops of an outer-boundary-plus-holes [`Domain`].
pub(super) fn parse(text: &str, source: &str) -> Result<Domain, DomainError> {
    let no_companion = || {
        Err(DomainError::Pslg(format!(
            "{source}: vertex count 0: the vertices are in a .node file (read the file with Domain::read_poly, which finds it)"
        )))
    };
    from_pslg(&Pslg::parse_poly_with(text, source, &no_companion)?, source)
}

/// The domain of a PSLG read from `source` whose segments form closed
/// loops: one outer boundary and holes, each with a hole point inside.
pub(super) fn from_pslg(g: &Pslg, source: &str) -> Result<Domain, DomainError> {
    if !g.regions.is_empty() {
        return Err(DomainError::Pslg(format!(
            "{source}: a domain of loops has no regions, and this file lists {} regional attribute(s): mesh it as a planar straight-line graph (`chimesh mesh FILE`, `Pslg::read`)",
            g.regions.len()
        )));
    }
    let vertices: Vec<DVec2> = g.vertices.iter().map(|v| v.p).collect();
    // Numbers as written: the reader checked that they run from the base.
    let segments: Vec<(usize, usize, usize)> = (g.segments.iter().enumerate())
        .map(|(k, s)| (k + g.base, s.a, s.b))
        .collect();
    let hole_points: Vec<(usize, DVec2)> = (g.holes.iter().enumerate())
        .map(|(k, &p)| (k + g.base, p))
        .collect();
    // Geometric errors name segments and vertices; say which file they are in.
    let named = |e: DomainError| DomainError::InFile {
        path: source.to_string(),
        source: Box::new(e),
    };
    let (loops, refs) = trace_loops(&vertices, &segments, g.base).map_err(named)?;
    let (outer, holes) = check_and_classify(loops, &refs).map_err(named)?;
    check_hole_points(&holes, &hole_points).map_err(named)?;
    Ok(normalize(outer, holes))
}

type Loops = (Vec<Vec<DVec2>>, Vec<Vec<SegmentRef>>);

/// Follows the segments into closed loops; every vertex must end exactly two.
fn trace_loops(
    vertices: &[DVec2],
    segments: &[(usize, usize, usize)],
    base: usize,
) -> Result<Loops, DomainError> {
    let mut incident: Vec<Vec<usize>> = vec![Vec::new(); vertices.len()];
    for (k, &(id, a, b)) in segments.iter().enumerate() {
        if a == b || vertices[a] == vertices[b] {
            return Err(DomainError::ZeroLength(SegmentRef::Poly(id)));
        }
        incident[a].push(k);
        incident[b].push(k);
    }
    for (v, inc) in incident.iter().enumerate() {
        match inc.len() {
            0 => return Err(DomainError::LooseVertex(v + base)),
            2 => {}
            count => {
                return Err(DomainError::NotClosed {
                    vertex: v + base,
                    count,
                })
            }
        }
    }
    let mut used = vec![false; segments.len()];
    let (mut loops, mut refs) = (Vec::new(), Vec::new());
    for start in 0..segments.len() {
        if used[start] {
            continue;
        }
        let (mut ring, mut ring_refs) = (Vec::new(), Vec::new());
        let (mut k, mut at) = (start, segments[start].1);
        while !used[k] {
            used[k] = true;
            let (id, a, b) = segments[k];
            ring.push(vertices[at]);
            ring_refs.push(SegmentRef::Poly(id));
            at = if at == a { b } else { a };
            k = if incident[at][0] == k {
                incident[at][1]
            } else {
                incident[at][0]
            };
        }
        if ring.len() == 2 {
            return Err(DomainError::Overlap {
                first: ring_refs[0],
                second: ring_refs[1],
            });
        }
        loops.push(ring);
        refs.push(ring_refs);
    }
    Ok((loops, refs))
}

/// Each hole point lies in a hole and each hole holds one; tested in the
/// unit frame (holes and points scaled together), as the loops were.
fn check_hole_points(holes: &[Vec<DVec2>], points: &[(usize, DVec2)]) -> Result<(), DomainError> {
    let originals: Vec<DVec2> = points.iter().map(|&(_, q)| q).collect();
    let (frame, holes_u) = unit_loops(holes, &originals)?;
    let points_u = frame
        .unit_loop(&originals)
        .ok_or(DomainError::CoordinateRange {
            max: frame.unscale(1.0),
        })?;
    for (&(index, q), &qu) in points.iter().zip(&points_u) {
        if !holes_u.iter().any(|h| geom::point_in_polygon(qu, h)) {
            return Err(DomainError::HolePointOutside {
                index,
                x: q.x,
                y: q.y,
            });
        }
    }
    for (h, hu) in holes.iter().zip(&holes_u) {
        if !points_u.iter().any(|&qu| geom::point_in_polygon(qu, hu)) {
            return Err(DomainError::HoleWithoutPoint {
                x: h[0].x,
                y: h[0].y,
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const SQUARE_WITH_HOLE: &str = "\
# a square with a square hole
8 2 0 1
1 0 0 1
2 4 0 1
3 4 4 1
4 0 4 1
5 1 1 2
6 1 3 2
7 3 3 2
8 3 1 2
8 1
1 1 2 1
2 2 3 1
3 3 4 1
4 4 1 1
5 5 6 2
6 6 7 2
7 7 8 2
8 8 5 2
1
1 2 2
";

    #[test]
    fn reads_a_square_with_a_hole() {
        let d = Domain::parse_poly(SQUARE_WITH_HOLE, "t.poly").unwrap();
        assert_eq!(d.outer.len(), 4);
        assert_eq!(d.holes.len(), 1);
        assert!((d.area() - 12.0).abs() < 1e-12);
    }

    fn err(text: &str) -> String {
        Domain::parse_poly(text, "t.poly").unwrap_err().to_string()
    }

    #[test]
    fn errors_name_the_place() {
        assert!(err("").contains("empty"));
        assert!(err("# only a comment\n").contains("empty"));
        assert!(
            err("3 2 0 0\n0 0 0\n1 1 0\n2 nan 1\n3 0\n0 0 1\n1 1 2\n2 2 0\n").contains("t.poly:4")
        );
        assert!(err("3 2 0 0\n0 0 0\n1 1 0\n2 x 1\n").contains("t.poly:4: expected x"));
        assert!(err("3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n2 0\n0 0 1\n1 1 2\n").contains("not closed"));
        assert!(
            err("3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n3 0\n0 0 1\n1 1 2\n2 2 7\n")
                .contains("names vertex 7")
        );
        assert!(
            err("3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n3 0\n0 0 1\n1 1 2\n2 2 0\n1\n0 5 5\n")
                .contains("hole point 0")
        );
        let no_hole_point = SQUARE_WITH_HOLE
            .trim_end()
            .trim_end_matches("1 2 2")
            .trim_end()
            .trim_end_matches('1')
            .to_string()
            + "0\n";
        assert!(err(&no_hole_point).contains("no hole point"));
        let bowtie = "4 2 0 0\n0 0 0\n1 1 1\n2 1 0\n3 0 1\n4 0\n0 0 1\n1 1 2\n2 2 3\n3 3 0\n";
        assert!(err(bowtie).contains("segment 0 and segment 2 intersect"));
        assert!(
            err("3 2 0 0\n0 0 0\n1 1 0\n2 0 0\n3 0\n0 0 1\n1 1 2\n2 2 0\n").contains("zero length")
        );
        assert!(
            err("4 2 0 0\n0 0 0\n1 1 0\n2 0 1\n3 5 5\n3 0\n0 0 1\n1 1 2\n2 2 0\n")
                .contains("vertex 3 is on no segment")
        );
    }
}
