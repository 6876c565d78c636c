//! The two output channels. Everything a command prints on standard output
//! goes through [`Stdout`], so that a failed write (a full disk, a closed
//! file) becomes an error with exit code 2 instead of a panic or a lost
//! result. Standard error is best effort: a warning that cannot be written
//! must not stop the command, and there is nowhere left to report it.
//!
//! A descriptor closed at start (`chimesh info f >&-`) cannot be detected:
//! Rust's runtime opens `/dev/null` on closed standard descriptors before
//! `main`, so the output is discarded as with `>/dev/null`, and no file
//! chimesh opens can take descriptor 1 (`tests/it/fault_cli.rs` checks that).

use std::fmt;
use std::io::{BufWriter, StdoutLock, Write};

use super::CliError;

/// Locked, buffered standard output whose write errors are `CliError`s.
///
/// `write!`/`writeln!` work on it directly (they call [`Stdout::write_fmt`]),
/// returning `Result<(), CliError>`. Call [`Stdout::finish`] at the end: the
/// buffer's last bytes are written there, and that is where a full disk shows.
pub struct Stdout {
    inner: BufWriter<StdoutLock<'static>>,
}

impl Stdout {
    pub fn lock() -> Self {
        Stdout {
            inner: BufWriter::new(std::io::stdout().lock()),
        }
    }

    pub fn write_fmt(&mut self, args: fmt::Arguments<'_>) -> Result<(), CliError> {
        self.inner.write_fmt(args).map_err(CliError::Stdout)
    }

    pub fn write_str(&mut self, text: &str) -> Result<(), CliError> {
        self.inner
            .write_all(text.as_bytes())
            .map_err(CliError::Stdout)
    }

    /// Raw bytes, such as a mesh file written to `-`.
    pub fn write_bytes(&mut self, bytes: &[u8]) -> Result<(), CliError> {
        self.inner.write_all(bytes).map_err(CliError::Stdout)
    }

    /// Flushes; a command is done only once this succeeded.
    pub fn finish(mut self) -> Result<(), CliError> {
        self.inner.flush().map_err(CliError::Stdout)
    }
}

/// One line on standard error, ignoring a failure to write it.
pub fn stderr_line(line: fmt::Arguments<'_>) {
    let _ = writeln!(std::io::stderr().lock(), "{line}");
}

/// What a write of `path` converted, wrote beside it or could not carry,
/// one `path: converted: …` / `wrote …` / `path: dropped: …` line each on
/// standard error (nothing when the format held everything).
pub fn write_report(path: &std::path::Path, report: &chimesh::io::WriteReport) {
    let p = path.display();
    if !report.converted.is_empty() {
        stderr_line(format_args!(
            "{p}: converted: {}",
            report.converted.join(", ")
        ));
    }
    for file in &report.written {
        stderr_line(format_args!("wrote {file}"));
    }
    if !report.dropped.is_empty() {
        stderr_line(format_args!("{p}: dropped: {}", report.dropped.join(", ")));
    }
}

/// `chimesh: warning: …` on standard error.
pub fn warn(what: impl fmt::Display) {
    stderr_line(format_args!("chimesh: warning: {what}"));
}
