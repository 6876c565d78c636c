use std::process::ExitCode;

use chimesh::canon;
use chimesh::io::Input;

use super::{CliError, ReadArgs, Stdout};

#[derive(clap::Args, Debug)]
pub struct Args {
    /// A PLY, OBJ, OFF or STL file (optionally .gz), or `-` for standard input.
    pub file: Input,
    #[command(flatten)]
    pub read: ReadArgs,
    /// Significant digits of the vertex sort key (positions are printed exactly).
    #[arg(long, default_value_t = canon::DEFAULT_PRECISION, value_parser = clap::value_parser!(u32).range(1..=17))]
    pub precision: u32,
}

pub fn run(args: Args) -> Result<ExitCode, CliError> {
    let doc = args.read.read(&args.file)?;
    let mut out = Stdout::lock();
    out.write_str(&canon::document_text(&doc, args.precision))?;
    out.finish()?;
    Ok(ExitCode::SUCCESS)
}
