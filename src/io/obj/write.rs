//! The OBJ writer: comments, `mtllib`, `v` (with `w` or colour), `vt`,
//! `vn`, then faces, lines and points with the state statements in force,
//! then the statements kept verbatim. Floats are shortest-round-trip.

use super::{ObjData, ObjState, VertexColors, NO_INDEX};
use crate::huge;
use crate::io::attributes::{CornerPool, Scalar};
use crate::io::bridge::ObjOut;
use crate::io::Document;

pub(crate) fn write_obj(doc: &Document, data: &ObjOut<'_>) -> Vec<u8> {
    let obj: &ObjData = &data.obj;
    let mut w = Writer {
        f32_positions: data.f32_positions,
        out: huge::vec_with_capacity(doc.positions.len() * 40 + doc.faces.n_corners() * 10),
    };
    let (texcoord, normal) = (data.texcoord.as_deref(), data.normal.as_deref());
    for c in doc.comments.iter().chain(&obj.comments) {
        w.line(&["#", &c.replace(['\n', '\r'], " ")]);
    }
    for m in &obj.mtllibs {
        w.line(&["mtllib", m]);
    }
    w.vertices(doc);
    if let Some(t) = texcoord {
        w.pool(b"vt", t, &obj.texcoord_dims);
    }
    if let Some(n) = normal {
        w.pool(b"vn", n, &[]);
    }
    w.faces(doc, obj, [texcoord, normal]);
    w.lines(obj);
    for p in obj.points.iter() {
        w.keyword(b"p");
        p.iter().for_each(|&v| w.corner(v, NO_INDEX, NO_INDEX));
        w.end();
    }
    for s in obj.other.iter().chain(&obj.trailing) {
        w.line(&[s]);
    }
    if w.out.is_empty() {
        // An empty mesh: one blank line, because an empty file is refused
        // as a bad input (most often a failed or truncated write).
        w.end();
    }
    w.out
}

struct Writer {
    out: Vec<u8>,
    f32_positions: bool,
}

impl Writer {
    fn line(&mut self, words: &[&str]) {
        self.out.extend_from_slice(words.join(" ").as_bytes());
        self.out.push(b'\n');
    }

    fn keyword(&mut self, k: &[u8]) {
        self.out.extend_from_slice(k);
    }

    /// ` x`, shortest-round-trip: as an f32 when `f32s` says the value is
    /// one (checked, so that a value changed in memory keeps its digits).
    fn float(&mut self, x: f64, f32s: bool) {
        self.out.push(b' ');
        crate::io::number::write_shortest(&mut self.out, x, f32s);
    }

    fn end(&mut self) {
        self.out.push(b'\n');
    }

    fn index(&mut self, i: u32) {
        self.out
            .extend_from_slice(itoa::Buffer::new().format(u64::from(i) + 1).as_bytes());
    }

    fn corner(&mut self, v: u32, t: u32, n: u32) {
        self.out.push(b' ');
        self.index(v);
        if t != NO_INDEX || n != NO_INDEX {
            self.out.push(b'/');
        }
        if t != NO_INDEX {
            self.index(t);
        }
        if n != NO_INDEX {
            self.out.push(b'/');
            self.index(n);
        }
    }

    /// One `keyword` line per pool entry: its first `dims[r]` channels
    /// (every channel where `dims` says nothing), a `float` channel with
    /// the f32's shortest digits.
    fn pool(&mut self, keyword: &[u8], pool: &CornerPool, dims: &[u8]) {
        let width = pool.pool.len();
        for r in 0..pool.len() {
            self.keyword(keyword);
            let n = dims.get(r).map_or(width, |&d| usize::from(d).min(width));
            for c in &pool.pool[..n] {
                self.float(c.get_f64(r), c.scalar() == Scalar::F32);
            }
            self.end();
        }
    }

    fn vertices(&mut self, doc: &Document) {
        // `v x y z w`: the vertex property `w` (OBJ's own, or 4OFF's).
        let w = doc.attributes.vertex().and_then(|e| e.scalar("w"));
        let w_single = w.is_some_and(|c| c.scalar() == Scalar::F32);
        // `v x y z r g b [a]`: the table's colours, as the fractions read.
        let colors = VertexColors::of(doc);
        for (i, p) in doc.positions.iter().enumerate() {
            self.keyword(b"v");
            let position = self.f32_positions;
            p.to_array()
                .into_iter()
                .for_each(|x| self.float(x, position));
            let weight = w.filter(|c| i < c.len()).map(|c| c.get_f64(i));
            match (colors.as_ref().filter(|c| c.has(i)), weight) {
                (Some(c), _) => {
                    for k in 0..c.channels.len() {
                        self.float(c.fraction(k, i), false);
                    }
                }
                (None, Some(w)) if w != 1.0 => self.float(w, w_single),
                _ => {}
            }
            self.end();
        }
    }

    fn faces(&mut self, doc: &Document, obj: &ObjData, pools: [Option<&CornerPool>; 2]) {
        let mut state = ObjState::default();
        let at = |p: Option<&CornerPool>, k: usize| p.map_or(NO_INDEX, |p| p.at(k));
        // A face without corners has no OBJ form (`to_bytes` names them as dropped).
        let mut unused = obj.unused_states.iter().peekable();
        for (f, face) in doc.faces.iter().enumerate().filter(|(_, c)| !c.is_empty()) {
            while let Some((_, s)) = unused.next_if(|(at, _)| *at as usize <= f) {
                self.line(&[s]);
            }
            self.state(&mut state, obj, obj.face_states.get(f));
            self.keyword(b"f");
            let first = doc.faces.offsets()[f] as usize;
            for (k, &v) in face.iter().enumerate() {
                self.corner(v, at(pools[0], first + k), at(pools[1], first + k));
            }
            self.end();
        }
        for (_, s) in unused {
            self.line(&[s]);
        }
    }

    fn lines(&mut self, obj: &ObjData) {
        let mut state = ObjState::default();
        for (l, line) in obj.lines.iter().enumerate() {
            self.state(&mut state, obj, obj.line_states.get(l));
            self.keyword(b"l");
            let first = obj.lines.offsets()[l] as usize;
            for (k, &v) in line.iter().enumerate() {
                self.corner(
                    v,
                    obj.line_texcoords
                        .get(first + k)
                        .copied()
                        .unwrap_or(NO_INDEX),
                    NO_INDEX,
                );
            }
            self.end();
        }
    }

    /// Writes the statements that change `current` into state `id`.
    fn state(&mut self, current: &mut ObjState, obj: &ObjData, id: Option<&u32>) {
        let Some(next) = id.and_then(|&i| obj.states.get(i as usize)) else {
            return;
        };
        let fields = [
            ("o", &current.object, &next.object),
            ("g", &current.group, &next.group),
            ("s", &current.smoothing, &next.smoothing),
            ("usemtl", &current.material, &next.material),
        ];
        for (keyword, old, new) in fields {
            if let (true, Some(value)) = (old != new, new) {
                self.line(&[keyword, value]);
            }
        }
        *current = next.clone();
    }
}
