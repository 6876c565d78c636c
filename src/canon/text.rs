//! The canonical text: a header, then one line per vertex and per face.

use std::fmt::Write as _;

use super::{Canonical, Column};

/// Shortest text that reads back to the same f64.
pub(crate) fn float_text(x: f64) -> String {
    if x.is_finite() {
        let mut buf = ryu::Buffer::new();
        let s = buf.format_finite(x);
        s.strip_suffix(".0").unwrap_or(s).to_string()
    } else if x.is_nan() {
        "nan".into()
    } else if x > 0.0 {
        "inf".into()
    } else {
        "-inf".into()
    }
}

/// The canonical text of `canonical`. `summary` lines (e.g. counts and
/// topology) go into the header in the order given.
pub fn canonical_text(canonical: &Canonical, summary: &[(String, String)]) -> String {
    let t = &canonical.table;
    let mut out = String::with_capacity(48 * t.positions.len() + 24 * t.faces.len() + 256);
    out.push_str("chimesh-canon 1\n");
    for (key, value) in summary {
        let _ = writeln!(out, "{key}: {value}");
    }
    write_property_list(&mut out, "vertex", &t.vertex_columns);
    write_property_list(&mut out, "face", &t.face_columns);
    write_property_list(&mut out, "corner", &t.corner_columns);
    for note in &t.notes {
        let _ = writeln!(out, "note: {note}");
    }
    let _ = writeln!(out, "vertices {}", t.positions.len());
    for (i, p) in t.positions.iter().enumerate() {
        let _ = write!(
            out,
            "{} {} {}",
            float_text(p.x),
            float_text(p.y),
            float_text(p.z)
        );
        write_values(&mut out, &t.vertex_columns, i);
        out.push('\n');
    }
    let _ = writeln!(out, "faces {}", t.faces.len());
    for (i, face) in t.faces.iter().enumerate() {
        let mut first = true;
        for v in face {
            if !first {
                out.push(' ');
            }
            first = false;
            let _ = write!(out, "{v}");
        }
        write_values(&mut out, &t.face_columns, i);
        write_corner_values(
            &mut out,
            &t.corner_columns,
            t.faces.offsets()[i] as usize..t.faces.offsets()[i + 1] as usize,
        );
        out.push('\n');
    }
    out
}

fn write_property_list(out: &mut String, element: &str, columns: &[Column]) {
    if columns.is_empty() {
        return;
    }
    let list: Vec<String> = columns
        .iter()
        .map(|c| format!("{} ({})", c.name, c.type_name))
        .collect();
    let _ = writeln!(out, "{element} properties: {}", list.join(", "));
}

fn write_values(out: &mut String, columns: &[Column], i: usize) {
    if columns.is_empty() {
        return;
    }
    out.push_str(" |");
    for c in columns {
        out.push(' ');
        out.push_str(&c.values[i]);
    }
}

fn write_corner_values(out: &mut String, columns: &[Column], corners: std::ops::Range<usize>) {
    for c in columns {
        let _ = write!(out, " | {}:", c.name);
        for v in &c.values[corners.clone()] {
            out.push(' ');
            out.push_str(v);
        }
    }
}
