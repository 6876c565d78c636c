//! The legend column beside a picture: lines of text, swatches, and the
//! min-angle histogram drawn as bars.

use super::color::{Rgb, Scale};
use super::svg::{Anchor, Svg, Val};
use crate::mesh::quality::{Histogram, BIN_DEGREES};

/// Width of the legend column in canvas units.
pub const WIDTH: f64 = 300.0;
const TEXT: Rgb = Rgb(0x22, 0x22, 0x22);

/// A column that grows downwards from its top-left corner.
pub struct LegendColumn {
    pub x: f64,
    pub y: f64,
}

impl LegendColumn {
    pub fn new(x: f64, y: f64) -> Self {
        LegendColumn { x, y }
    }

    /// A line of text, `size` units high.
    pub fn line(&mut self, svg: &mut Svg, size: f64, text: &str) {
        self.text(svg, size, 1.3, text, &[("fill", TEXT.into())]);
    }

    /// A bold heading.
    pub fn heading(&mut self, svg: &mut Svg, size: f64, text: &str) {
        let attrs = [("fill", TEXT.into()), ("font-weight", "bold".into())];
        self.text(svg, size, 1.5, text, &attrs);
    }

    /// Text on the next baseline, `spacing` times its size below the last.
    fn text(
        &mut self,
        svg: &mut Svg,
        size: f64,
        spacing: f64,
        text: &str,
        attrs: &[(&str, Val<'_>)],
    ) {
        self.y += size * spacing;
        svg.text([self.x, self.y], size, Anchor::Start, text, attrs);
    }

    pub fn gap(&mut self, dy: f64) {
        self.y += dy;
    }

    /// A colour square followed by a text.
    pub fn swatch(&mut self, svg: &mut Svg, color: Rgb, text: &str) {
        let s = 14.0;
        self.y += 20.0;
        svg.rect(
            [self.x, self.y - s + 2.0],
            [s, s],
            &[
                ("fill", color.into()),
                ("stroke", TEXT.into()),
                ("stroke-width", 0.5.into()),
            ],
        );
        svg.text(
            [self.x + s + 8.0, self.y],
            13.0,
            Anchor::Start,
            text,
            &[("fill", TEXT.into())],
        );
    }

    /// The min-angle histogram: one row per bin, the bar in the bin's colour
    /// on `scale`, its length proportional to the count.
    pub fn histogram(&mut self, svg: &mut Svg, hist: &Histogram, scale: &Scale) {
        let max = hist.counts.iter().copied().max().unwrap_or(0).max(1) as f64;
        let (label_w, bar_w, row) = (72.0, 150.0, 17.0);
        for i in 0..hist.shown_bins() {
            self.y += row;
            let c = hist.counts[i];
            let mid = (i as f64 + 0.5) * BIN_DEGREES;
            svg.text(
                [self.x, self.y],
                12.0,
                Anchor::Start,
                &Histogram::bin_label(i),
                &[("fill", TEXT.into())],
            );
            let w = if c == 0 {
                0.0
            } else {
                (c as f64 / max * bar_w).max(1.0)
            };
            if c > 0 {
                svg.rect(
                    [self.x + label_w, self.y - 11.0],
                    [w, 12.0],
                    &[
                        ("fill", scale.at(mid).into()),
                        ("stroke", TEXT.into()),
                        ("stroke-width", 0.4.into()),
                    ],
                );
            }
            svg.text(
                [self.x + label_w + w + 5.0, self.y],
                11.0,
                Anchor::Start,
                &c.to_string(),
                &[("fill", TEXT.into())],
            );
        }
        if hist.degenerate > 0 {
            self.line(svg, 12.0, &format!("undefined angle: {}", hist.degenerate));
        }
    }

    /// A horizontal colour bar for `scale` (a gradient with the scale's
    /// stops) with ticks every 10 units. `id` must be unique in the document.
    pub fn color_bar(&mut self, svg: &mut Svg, scale: &Scale, unit: &str, id: &str) {
        let (w, h) = (240.0, 14.0);
        self.y += 8.0;
        let (lo, hi) = (scale.min(), scale.max());
        let stops: Vec<(f64, Rgb)> = scale
            .stops()
            .iter()
            .map(|&(v, c)| ((v - lo) / (hi - lo), c))
            .collect();
        svg.linear_gradient(id, &stops);
        let fill = format!("url(#{id})");
        svg.rect(
            [self.x, self.y],
            [w, h],
            &[
                ("fill", fill.as_str().into()),
                ("stroke", TEXT.into()),
                ("stroke-width", 0.6.into()),
            ],
        );
        self.y += h + 13.0;
        let ticks = ((hi - lo) / 10.0).round() as usize;
        for k in 0..=ticks {
            let v = lo + 10.0 * k as f64;
            let x = self.x + w * (v - lo) / (hi - lo);
            svg.text(
                [x, self.y],
                11.0,
                Anchor::Middle,
                &format!("{v}{unit}"),
                &[("fill", TEXT.into())],
            );
        }
    }
}
