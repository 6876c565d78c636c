//! The shortest-edge-first queue: FIFO buckets keyed by (length bin,
//! failure count), the lowest key first. Within a bucket edges leave in
//! the order they came, which for the front's new edges is their age (ids
//! grow); a binary heap over (key, id) gave the same order at 13 levels of
//! sifting per pop, where a layer of the front only ever touches two or
//! three buckets.

use std::collections::{BTreeMap, VecDeque};

#[derive(Default)]
pub(crate) struct EdgeQueue {
    buckets: BTreeMap<u32, VecDeque<u32>>,
}

impl EdgeQueue {
    pub(crate) fn push(&mut self, key: u32, edge: u32) {
        self.buckets.entry(key).or_default().push_back(edge);
    }

    /// The oldest edge of the lowest bucket, with its key.
    pub(crate) fn pop(&mut self) -> Option<(u32, u32)> {
        let mut first = self.buckets.first_entry()?;
        let key = *first.key();
        let edge = first.get_mut().pop_front();
        if first.get().is_empty() {
            first.remove();
        }
        edge.map(|e| (key, e))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lowest_key_first_then_first_in_first_out() {
        let mut q = EdgeQueue::default();
        for (key, e) in [(5, 10), (3, 11), (5, 12), (3, 13), (9, 1)] {
            q.push(key, e);
        }
        let order: Vec<_> = std::iter::from_fn(|| q.pop()).collect();
        assert_eq!(order, vec![(3, 11), (3, 13), (5, 10), (5, 12), (9, 1)]);
    }
}
