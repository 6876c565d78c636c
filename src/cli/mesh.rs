use std::path::PathBuf;
use std::process::ExitCode;

use super::CliError;

#[derive(clap::Args, Debug)]
pub struct Args {
    /// A built-in domain (square, lshape, annulus, key) or a Triangle .poly file.
    #[arg(default_value = "square")]
    pub domain: String,
    /// Target edge length.
    #[arg(long)]
    pub h: Option<f64>,
    /// Output files; the format follows the extension.
    #[arg(short = 'o', long = "output")]
    pub outputs: Vec<PathBuf>,
}

pub fn run(_args: Args) -> Result<ExitCode, CliError> {
    Err(CliError::NotAvailable {
        command: "mesh",
        issue: 5,
    })
}
