//! Atomic file output: a failed write never leaves a partial file or
//! clobbers the previous one.
//!
//! What `path` names decides how: a regular file (or nothing) is replaced
//! by a temporary file renamed over it; a symbolic link is followed, so that
//! its target is replaced and the link kept; a FIFO or a device (a pipe
//! behind `/dev/stdout`, `/dev/null`) cannot be replaced without breaking
//! whoever holds it open, so it is written in place.

use std::fs;
use std::io::Write;
use std::os::unix::fs::FileTypeExt;
use std::path::{Path, PathBuf};

use super::IoError;

/// Links followed before giving up (the kernel's own limit is 40).
const MAX_LINKS: usize = 40;

/// Writes `bytes` to `path`: into a temporary file in the directory of the
/// file `path` resolves to, flushed to disk and renamed over it (atomic on
/// one file system, which is why the temporary file lives next to the
/// target), or straight into `path` when it is a FIFO or a device. Before
/// writing, temporary files a killed chimesh left for the same target are
/// removed.
///
/// # Errors
/// [`IoError::Write`] when the directory is not writable or the disk is full;
/// the temporary file is removed and the target is untouched.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), IoError> {
    let err = |source| IoError::Write {
        file: path.display().to_string(),
        source,
    };
    if is_stream(path) {
        return write_in_place(path, bytes).map_err(err);
    }
    let target = resolve_links(path).map_err(err)?;
    remove_stale_temps(&target);
    let tmp = temp_path(&target);
    let result = (|| {
        let mut file = fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&tmp)?;
        file.write_all(bytes)?;
        file.sync_all()?;
        fs::rename(&tmp, &target)
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result.map_err(err)
}

/// Whether `path` (links followed) is a FIFO, a socket or a device.
pub(crate) fn is_stream(path: &Path) -> bool {
    fs::metadata(path).is_ok_and(|m| {
        let t = m.file_type();
        t.is_fifo() || t.is_char_device() || t.is_block_device() || t.is_socket()
    })
}

/// Opens without creating or truncating (a device has no length, and a
/// FIFO's reader must see every byte); no fsync, which pipes refuse.
fn write_in_place(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    fs::OpenOptions::new()
        .write(true)
        .open(path)?
        .write_all(bytes)
}

/// The path at the end of `path`'s chain of symbolic links (itself when it
/// is not a link); the last may not exist yet, as for a dangling link.
fn resolve_links(path: &Path) -> std::io::Result<PathBuf> {
    let mut at = path.to_path_buf();
    for _ in 0..MAX_LINKS {
        match fs::symlink_metadata(&at) {
            Ok(m) if m.file_type().is_symlink() => {
                let next = fs::read_link(&at)?;
                // A relative target is relative to the link's directory.
                at = match at.parent() {
                    Some(dir) if next.is_relative() => dir.join(next),
                    _ => next,
                };
            }
            _ => return Ok(at),
        }
    }
    Err(std::io::Error::other(format!(
        "more than {MAX_LINKS} symbolic links"
    )))
}

/// `dir/.name.chimesh-PID-N.tmp`: hidden, unique per process and call.
fn temp_path(path: &Path) -> PathBuf {
    use std::sync::atomic::{AtomicU64, Ordering};
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let (dir, name) = dir_and_name(path);
    dir.join(format!(".{name}.chimesh-{}-{n}.tmp", std::process::id()))
}

fn dir_and_name(path: &Path) -> (PathBuf, String) {
    let name = path
        .file_name()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    (dir, name)
}

/// Removes `path`'s temporary files whose writer is gone (killed mid-write:
/// nothing else leaves one). A live writer's file is left alone; so is one
/// whose PID a new process has taken, which is harmless.
fn remove_stale_temps(path: &Path) {
    let (dir, name) = dir_and_name(path);
    let prefix = format!(".{name}.chimesh-");
    let Ok(entries) = fs::read_dir(&dir) else {
        return;
    };
    for entry in entries.flatten() {
        let file = entry.file_name();
        let pid = file
            .to_str()
            .and_then(|f| f.strip_prefix(&prefix))
            .and_then(|rest| rest.strip_suffix(".tmp"))
            .and_then(|rest| rest.split_once('-'))
            .filter(|(_, n)| n.bytes().all(|b| b.is_ascii_digit()))
            .and_then(|(pid, _)| pid.parse::<i32>().ok());
        if pid.is_some_and(|p| p > 0 && !process_alive(p)) {
            let _ = fs::remove_file(entry.path());
        }
    }
}

