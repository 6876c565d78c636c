use std::path::PathBuf;
use std::process::ExitCode;

use super::CliError;

#[derive(clap::Args, Debug)]
pub struct Args {
    /// disk, cylinder, mobius, torus, klein, rp2 or sphere.
    pub kind: String,
    /// Target edge length on the unit square.
    #[arg(long)]
    pub h: Option<f64>,
    /// Keep the square's own coordinates.
    #[arg(long)]
    pub flat: bool,
    /// Output files; the format follows the extension.
    #[arg(short = 'o', long = "output")]
    pub outputs: Vec<PathBuf>,
}

pub fn run(_args: Args) -> Result<ExitCode, CliError> {
    Err(CliError::NotAvailable {
        command: "surface",
        issue: 6,
    })
}
