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
    /// An empty list.
    pub fn new() -> Self {
        Self {
            offsets: vec![0],
            indices: Vec::new(),
        }
    }

    /// An empty list with room for `faces` faces of `corners` corners in all.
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
    ///
    /// ```
    /// let faces = chimesh::FaceList::from_triangles(&[[0, 1, 2], [0, 2, 3]]);
    /// assert_eq!((faces.len(), faces.n_corners()), (2, 6));
    /// assert_eq!(faces.face(1), [0, 2, 3]);
    /// assert_eq!(faces.offsets(), [0, 3, 6]);
    /// ```
    pub fn from_triangles(triangles: &[[u32; 3]]) -> Self {
        let mut list = Self::with_capacity(triangles.len(), 3 * triangles.len());
        for t in triangles {
            list.push(t);
        }
        list
    }

    /// Appends one face (any number of corners, empty too).
    pub fn push(&mut self, face: &[u32]) {
        self.indices.extend_from_slice(face);
        self.offsets.push(self.indices.len() as u32);
    }

    /// Number of faces.
    pub fn len(&self) -> usize {
        self.offsets.len() - 1
    }

    /// Whether there are no faces.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Total number of corners (sum of face degrees).
    pub fn n_corners(&self) -> usize {
        self.indices.len()
    }

    /// The vertex indices of face `i`.
    ///
    /// # Panics
    /// When `i` is not below [`FaceList::len`].
    pub fn face(&self, i: usize) -> &[u32] {
        &self.indices[self.offsets[i] as usize..self.offsets[i + 1] as usize]
    }

    /// The faces in order, each as its vertex indices.
    pub fn iter(&self) -> impl ExactSizeIterator<Item = &[u32]> + '_ {
        self.offsets
            .windows(2)
            .map(|w| &self.indices[w[0] as usize..w[1] as usize])
    }

    /// Face `i`'s corners are `indices()[offsets()[i]..offsets()[i + 1]]`; one more offset than faces, starting at 0.
    pub fn offsets(&self) -> &[u32] {
        &self.offsets
    }

    /// Every face's corners, face after face.
    pub fn indices(&self) -> &[u32] {
        &self.indices
    }

    /// The corners, to renumber vertices in place (the offsets stay).
    pub fn indices_mut(&mut self) -> &mut [u32] {
        &mut self.indices
    }
}