/// `kill(pid, 0)`: only ESRCH means there is no such process (EPERM means
/// it exists but belongs to someone else).
fn process_alive(pid: i32) -> bool {
    // SAFETY: signal 0 only checks that the process exists; nothing is sent.
    let r = unsafe { libc::kill(pid, 0) };
    r == 0 || std::io::Error::last_os_error().raw_os_error() != Some(libc::ESRCH)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn replaces_existing_file_and_leaves_no_temp() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.txt");
        fs::write(&path, b"old").unwrap();
        write_atomic(&path, b"new").unwrap();
        assert_eq!(fs::read(&path).unwrap(), b"new");
        assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 1);
    }

    #[test]
    fn a_symlink_is_kept_and_its_target_written() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("real.ply");
        fs::write(&target, b"old").unwrap();
        // link2 -> link1 -> real.ply, both relative.
        std::os::unix::fs::symlink("real.ply", dir.path().join("link1")).unwrap();
        std::os::unix::fs::symlink("link1", dir.path().join("link2")).unwrap();
        write_atomic(&dir.path().join("link2"), b"new").unwrap();
        assert_eq!(fs::read(&target).unwrap(), b"new");
        for link in ["link1", "link2"] {
            let meta = fs::symlink_metadata(dir.path().join(link)).unwrap();
            assert!(meta.file_type().is_symlink(), "{link} was replaced");
        }
        // A dangling link: its target is created, the link kept.
        let sub = dir.path().join("sub");
        fs::create_dir(&sub).unwrap();
        std::os::unix::fs::symlink("sub/made.ply", dir.path().join("dangling")).unwrap();
        write_atomic(&dir.path().join("dangling"), b"made").unwrap();
        assert_eq!(fs::read(sub.join("made.ply")).unwrap(), b"made");
        assert!(fs::symlink_metadata(dir.path().join("dangling"))
            .unwrap()
            .file_type()
            .is_symlink());
        assert_eq!(fs::read_dir(&sub).unwrap().count(), 1, "no temp file left");
    }

    #[test]
    fn a_fifo_receives_the_bytes_and_stays_a_fifo() {
        use std::os::unix::fs::FileTypeExt;
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("pipe.ply");
        let c = std::ffi::CString::new(fifo.as_os_str().as_encoded_bytes()).unwrap();
        // SAFETY: `c` is a valid NUL-terminated path for the call's duration.
        assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
        let reader = {
            let fifo = fifo.clone();
            std::thread::spawn(move || fs::read(fifo).unwrap())
        };
        write_atomic(&fifo, b"through the pipe").unwrap();
        assert_eq!(reader.join().unwrap(), b"through the pipe");
        assert!(fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo());
        assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 1);
    }

    #[test]
    fn a_character_device_is_written_in_place() {
        use std::os::unix::fs::FileTypeExt;
        // Through a link in a scratch directory, so that a broken
        // implementation replaces the link there, never /dev/null itself.
        let dir = tempfile::tempdir().unwrap();
        let link = dir.path().join("null.ply");
        std::os::unix::fs::symlink("/dev/null", &link).unwrap();
        write_atomic(&link, b"gone").unwrap();
        assert!(fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink());
        assert!(fs::metadata("/dev/null")
            .unwrap()
            .file_type()
            .is_char_device());
        assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 1);
    }

    #[test]
    fn stale_temp_files_of_dead_processes_are_removed() {
        let dir = tempfile::tempdir().unwrap();
        let mut child = std::process::Command::new("true").spawn().unwrap();
        let dead = child.id();
        child.wait().unwrap();
        let live = std::process::id();
        let stale = dir.path().join(format!(".out.ply.chimesh-{dead}-0.tmp"));
        let busy = dir
            .path()
            .join(format!(".out.ply.chimesh-{live}-999999.tmp"));
        let other = dir.path().join(format!(".other.ply.chimesh-{dead}-0.tmp"));
        for p in [&stale, &busy, &other] {
            fs::write(p, b"partial").unwrap();
        }
        write_atomic(&dir.path().join("out.ply"), b"done").unwrap();
        assert!(!stale.exists(), "a dead writer's temp file is removed");
        assert!(busy.exists(), "a live writer's temp file is left alone");
        assert!(other.exists(), "another target's temp file is left alone");
    }

    #[test]
    fn failure_names_the_file() {
        let err = write_atomic(Path::new("/nonexistent-dir/x.ply"), b"x").unwrap_err();
        assert!(
            err.to_string()
                .starts_with("/nonexistent-dir/x.ply: cannot write:"),
            "{err}"
        );
    }
}
