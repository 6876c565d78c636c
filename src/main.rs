//! The `chimesh` command: parses arguments, calls the library, prints, and
//! turns outcomes into exit codes. Nothing else lives here.

mod cli;

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    let args = cli::Cli::parse();
    match cli::run(args) {
        Ok(code) => code,
        Err(err) => {
            eprintln!("chimesh: {err}");
            ExitCode::from(err.exit_code())
        }
    }
}
