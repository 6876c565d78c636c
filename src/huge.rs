//! Large output buffers on transparent huge pages.
//!
//! Reading a 2-million-triangle file fills ~56 MB of fresh memory; touched
//! 4 KiB page by page, the page faults (and their cgroup accounting) cost
//! more than decoding the file. One fault per 2 MiB page removes nearly all
//! of that. The advice changes no semantics: where huge pages are disabled
//! or unavailable the kernel ignores it.

/// Below this, huge pages cannot help (a huge page is 2 MiB).
const HUGE: usize = 2 << 20;

/// An empty vector with room for `n` values, its memory advised to be
/// backed by huge pages when it is large.
pub(crate) fn vec_with_capacity<T>(n: usize) -> Vec<T> {
    let v: Vec<T> = Vec::with_capacity(n);
    advise(v.as_ptr().cast(), v.capacity() * std::mem::size_of::<T>());
    v
}

#[cfg(target_os = "linux")]
fn advise(start: *const u8, len: usize) {
    if len < 2 * HUGE {
        return;
    }
    // madvise needs a page-aligned start; the advice covers whole huge pages.
    let first = (start as usize).div_ceil(HUGE) * HUGE;
    let end = (start as usize + len) / HUGE * HUGE;
    if end > first {
        // SAFETY: [first, end) lies inside the vector's allocation, and
        // MADV_HUGEPAGE only changes how the kernel backs those pages.
        unsafe {
            libc::madvise(first as *mut libc::c_void, end - first, libc::MADV_HUGEPAGE);
        }
    }
}

#[cfg(not(target_os = "linux"))]
fn advise(_start: *const u8, _len: usize) {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gives_an_empty_vector_with_the_capacity() {
        let v: Vec<u64> = vec_with_capacity(3 << 20);
        assert!(v.is_empty() && v.capacity() >= 3 << 20);
        let v: Vec<u8> = vec_with_capacity(5);
        assert!(v.capacity() >= 5);
    }
}
