//! `--split-vertices`: PLY holds one normal and one texture coordinate per
//! vertex; an OBJ vertex whose corners use several (flat shading, a UV
//! seam) is copied once per distinct (normal, texture coordinate) pair, so
//! that nothing is dropped. The copies change the topology (a seam becomes
//! a cut), which is why this is asked for, never the default.
//!
//! Deterministic and linear: vertices stay in order, each followed by its
//! copies in the order their pairs are first used by a face corner.

use std::collections::HashMap;

use super::attributes::{Column, Element, PropertyData, Semantic};
use super::obj::NO_INDEX;
use super::Document;
use crate::FaceList;

/// Where each corner and each vertex goes in the split document.
struct Plan {
    /// Per old vertex: the first new id (its copies follow).
    base: Vec<u32>,
    /// Per corner: which copy of its vertex it uses (0 = the first).
    copy: Vec<u32>,
}

impl Plan {
    fn new_count(&self) -> usize {
        self.base.last().map_or(0, |&b| b as usize)
    }
}

/// Equal values compare by id: each normal or texture coordinate maps to
/// the first one with the same bits (`NO_INDEX` stays itself).
fn value_ids<T, K: std::hash::Hash + Eq>(
    refs: &[u32],
    values: &[T],
    key: impl Fn(&T) -> K,
) -> Vec<u32> {
    let mut first: HashMap<K, u32> = HashMap::with_capacity(values.len());
    let ids: Vec<u32> = values
        .iter()
        .enumerate()
        .map(|(i, v)| *first.entry(key(v)).or_insert(i as u32))
        .collect();
    refs.iter()
        .map(|&r| ids.get(r as usize).copied().unwrap_or(NO_INDEX))
        .collect()
}

/// [`value_ids`] of the per-corner pool of meaning `s`, by its first
/// `channels` channels (a texture coordinate's `w` does not split).
fn pool_ids(doc: &Document, s: Semantic, channels: usize) -> Vec<u32> {
    let Some(pool) = doc.attributes.corner(s) else {
        return Vec::new();
    };
    let entries: Vec<u32> = (0..pool.len() as u32).collect();
    value_ids(&pool.index, &entries, |&r| {
        let bits = |k: usize| pool.value(r, k).map_or(0, f64::to_bits);
        [bits(0), bits(1), if channels > 2 { bits(2) } else { 0 }]
    })
}

fn plan(doc: &Document) -> Plan {
    let corners = doc.faces.n_corners();
    let normal = pool_ids(doc, Semantic::Normal, 3);
    let uv = pool_ids(doc, Semantic::Texcoord, 2);
    let at = |ids: &[u32], c: usize| ids.get(c).copied().unwrap_or(NO_INDEX);
    let mut copies = vec![0u32; doc.positions.len()];
    let mut seen: HashMap<(u32, u32, u32), u32> = HashMap::new();
    let copy: Vec<u32> = (0..corners)
        .map(|c| {
            let v = doc.faces.indices()[c];
            let n = &mut copies[v as usize];
            *seen
                .entry((v, at(&normal, c), at(&uv, c)))
                .or_insert_with(|| {
                    *n += 1;
                    *n - 1
                })
        })
        .collect();
    let mut base = Vec::with_capacity(copies.len() + 1);
    base.push(0u32);
    for &n in &copies {
        // An unused vertex keeps its one copy.
        base.push(base[base.len() - 1] + n.max(1));
    }
    Plan { base, copy }
}

/// How many vertices `split_vertices` would copy (those whose corners use
/// more than one normal/texture-coordinate pair).
pub fn vertices_to_split(doc: &Document) -> usize {
    let used = |s| {
        doc.attributes
            .corner(s)
            .is_some_and(|p| !p.index.is_empty())
    };
    if !used(Semantic::Normal) && !used(Semantic::Texcoord) {
        return 0;
    }
    let p = plan(doc);
    p.base.windows(2).filter(|w| w[1] - w[0] > 1).count()
}

/// `doc` with every vertex copied once per distinct (normal, texture
/// coordinate) pair its corners use; per-vertex data is copied along,
/// lines, points and PLY `edge` elements keep the first copy. Faces keep
/// their order and corners. The caller has refused out-of-range corners.
pub fn split_vertices(doc: &Document) -> Document {
    if vertices_to_split(doc) == 0 {
        return doc.clone();
    }
    let p = plan(doc);
    // Old vertex of each new vertex, in new order.
    let source: Vec<usize> = p
        .base
        .windows(2)
        .enumerate()
        .flat_map(|(v, w)| std::iter::repeat_n(v, (w[1] - w[0]) as usize))
        .collect();
    debug_assert_eq!(source.len(), p.new_count());
    let mut out = doc.clone();
    out.positions = source.iter().map(|&v| doc.positions[v]).collect();
    let indices: Vec<u32> = doc
        .faces
        .indices()
        .iter()
        .zip(&p.copy)
        .map(|(&v, &k)| p.base[v as usize] + k)
        .collect();
    out.faces = FaceList::from_parts(doc.faces.offsets().to_vec(), indices)
        .expect("same offsets as a valid face list");
    let obj = &mut out.extras.obj;
    if !obj.colored.is_empty() {
        obj.colored = source.iter().map(|&v| doc.extras.obj.colored[v]).collect();
    }
    let first = |list: &FaceList| {
        let idx = list.indices().iter().map(|&v| p.base[v as usize]).collect();
        FaceList::from_parts(list.offsets().to_vec(), idx).expect("same offsets")
    };
    obj.lines = first(&doc.extras.obj.lines);
    obj.points = first(&doc.extras.obj.points);
    for e in &mut out.attributes.elements {
        split_element(e, &source, &p.base);
    }
    out
}

/// The vertex element's columns follow the copies; an `edge` element's
/// vertex1/vertex2 name the first copy.
fn split_element(e: &mut Element, source: &[usize], base: &[u32]) {
    if e.holds_positions() {
        for prop in &mut e.properties {
            match &mut prop.data {
                PropertyData::Scalar(c) => *c = c.gather(source.iter().copied()),
                PropertyData::List { offsets, values } => {
                    let picks: Vec<usize> = source
                        .iter()
                        .flat_map(|&v| offsets[v] as usize..offsets[v + 1] as usize)
                        .collect();
                    let mut new_offsets = vec![0u32];
                    for &v in source {
                        let len = offsets[v + 1] - offsets[v];
                        new_offsets.push(new_offsets[new_offsets.len() - 1] + len);
                    }
                    *values = values.gather(picks.into_iter());
                    *offsets = new_offsets;
                }
                PropertyData::Position(_) | PropertyData::FaceIndices | PropertyData::Corner(_) => {
                }
            }
        }
    } else if e.name == "edge" {
        for prop in &mut e.properties {
            if let (true, PropertyData::Scalar(c)) = (
                prop.name == "vertex1" || prop.name == "vertex2",
                &mut prop.data,
            ) {
                let mut moved = Column::with_capacity(c.scalar(), c.len());
                for i in 0..c.len() {
                    let v = c.get_f64(i);
                    let to = base
                        .get(v as usize)
                        .filter(|_| v >= 0.0)
                        .map_or(v, |&b| f64::from(b));
                    moved.push_f64(to);
                }
                *c = moved;
            }
        }
    }
}
