//! A tiny deterministic SVG writer.
//!
//! Every number goes through [`num`]: a fixed number of decimals with
//! trailing zeros trimmed, so the same drawing gives the same bytes on every
//! platform and a 10⁵-face picture stays compact. Text and attribute values
//! are XML-escaped; elements are written in call order, never from a hash map.

use std::fmt::Write as _;

use super::color::Rgb;

/// Decimals kept in coordinates; the drawings use a canvas about 1000 units
/// wide, so this is far below a pixel.
const DECIMALS: usize = 3;

/// Appends `x` with at most 3 decimals, no trailing zeros, and no
/// `-0`. A non-finite value is written as `0` so the document stays valid;
/// the callers warn about such input in the picture itself.
pub fn num(out: &mut String, x: f64) {
    let x = if x.is_finite() { x } else { 0.0 };
    let start = out.len();
    let _ = write!(out, "{x:.DECIMALS$}");
    if out[start..].contains('.') {
        let trimmed = out[start..]
            .trim_end_matches('0')
            .trim_end_matches('.')
            .len();
        out.truncate(start + trimmed);
    }
    if &out[start..] == "-0" {
        out.truncate(start);
        out.push('0');
    }
}

/// `x` formatted as by [`num`].
pub fn fmt_num(x: f64) -> String {
    let mut s = String::new();
    num(&mut s, x);
    s
}

/// `x y`, as path data wants a point.
fn coordinates(out: &mut String, p: [f64; 2]) {
    num(out, p[0]);
    out.push(' ');
    num(out, p[1]);
}

/// `x,y x,y …`, as `points` wants them.
fn point_list(out: &mut String, points: &[[f64; 2]]) {
    for (i, p) in points.iter().enumerate() {
        if i > 0 {
            out.push(' ');
        }
        num(out, p[0]);
        out.push(',');
        num(out, p[1]);
    }
}

/// Escapes `&`, `<`, `>` and `"` for text content and attribute values.
pub fn escape(out: &mut String, text: &str) {
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            c => out.push(c),
        }
    }
}

/// An attribute value.
#[derive(Clone, Copy, Debug)]
pub enum Val<'a> {
    /// A number, written shortest.
    Num(f64),
    /// Text, escaped.
    Str(&'a str),
    /// A colour, as `#rrggbb`.
    Color(Rgb),
}

impl From<f64> for Val<'_> {
    fn from(x: f64) -> Self {
        Val::Num(x)
    }
}
impl<'a> From<&'a str> for Val<'a> {
    fn from(s: &'a str) -> Self {
        Val::Str(s)
    }
}
impl From<Rgb> for Val<'_> {
    fn from(c: Rgb) -> Self {
        Val::Color(c)
    }
}

/// Horizontal text anchor.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Anchor {
    /// The text starts at the point.
    Start,
    /// The text is centred on the point.
    Middle,
    /// The text ends at the point.
    End,
}

/// An SVG document under construction.
pub struct Svg {
    buf: String,
    open_groups: usize,
}

