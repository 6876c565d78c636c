//! Runs one chimesh command under a wall-time and an address-space limit.

use std::ffi::OsString;
use std::fs::File;
use std::io::Read;
use std::os::unix::process::{CommandExt, ExitStatusExt};
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// How a run ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ending {
    Exit(i32),
    Signal(i32),
    /// Killed by us at the wall-time limit.
    TimedOut,
}

pub struct Run {
    pub ending: Ending,
    pub elapsed: Duration,
    /// The first [`STDERR_KEPT`] bytes of standard error.
    pub stderr: String,
}

pub struct Limits {
    pub address_space: u64,
    /// Largest file the child may write: a mutant must not fill the disk.
    pub file_size: u64,
}

const STDERR_KEPT: u64 = 16 * 1024;

/// Runs `bin args` with stdin and stdout on /dev/null and stderr into
/// `stderr_file` (a file, not a pipe: a chatty child must not block on a full
/// pipe and pass for a hang), killing it once it runs past `wall`.
pub fn run(
    bin: &Path,
    args: &[OsString],
    limits: &Limits,
    wall: Duration,
    stderr_file: &Path,
) -> std::io::Result<Run> {
    let mut cmd = Command::new(bin);
    cmd.args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(File::create(stderr_file)?);
    let (address_space, file_size) = (limits.address_space, limits.file_size);
    // SAFETY: between fork and exec only setrlimit runs, which is
    // async-signal-safe and allocates nothing.
    unsafe {
        cmd.pre_exec(move || {
            set_limit(libc::RLIMIT_AS, address_space)?;
            set_limit(libc::RLIMIT_FSIZE, file_size)?;
            // An abort must not write a core file per failure.
            set_limit(libc::RLIMIT_CORE, 0)
        });
    }
    let start = Instant::now();
    let mut child = cmd.spawn()?;
    let mut pause = Duration::from_micros(50);
    let ending = loop {
        if let Some(status) = child.try_wait()? {
            break match (status.code(), status.signal()) {
                (Some(c), _) => Ending::Exit(c),
                (None, Some(s)) => Ending::Signal(s),
                (None, None) => Ending::Exit(-1),
            };
        }
        if start.elapsed() > wall {
            child.kill()?;
            child.wait()?;
            break Ending::TimedOut;
        }
        std::thread::sleep(pause);
        // Most runs take a few milliseconds: poll fast at first, then back off.
        pause = (pause * 2).min(Duration::from_millis(5));
    };
    let elapsed = start.elapsed();
    let mut bytes = Vec::new();
    File::open(stderr_file)?
        .take(STDERR_KEPT)
        .read_to_end(&mut bytes)?;
    Ok(Run {
        ending,
        elapsed,
        stderr: String::from_utf8_lossy(&bytes).into_owned(),
    })
}

fn set_limit(resource: libc::__rlimit_resource_t, bytes: u64) -> std::io::Result<()> {
    let limit = libc::rlimit {
        rlim_cur: bytes,
        rlim_max: bytes,
    };
    // SAFETY: `limit` is a valid rlimit for the duration of the call.
    if unsafe { libc::setrlimit(resource, &limit) } == 0 {
        Ok(())
    } else {
        Err(std::io::Error::last_os_error())
    }
}
