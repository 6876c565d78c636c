//! A polygon soup: faces as runs of vertex indices, the form files and
//! builders exchange.

/// Faces of any degree stored flat: face `i` is
/// `indices[offsets[i]..offsets[i + 1]]`. `offsets` always starts with 0.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FaceList {
    offsets: Vec<u32>,
    indices: Vec<u32>,
}

impl Default for FaceList {
    fn default() -> Self {
        Self::new()
    }
}

impl FaceList {
    pub fn new() -> Self {
        Self {
            offsets: vec![0],
            indices: Vec::new(),
        }
    }

    pub fn with_capacity(faces: usize, corners: usize) -> Self {
        let mut offsets = Vec::with_capacity(faces + 1);
        offsets.push(0);
        Self {
            offsets,
            indices: Vec::with_capacity(corners),
        }
    }

    /// Builds a list from flat parts.
    ///
    /// # Errors
    /// When `offsets` does not start at 0, decreases, or does not end at `indices.len()`.
    pub fn from_parts(offsets: Vec<u32>, indices: Vec<u32>) -> Result<Self, &'static str> {
        if offsets.first() != Some(&0) {
            return Err("offsets must start with 0");
        }
        if offsets.windows(2).any(|w| w[0] > w[1]) {
            return Err("offsets must not decrease");
        }
        if offsets.last().copied() != Some(indices.len() as u32) {
            return Err("the last offset must equal the number of indices");
        }
        Ok(Self { offsets, indices })
    }

    /// Triangles, three indices each.
    pub fn from_triangles(triangles: &[[u32; 3]]) -> Self {
        let mut list = Self::with_capacity(triangles.len(), 3 * triangles.len());
        for t in triangles {
            list.push(t);
        }
        list
    }

    pub fn push(&mut self, face: &[u32]) {
        self.indices.extend_from_slice(face);
        self.offsets.push(self.indices.len() as u32);
    }

    /// Number of faces.
    pub fn len(&self) -> usize {
        self.offsets.len() - 1
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Total number of corners (sum of face degrees).
    pub fn n_corners(&self) -> usize {
        self.indices.len()
    }

    pub fn face(&self, i: usize) -> &[u32] {
        &self.indices[self.offsets[i] as usize..self.offsets[i + 1] as usize]
    }

    pub fn iter(&self) -> impl ExactSizeIterator<Item = &[u32]> + '_ {
        self.offsets
            .windows(2)
            .map(|w| &self.indices[w[0] as usize..w[1] as usize])
    }

    pub fn offsets(&self) -> &[u32] {
        &self.offsets
    }

    pub fn indices(&self) -> &[u32] {
        &self.indices
    }

    pub fn indices_mut(&mut self) -> &mut [u32] {
        &mut self.indices
    }
}
