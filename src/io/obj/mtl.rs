//! The little of a `.mtl` material library that crosses to PLY: which
//! material shows which texture image (`newmtl`, `map_Kd`).

/// `(material, map_Kd file)` pairs in file order. `map_Kd` options
/// (`-s 1 1 1`, …) come before the file name, which is the last word.
pub(crate) fn diffuse_maps(text: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut material: Option<&str> = None;
    for line in text.lines().map(str::trim) {
        let (keyword, rest) = line.split_once(char::is_whitespace).unwrap_or((line, ""));
        match keyword {
            "newmtl" => material = Some(rest.trim()),
            "map_Kd" => {
                if let (Some(m), Some(file)) = (material, rest.split_whitespace().last()) {
                    out.push((m.to_string(), file.to_string()));
                }
            }
            _ => {}
        }
    }
    out
}

#[cfg(test)]
mod tests {
    #[test]
    fn options_before_the_file_name_are_skipped() {
        let maps = super::diffuse_maps(
            "newmtl a\nKd 1 1 1\nmap_Kd -s 2 2 1 a.png\n\nnewmtl b\nnewmtl c\n  map_Kd c.jpg\n",
        );
        assert_eq!(
            maps,
            [("a".into(), "a.png".into()), ("c".into(), "c.jpg".into())]
        );
    }
}
