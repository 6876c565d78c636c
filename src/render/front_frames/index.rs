//! The frame files' names and the `index.html` that steps through them.

use std::fmt::Write as _;

/// Digits in frame file numbers; `index.html` builds the same names.
const FRAME_DIGITS: usize = 6;

/// The file name of frame `i` (from 0): `frame-000000.svg`, …
pub fn frame_file_name(i: usize) -> String {
    format!("frame-{i:0FRAME_DIGITS$}.svg")
}

/// A self-contained `index.html` (no external resources) that steps
/// through frames `0..n_frames` named by [`frame_file_name`], in the same
/// directory: buttons, a slider, ← / → / Home / End keys, space to play.
pub fn frames_index_html(n_frames: usize) -> String {
    let mut html = String::with_capacity(4096);
    html.push_str(INDEX_HEAD);
    let first = if n_frames == 0 {
        String::new()
    } else {
        frame_file_name(0)
    };
    let last = n_frames.saturating_sub(1);
    let _ = write!(
        html,
        "<div class=\"bar\">\n<button id=\"first\">⏮</button> <button id=\"prev\">◀</button> \
         <button id=\"play\">▶ play</button> <button id=\"next\">▶</button> <button id=\"last\">⏭</button>\n\
         <input id=\"slider\" type=\"range\" min=\"0\" max=\"{last}\" value=\"0\">\n\
         <span id=\"label\"></span>\n</div>\n<img id=\"frame\" src=\"{first}\" alt=\"frame\">\n\
         <script>\nconst N = {n_frames};\nconst DIGITS = {FRAME_DIGITS};\n"
    );
    html.push_str(INDEX_SCRIPT);
    html
}

/// The page's head and style; HTML, kept in a file of its own so that it
/// reads (and diffs) as HTML.
const INDEX_HEAD: &str = include_str!("index-head.html");

/// The player, after the two constants `frames_index_html` writes (`N`,
/// `DIGITS`); JavaScript, kept in a file of its own for the same reason.
const INDEX_SCRIPT: &str = include_str!("index.js");

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn index_names_frames_like_the_writer() {
        assert_eq!(frame_file_name(0), "frame-000000.svg");
        assert_eq!(frame_file_name(1234), "frame-001234.svg");
        let html = frames_index_html(5);
        assert!(html.contains("src=\"frame-000000.svg\""));
        assert!(html.contains("const N = 5;"));
        assert!(html.contains("const DIGITS = 6;"));
        assert!(html.contains("max=\"4\""));
        assert!(!html.contains("http"), "no external resources");
        assert!(frames_index_html(0).contains("const N = 0;"));
    }
}
