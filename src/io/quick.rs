//! The text readers' quick paths (plain decimals, runs of plain OBJ and
//! ascii PLY records) only ever take input the general paths would read
//! the same way. In unit tests they can be switched off, so that tests can
//! check exactly that: the same document, or the same error, either way.

#[cfg(test)]
use std::cell::Cell;

#[cfg(test)]
thread_local! {
    static OFF: Cell<bool> = const { Cell::new(false) };
}

/// Whether the quick paths are taken (always, outside unit tests).
#[inline(always)]
pub(crate) fn enabled() -> bool {
    #[cfg(test)]
    {
        !OFF.with(Cell::get)
    }
    #[cfg(not(test))]
    {
        true
    }
}

/// Runs `f` with the quick paths switched off on this thread (back on
/// afterwards, even if `f` panics).
#[cfg(test)]
pub(crate) fn without<R>(f: impl FnOnce() -> R) -> R {
    struct On;
    impl Drop for On {
        fn drop(&mut self) {
            OFF.with(|off| off.set(false));
        }
    }
    OFF.with(|off| off.set(true));
    let _on = On;
    f()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::{obj::read_obj, ply::read_ply};
    use proptest::prelude::*;

    /// Reads `bytes` both ways; the results must print identically (Debug,
    /// so that NaN coordinates compare equal and errors compare by text).
    fn agree(read: fn(&[u8], &str) -> Result<crate::io::Document, crate::io::IoError>, b: &[u8]) {
        let quick = format!("{:?}", read(b, "t"));
        let general = format!("{:?}", without(|| read(b, "t")));
        assert_eq!(quick, general, "{:?}", String::from_utf8_lossy(b));
    }

    /// Numbers as writers print them, and near misses.
    fn number() -> impl Strategy<Value = String> {
        prop_oneof![
            4 => any::<u32>().prop_map(|b| ryu::Buffer::new().format(f32::from_bits(b)).to_string()),
            4 => any::<u32>().prop_map(|b| {
                ryu::Buffer::new().format(f64::from(f32::from_bits(b))).to_string()
            }),
            2 => any::<u64>().prop_map(|b| ryu::Buffer::new().format(f64::from_bits(b)).to_string()),
            2 => "-?[0-9]{1,21}(\\.[0-9]{0,21})?",
            1 => prop::sample::select(vec!["", "-", "+1", ".5", "1.", "1e5", "x", "0x1", "1,5"])
                .prop_map(String::from),
        ]
    }

    /// Indices as writers print them, and near misses.
    fn index() -> impl Strategy<Value = String> {
        prop_oneof![
            6 => (1u32..12).prop_map(|i| i.to_string()),
            1 => "[0-9]{1,11}",
            1 => prop::sample::select(vec!["0", "-1", "+2", "1/1", "1//1", "", "3.0", "01"])
                .prop_map(String::from),
        ]
    }

    fn separator() -> impl Strategy<Value = &'static str> {
        prop_oneof![8 => Just(" "), 1 => Just("  "), 1 => Just("\t")]
    }

    fn line_end() -> impl Strategy<Value = &'static str> {
        prop_oneof![8 => Just("\n"), 1 => Just("\r\n"), 1 => Just(" \n"), 1 => Just("\\\n"),
                    1 => Just("\r\r\n"), 1 => Just("\n\n")]
    }

    /// `n` values from `value`, each after a separator.
    fn fields(
        value: impl Strategy<Value = String>,
        n: std::ops::RangeInclusive<usize>,
    ) -> impl Strategy<Value = String> {
        prop::collection::vec((separator(), value), n)
            .prop_map(|v| v.into_iter().map(|(s, x)| format!("{s}{x}")).collect())
    }

    /// One byte replaced, inserted or removed at each of a few places.
    fn mutate(mut b: Vec<u8>, edits: &[(usize, u8, u8)]) -> Vec<u8> {
        for &(at, kind, byte) in edits {
            if b.is_empty() {
                break;
            }
            let at = at % b.len();
            match kind % 3 {
                0 => b[at] = byte,
                1 => b.insert(at, byte),
                _ => {
                    b.remove(at);
                }
            }
        }
        b
    }

    fn edits() -> impl Strategy<Value = Vec<(usize, u8, u8)>> {
        let byte = prop::sample::select(b" \t\r\n-+.e0123456789vf/#\\x".to_vec());
        prop::collection::vec((any::<usize>(), any::<u8>(), byte), 0..3)
    }

    fn obj_line() -> impl Strategy<Value = String> {
        let keyword = |k: &'static str| Just(k.to_string());
        (
            prop_oneof![
                5 => (keyword("v"), fields(number(), 2..=4)),
                5 => (keyword("f"), fields(index(), 0..=5)),
                1 => (keyword("vt"), fields(number(), 2..=2)),
                1 => (keyword("vn"), fields(number(), 3..=3)),
                1 => (keyword("g"), Just(" part".to_string())),
                1 => (keyword("# c"), Just(String::new())),
                1 => (keyword(""), Just(String::new())),
            ],
            line_end(),
        )
            .prop_map(|((k, rest), end)| format!("{k}{rest}{end}"))
    }

    fn ply_record(face: bool) -> impl Strategy<Value = String> {
        let body = if face {
            (
                prop_oneof![8 => Just("3".to_string()), 1 => (0u8..12).prop_map(|n| n.to_string())],
                fields(index(), 0..=5),
            )
                .prop_map(|(n, rest)| format!("{n}{rest}"))
                .boxed()
        } else {
            (number(), fields(number(), 1..=3))
                .prop_map(|(x, rest)| format!("{x}{rest}"))
                .boxed()
        };
        (body, line_end()).prop_map(|(b, end)| format!("{b}{end}"))
    }

    #[test]
    fn a_run_leaves_the_cursor_where_the_general_path_does() {
        // The face element's size check counts the bytes after the last
        // vertex record, its LF included: 3 bytes hold 2 one-value records.
        let header = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n\
                      property float y\nproperty float z\nelement face 2\n\
                      property list uchar int vertex_indices\nend_header\n";
        for body in [
            "1 2 3\n4 5 6\n3\n",
            "1 2 3\n4 5 6\n0\n0",
            "0 0 0\n1 1 1\n0\n0\n",
        ] {
            agree(read_ply, format!("{header}{body}").as_bytes());
        }
        let faces = format!("{header}0 0 0\n1 1 1\n3 0 1 1\n0\n");
        let ends = format!("{}x", faces.replace("element face 2", "element face 1"));
        agree(read_ply, ends.as_bytes());
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2048))]

        #[test]
        fn obj_quick_and_general_paths_agree(
            lines in prop::collection::vec(obj_line(), 1..12),
            edits in edits(),
        ) {
            agree(read_obj, &mutate(lines.concat().into_bytes(), &edits));
        }

        #[test]
        fn ascii_ply_quick_and_general_paths_agree(
            vertices in prop::collection::vec(ply_record(false), 1..6),
            faces in prop::collection::vec(ply_record(true), 1..6),
            types in prop::sample::select(vec![
                ("float", "uchar", "int"),
                ("double", "uint", "uint"),
                ("float", "uchar", "ushort"),
                ("int", "int", "int"),
            ]),
            edits in edits(),
        ) {
            let (coord, count, item) = types;
            let header = format!(
                "ply\nformat ascii 1.0\nelement vertex {}\nproperty {coord} x\n\
                 property {coord} y\nproperty {coord} z\nelement face {}\n\
                 property list {count} {item} vertex_indices\nend_header\n",
                vertices.len(),
                faces.len()
            );
            let body = mutate((vertices.concat() + &faces.concat()).into_bytes(), &edits);
            agree(read_ply, &[header.as_bytes(), &body].concat());
        }

        #[test]
        fn off_quick_and_general_paths_agree(
            keyword in prop::sample::select(vec!["OFF", "COFF", "NOFF", "STOFF", "4OFF"]),
            vertices in prop::collection::vec(off_record(false), 1..6),
            faces in prop::collection::vec(off_record(true), 1..6),
            edits in edits(),
        ) {
            let header = format!("{keyword}\n{} {} 0\n", vertices.len(), faces.len());
            let body = mutate((vertices.concat() + &faces.concat()).into_bytes(), &edits);
            agree(read_off, &[header.as_bytes(), &body].concat());
        }
    }

    fn read_off(b: &[u8], file: &str) -> Result<crate::io::Document, crate::io::IoError> {
        crate::io::off::read_off_with(b, file, &crate::io::ReadOptions::default())
    }

    /// An OFF vertex record (3 to 9 numbers: any header's values, or
    /// colour ones) or face record (a degree, indices, maybe a colour),
    /// with blanks, comments and line ends as files have them.
    fn off_record(face: bool) -> impl Strategy<Value = String> {
        let body = if face {
            (
                prop_oneof![8 => Just("3".to_string()), 1 => (0u8..6).prop_map(|n| n.to_string())],
                fields(index(), 0..=4),
                prop_oneof![4 => Just(String::new()), 1 => fields(number(), 1..=4)],
            )
                .prop_map(|(n, rest, colour)| format!("{n}{rest}{colour}"))
                .boxed()
        } else {
            (number(), fields(number(), 2..=8))
                .prop_map(|(x, rest)| format!("{x}{rest}"))
                .boxed()
        };
        let comment = prop_oneof![6 => Just(""), 1 => Just(" # note"), 1 => Just("#")];
        (body, comment, line_end()).prop_map(|(b, c, end)| format!("{b}{c}{end}"))
    }
}
