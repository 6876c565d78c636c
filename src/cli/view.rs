use std::path::PathBuf;
use std::process::ExitCode;

use super::CliError;

#[derive(clap::Args, Debug)]
pub struct Args {
    /// A PLY or OBJ file.
    pub file: PathBuf,
    /// The SVG to write.
    #[arg(short = 'o', long = "output")]
    pub output: PathBuf,
}

pub fn run(_args: Args) -> Result<ExitCode, CliError> {
    Err(CliError::NotAvailable {
        command: "view",
        issue: 7,
    })
}