impl Svg {
    /// Starts a document whose user units are pixels: `width` × `height`.
    pub fn new(width: f64, height: f64) -> Self {
        let mut svg = Svg {
            buf: String::with_capacity(4096),
            open_groups: 0,
        };
        let b = &mut svg.buf;
        b.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        b.push_str("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"");
        num(b, width);
        b.push_str("\" height=\"");
        num(b, height);
        b.push_str("\" viewBox=\"0 0 ");
        num(b, width);
        b.push(' ');
        num(b, height);
        b.push_str("\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n");
        svg
    }

    /// Reserves room for about `bytes` more output.
    pub fn reserve(&mut self, bytes: usize) {
        self.buf.reserve(bytes);
    }

    fn attrs(&mut self, attrs: &[(&str, Val<'_>)]) {
        for (name, val) in attrs {
            self.buf.push(' ');
            self.buf.push_str(name);
            self.buf.push_str("=\"");
            match *val {
                Val::Num(x) => num(&mut self.buf, x),
                Val::Str(s) => escape(&mut self.buf, s),
                Val::Color(c) => c.write_hex(&mut self.buf),
            }
            self.buf.push('"');
        }
    }

    /// An element with attributes and no content.
    pub fn empty(&mut self, tag: &str, attrs: &[(&str, Val<'_>)]) {
        self.shape(tag, &[], attrs);
    }

    /// An empty element: its geometry attributes, then the caller's.
    fn shape(&mut self, tag: &str, geometry: &[(&str, Val<'_>)], attrs: &[(&str, Val<'_>)]) {
        self.buf.push('<');
        self.buf.push_str(tag);
        self.shape_end(geometry, attrs);
    }

    fn shape_end(&mut self, fixed: &[(&str, Val<'_>)], attrs: &[(&str, Val<'_>)]) {
        self.attrs(fixed);
        self.attrs(attrs);
        self.buf.push_str("/>\n");
    }

    /// Opens a `<g>` whose attributes its children inherit.
    pub fn open_group(&mut self, attrs: &[(&str, Val<'_>)]) {
        self.buf.push_str("<g");
        self.attrs(attrs);
        self.buf.push_str(">\n");
        self.open_groups += 1;
    }

    /// Closes the innermost open `<g>` (nothing when none is open).
    pub fn close_group(&mut self) {
        if self.open_groups > 0 {
            self.open_groups -= 1;
            self.buf.push_str("</g>\n");
        }
    }

    /// A comment (for readers of the file); `--` is not allowed inside.
    pub fn comment(&mut self, text: &str) {
        self.buf.push_str("<!-- ");
        self.buf.push_str(&text.replace("--", "- -"));
        self.buf.push_str(" -->\n");
    }

    /// A filled polygon; the only element that the drawings use for faces.
    pub fn polygon(&mut self, points: &[[f64; 2]], attrs: &[(&str, Val<'_>)]) {
        self.data_shape("polygon", "points", |b| point_list(b, points), &[], attrs);
    }

    /// An open polyline (no fill).
    pub fn polyline(&mut self, points: &[[f64; 2]], attrs: &[(&str, Val<'_>)]) {
        let no_fill = [("fill", "none".into())];
        self.data_shape(
            "polyline",
            "points",
            |b| point_list(b, points),
            &no_fill,
            attrs,
        );
    }

    /// A path through `points`, closed with `Z` when `closed`.
    pub fn path(&mut self, points: &[[f64; 2]], closed: bool, attrs: &[(&str, Val<'_>)]) {
        let d = |buf: &mut String| {
            for (i, p) in points.iter().enumerate() {
                buf.push(if i == 0 { 'M' } else { 'L' });
                coordinates(buf, *p);
            }
            if closed {
                buf.push('Z');
            }
        };
        self.data_shape("path", "d", d, &[], attrs);
    }

    /// Disconnected segments as one path (`M a L b` each).
    pub fn segments(&mut self, segments: &[[[f64; 2]; 2]], attrs: &[(&str, Val<'_>)]) {
        let d = |buf: &mut String| {
            for [a, b] in segments {
                buf.push('M');
                coordinates(buf, *a);
                buf.push('L');
                coordinates(buf, *b);
            }
        };
        self.data_shape("path", "d", d, &[], attrs);
    }

    /// An empty element whose first attribute, `name`, holds point data
    /// written by `data`; then the fixed attributes, then the caller's.
    fn data_shape(
        &mut self,
        tag: &str,
        name: &str,
        data: impl FnOnce(&mut String),
        fixed: &[(&str, Val<'_>)],
        attrs: &[(&str, Val<'_>)],
    ) {
        self.buf.push('<');
        self.buf.push_str(tag);
        self.buf.push(' ');
        self.buf.push_str(name);
        self.buf.push_str("=\"");
        data(&mut self.buf);
        self.buf.push('"');
        self.shape_end(fixed, attrs);
    }

    /// A line from `a` to `b`.
    pub fn line(&mut self, a: [f64; 2], b: [f64; 2], attrs: &[(&str, Val<'_>)]) {
        let geometry = [
            ("x1", a[0].into()),
            ("y1", a[1].into()),
            ("x2", b[0].into()),
            ("y2", b[1].into()),
        ];
        self.shape("line", &geometry, attrs);
    }

    /// A circle of centre `c` and radius `r`.
    pub fn circle(&mut self, c: [f64; 2], r: f64, attrs: &[(&str, Val<'_>)]) {
        let geometry = [("cx", c[0].into()), ("cy", c[1].into()), ("r", r.into())];
        self.shape("circle", &geometry, attrs);
    }

    /// A rectangle from `corner` (top left) of `size` (width, height).
    pub fn rect(&mut self, corner: [f64; 2], size: [f64; 2], attrs: &[(&str, Val<'_>)]) {
        let geometry = [
            ("x", corner[0].into()),
            ("y", corner[1].into()),
            ("width", size[0].into()),
            ("height", size[1].into()),
        ];
        self.shape("rect", &geometry, attrs);
    }

    /// A line of text at `at` (baseline), `size` units high.
    pub fn text(
        &mut self,
        at: [f64; 2],
        size: f64,
        anchor: Anchor,
        text: &str,
        attrs: &[(&str, Val<'_>)],
    ) {
        let anchor = match anchor {
            Anchor::Start => "start",
            Anchor::Middle => "middle",
            Anchor::End => "end",
        };
        self.buf.push_str("<text");
        self.attrs(&[
            ("x", at[0].into()),
            ("y", at[1].into()),
            ("font-size", size.into()),
            ("text-anchor", anchor.into()),
        ]);
        self.attrs(attrs);
        self.buf.push('>');
        escape(&mut self.buf, text);
        self.buf.push_str("</text>\n");
    }

    /// A horizontal `<linearGradient>` with stops at offsets in [0, 1],
    /// to be used as `fill="url(#id)"`.
    pub fn linear_gradient(&mut self, id: &str, stops: &[(f64, Rgb)]) {
        self.buf.push_str("<defs><linearGradient");
        self.attrs(&[
            ("id", id.into()),
            ("x1", 0.0.into()),
            ("x2", 1.0.into()),
            ("y1", 0.0.into()),
            ("y2", 0.0.into()),
        ]);
        self.buf.push_str(">\n");
        for &(offset, color) in stops {
            self.empty(
                "stop",
                &[("offset", offset.into()), ("stop-color", color.into())],
            );
        }
        self.buf.push_str("</linearGradient></defs>\n");
    }

    /// Raw markup, for the few fixed snippets (e.g. a `<title>`) the
    /// helpers above do not cover. The caller guarantees it is well formed.
    pub fn raw(&mut self, markup: &str) {
        self.buf.push_str(markup);
    }

    /// Closes any open groups and the document.
    pub fn finish(mut self) -> String {
        while self.open_groups > 0 {
            self.close_group();
        }
        self.buf.push_str("</svg>\n");
        self.buf
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_trimmed_and_bounded() {
        assert_eq!(fmt_num(1.0), "1");
        assert_eq!(fmt_num(0.5), "0.5");
        assert_eq!(fmt_num(1.0 / 3.0), "0.333");
        assert_eq!(fmt_num(-0.0001), "0");
        assert_eq!(fmt_num(-2.25), "-2.25");
        assert_eq!(fmt_num(1234.5678), "1234.568");
        assert_eq!(fmt_num(f64::NAN), "0");
        assert_eq!(fmt_num(100.0), "100");
    }

    #[test]
    fn text_is_escaped() {
        let mut svg = Svg::new(10.0, 10.0);
        svg.text([1.0, 2.0], 3.0, Anchor::Start, "a<b & \"c\"", &[]);
        let s = svg.finish();
        assert!(s.contains(">a&lt;b &amp; &quot;c&quot;</text>"), "{s}");
    }

    #[test]
    fn groups_are_closed_on_finish() {
        let mut svg = Svg::new(10.0, 10.0);
        svg.open_group(&[("fill", "red".into())]);
        svg.open_group(&[]);
        let s = svg.finish();
        assert_eq!(s.matches("</g>").count(), 2);
        assert!(s.ends_with("</svg>\n"));
    }
}
