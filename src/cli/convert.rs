use std::path::PathBuf;
use std::process::ExitCode;

use super::CliError;

#[derive(clap::Args, Debug)]
pub struct Args {
    /// Input file (.ply or .obj).
    pub input: PathBuf,
    /// Output file.
    pub output: PathBuf,
    /// ply (ascii), ply-le, ply-be or obj; default from the extension.
    #[arg(long)]
    pub to: Option<String>,
    /// Split polygons into triangles.
    #[arg(long)]
    pub triangulate: bool,
}

pub fn run(_args: Args) -> Result<ExitCode, CliError> {
    Err(CliError::NotAvailable {
        command: "convert",
        issue: 3,
    })
}
