//! The `chimesh` command: parses arguments, calls the library, prints, and
//! turns outcomes into exit codes. Nothing else lives here.

mod cli;

use std::io::Write;
use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    restore_sigpipe();
    let outcome = match cli::Cli::try_parse() {
        Ok(args) => cli::run(args),
        Err(e) => clap_outcome(&e),
    };
    match outcome {
        Ok(code) => code,
        Err(err) => {
            cli::stderr_line(format_args!("chimesh: {err}"));
            ExitCode::from(err.exit_code())
        }
    }
}

/// `--help`, `--version` and usage errors, printed as clap's own `exit`
/// prints them, except that a help or version text lost on a failing stdout
/// is an error like any other command's lost output.
fn clap_outcome(e: &clap::Error) -> Result<ExitCode, cli::CliError> {
    let printed = e.print().and_then(|()| std::io::stdout().flush());
    match printed {
        Err(err) if !e.use_stderr() => Err(cli::CliError::Stdout(err)),
        // A usage error that cannot be shown still exits 2.
        _ => Ok(ExitCode::from(e.exit_code() as u8)),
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
