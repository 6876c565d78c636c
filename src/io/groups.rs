//! Named face groups, whichever format named them: STL's solids and
//! OBJ's `g`. STL fills [`Document::groups`]; an OBJ file's `g` stays in
//! its state table (OBJ interleaves `o`, `g`, `s` and `usemtl`, and its
//! writer puts them back as they were); [`FaceGroups::of`] reads either,
//! so that STL → OBJ gives `g NAME`, OBJ → ASCII STL a `solid NAME` block
//! per run of faces, and `canon` one `group` column for both.

use std::borrow::Cow;
use std::ops::Range;

use super::attributes::NO_INDEX;
use super::Document;

/// Faces by group name.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct FaceGroups {
    /// The distinct names, in order of first use.
    pub names: Vec<String>,
    /// Per face: index into `names`, or [`NO_INDEX`] for a face in no
    /// group; empty when no face is in one.
    pub of_face: Vec<u32>,
}

impl FaceGroups {
    /// Whether no face is in a group.
    pub fn is_empty(&self) -> bool {
        self.of_face.is_empty()
    }

    /// The group of face `f`.
    pub fn name(&self, f: usize) -> Option<&str> {
        let g = *self.of_face.get(f)?;
        self.names.get(g as usize).map(String::as_str)
    }

    /// The groups of per-face names (equal names are one group).
    pub fn from_names<'a>(names: impl Iterator<Item = Option<&'a str>>) -> FaceGroups {
        let mut out = FaceGroups::default();
        let mut any = false;
        for name in names {
            let id = name.map_or(NO_INDEX, |n| {
                any = true;
                match out.names.iter().position(|m| m == n) {
                    Some(i) => i as u32,
                    None => {
                        out.names.push(n.to_string());
                        out.names.len() as u32 - 1
                    }
                }
            });
            out.of_face.push(id);
        }
        if !any {
            out = FaceGroups::default();
        }
        out
    }

    /// The runs of consecutive faces among `faces` (face indices, in
    /// order) with one group: the group's name and the run's positions in
    /// `faces`.
    pub fn runs(&self, faces: &[usize]) -> Vec<(Option<&str>, Range<u32>)> {
        let mut out: Vec<(Option<&str>, Range<u32>)> = Vec::new();
        for (k, &f) in faces.iter().enumerate() {
            let name = self.name(f);
            match out.last_mut() {
                Some((last, range)) if *last == name => range.end = k as u32 + 1,
                _ => out.push((name, k as u32..k as u32 + 1)),
            }
        }
        out
    }

    /// `2 face groups (`a`, `b`)`: how reports name them.
    pub fn describe(&self) -> String {
        let names: Vec<String> = self.names.iter().map(|n| format!("`{n}`")).collect();
        let s = if names.len() == 1 { "" } else { "s" };
        format!("{} face group{s} ({})", names.len(), names.join(", "))
    }

    /// The groups of `doc`: its own ([`Document::groups`]), else the `g`
    /// of its OBJ faces' states.
    pub fn of(doc: &Document) -> Cow<'_, FaceGroups> {
        if !doc.groups.is_empty() {
            return Cow::Borrowed(&doc.groups);
        }
        let obj = &doc.extras.obj;
        let group = |&s: &u32| obj.states.get(s as usize)?.group.as_deref();
        Cow::Owned(FaceGroups::from_names(obj.face_states.iter().map(group)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_names_share_a_group_and_runs_follow_the_faces() {
        let g =
            FaceGroups::from_names([Some("a"), Some("a"), None, Some("b"), Some("a")].into_iter());
        assert_eq!(g.names, ["a", "b"]);
        assert_eq!(g.of_face, [0, 0, NO_INDEX, 1, 0]);
        assert_eq!(
            g.runs(&[0, 1, 2, 3, 4]),
            [
                (Some("a"), 0..2),
                (None, 2..3),
                (Some("b"), 3..4),
                (Some("a"), 4..5)
            ]
        );
        // Runs over the faces kept (a writer skipping face 2).
        assert_eq!(g.runs(&[0, 1, 3]), [(Some("a"), 0..2), (Some("b"), 2..3)]);
        assert!(FaceGroups::from_names([None, None].into_iter()).is_empty());
        assert_eq!(g.describe(), "2 face groups (`a`, `b`)");
        let one = FaceGroups::from_names([Some("x")].into_iter());
        assert_eq!(one.describe(), "1 face group (`x`)");
    }
}
