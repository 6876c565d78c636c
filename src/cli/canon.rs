use std::path::PathBuf;
use std::process::ExitCode;

use super::CliError;

#[derive(clap::Args, Debug)]
pub struct Args {
    /// A PLY or OBJ file.
    pub file: PathBuf,
    /// Significant digits of the sort key.
    #[arg(long)]
    pub precision: Option<u32>,
}

pub fn run(_args: Args) -> Result<ExitCode, CliError> {
    Err(CliError::NotAvailable {
        command: "canon",
        issue: 8,
    })
}
