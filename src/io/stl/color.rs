//! Facet colours in the binary attribute field.
//!
//! Two conventions pack a 15-bit colour (5 bits a channel) into the field:
//!
//! - **Materialise Magics**, recognised as MeshLab recognises it: the header
//!   holds both `COLOR=` (followed by four bytes, the whole part's red,
//!   green, blue and alpha) and `MATERIAL=`. Bits 0–4 are red, 5–9 green,
//!   10–14 blue ("BGR" read from the high bits down). Magics' own rule is
//!   that bit 15 *set* means "the part's colour", but MeshLab sets bit 15 on
//!   every facet it colours; so a facet takes the part colour only when
//!   bit 15 is set and its colour bits are all zero (`0x8000`), and its own
//!   colour otherwise.
//! - **VisCAM / SolidView**, used otherwise when some facet's bit 15 is set:
//!   bits 10–14 are red, 5–9 green, 0–4 blue; bit 15 *set* means the facet
//!   has that colour, clear that it has none.
//!
//! A file whose attributes are all zero has no colours, whatever its header
//! says (MeshLab writes the Materialise header even when it saves no
//! colour), and neither does ASCII. A 5-bit channel `v` becomes the 8-bit
//! `v << 3 | v >> 2`, so 0 and 31 map to 0 and 255. Whatever the
//! convention, [`StlData::attributes`] keeps the raw `u16`, and writers
//! write it back unchanged.

use super::StlData;

/// Which convention the colours were decoded by.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorConvention {
    /// With the header's part colour (red, green, blue, alpha).
    Materialise {
        /// The header's part colour.
        part: [u8; 4],
    },
    /// VisCAM: bit 15 set marks a coloured facet, 5 bits per channel.
    VisCam,
}

/// One colour per facet (`None` for a facet without one), and how they
/// were decoded.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FacetColors {
    /// How they were decoded.
    pub convention: ColorConvention,
    /// One per facet, 8 bits per channel.
    pub colours: Vec<Option<[u8; 3]>>,
}

const VALID: u16 = 1 << 15;

/// The facet colours of a binary file, by the convention its header and
/// attributes indicate (see the module docs); `None` when it has none.
pub fn facet_colors(data: &StlData) -> Option<FacetColors> {
    let attributes = &data.attributes;
    if attributes.iter().all(|&a| a == 0) {
        return None;
    }
    if let Some(part) = data.header.as_ref().and_then(materialise_color) {
        let colour = |a: u16| {
            if a == VALID {
                rgb(part)
            } else {
                channels(a, 0, 10)
            }
        };
        return Some(FacetColors {
            convention: ColorConvention::Materialise { part },
            colours: attributes.iter().map(|&a| Some(colour(a))).collect(),
        });
    }
    if !attributes.iter().any(|&a| a & VALID != 0) {
        return None;
    }
    let colours = attributes
        .iter()
        .map(|&a| (a & VALID != 0).then(|| channels(a, 10, 0)))
        .collect();
    Some(FacetColors {
        convention: ColorConvention::VisCam,
        colours,
    })
}

fn rgb(c: [u8; 4]) -> [u8; 3] {
    [c[0], c[1], c[2]]
}

/// The four bytes after `COLOR=` in a header that also holds `MATERIAL=`.
fn materialise_color(header: &[u8; 80]) -> Option<[u8; 4]> {
    let find = |tag: &[u8]| header.windows(tag.len()).position(|w| w == tag);
    find(b"MATERIAL=")?;
    let at = find(b"COLOR=")? + b"COLOR=".len();
    let c = header.get(at..at + 4)?;
    Some([c[0], c[1], c[2], c[3]])
}

/// Red at bit `red`, green at 5, blue at bit `blue`, each widened to 8 bits.
fn channels(a: u16, red: u32, blue: u32) -> [u8; 3] {
    let widen = |shift: u32| {
        let v = ((a >> shift) & 31) as u8;
        v << 3 | v >> 2
    };
    [widen(red), widen(5), widen(blue)]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::stl::{Solid, StlEncoding};

    fn data(header: &[u8], attributes: Vec<u16>) -> StlData {
        let mut h = [b' '; 80];
        h[..header.len()].copy_from_slice(header);
        StlData {
            header: Some(h),
            encoding: StlEncoding::Binary,
            corners: vec![[0.0; 3]; 3 * attributes.len()],
            normals: vec![[0.0; 3]; attributes.len()],
            solids: vec![Solid::default()],
            attributes,
            warnings: Vec::new(),
        }
    }

    #[test]
    fn viscam_is_red_high_valid_when_bit_15_is_set() {
        let red = VALID | 31 << 10;
        let teal = VALID | 16 << 5 | 31;
        let d = data(b"plain", vec![red, teal, 31 << 10]);
        let c = facet_colors(&d).unwrap();
        assert_eq!(c.convention, ColorConvention::VisCam);
        assert_eq!(c.colours, [Some([255, 0, 0]), Some([0, 132, 255]), None]);
    }

    #[test]
    fn materialise_is_red_low_and_a_bare_bit_15_means_the_part_colour() {
        let mut header = b"COLOR=".to_vec();
        header.extend_from_slice(&[10, 20, 30, 255]);
        header.extend_from_slice(b",MATERIAL=");
        let d = data(&header, vec![31, 31 << 10, VALID, VALID | 31 << 5]);
        let c = facet_colors(&d).unwrap();
        let part = [10, 20, 30, 255];
        assert_eq!(c.convention, ColorConvention::Materialise { part });
        let expected = [[255, 0, 0], [0, 0, 255], [10, 20, 30], [0, 255, 0]];
        assert_eq!(c.colours, expected.map(Some));
        // Without `MATERIAL=` the header is not Materialise's.
        let d = data(b"COLOR=abcd", vec![VALID | 31]);
        let c = facet_colors(&d).unwrap();
        assert_eq!(c.convention, ColorConvention::VisCam);
    }

    #[test]
    fn no_valid_bit_and_no_header_tag_means_no_colours() {
        assert_eq!(facet_colors(&data(b"solid x", vec![0, 1234])), None);
        assert_eq!(
            facet_colors(&data(b"COLOR=abcdMATERIAL=", vec![0, 0])),
            None
        );
        let mut ascii = data(b"", vec![]);
        ascii.header = None;
        assert_eq!(facet_colors(&ascii), None);
    }

    #[test]
    fn a_tag_at_the_very_end_has_no_colour_bytes() {
        let mut d = data(b"", vec![VALID]);
        let h = d.header.as_mut().unwrap();
        h[..9].copy_from_slice(b"MATERIAL=");
        h[74..80].copy_from_slice(b"COLOR=");
        assert_eq!(
            facet_colors(&d).unwrap().convention,
            ColorConvention::VisCam
        );
    }
}
