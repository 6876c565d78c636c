//! The `chimesh` command: parses arguments, calls the library, prints, and
//! turns outcomes into exit codes. Nothing else lives here.

mod cli;

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    restore_sigpipe();
    let args = cli::Cli::parse();
    match cli::run(args) {
        Ok(code) => code,
        Err(err) => {
            cli::stderr_line(format_args!("chimesh: {err}"));
            ExitCode::from(err.exit_code())
        }
    }
}

/// Rust ignores SIGPIPE, so a write into a closed pipe (`chimesh check f |
/// head -1`) would fail with EPIPE and be reported as an error. A command-line
/// filter should just stop, as C tools do.
fn restore_sigpipe() {
    #[cfg(unix)]
    // SAFETY: called first thing in main, before any thread exists.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}
