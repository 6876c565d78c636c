use std::path::PathBuf;
use std::process::ExitCode;

use chimesh::canon;

use super::{read_input, CliError, Stdout};

#[derive(clap::Args, Debug)]
pub struct Args {
    /// A PLY or OBJ file.
    pub file: PathBuf,
    /// Significant digits of the vertex sort key (positions are printed exactly).
    #[arg(long, default_value_t = canon::DEFAULT_PRECISION, value_parser = clap::value_parser!(u32).range(1..=17))]
    pub precision: u32,
    /// Refuse the file over any quirk the reader would otherwise read past with a warning.
    #[arg(long)]
    pub strict: bool,
}

pub fn run(args: Args) -> Result<ExitCode, CliError> {
    let doc = read_input(&args.file, args.strict)?;
    let mut out = Stdout::lock();
    out.write_str(&canon::document_text(&doc, args.precision))?;
    out.finish()?;
    Ok(ExitCode::SUCCESS)
}
