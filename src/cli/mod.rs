//! One module per subcommand; each turns its arguments into library calls
//! and prints the outcome.

mod canon;
mod check;
mod convert;
mod diff;
mod info;
mod info_cycles;
mod mesh;
mod output;
mod surface;
mod view;

pub use output::{stderr_line, warn, write_report, Stdout};

use std::process::ExitCode;

use chimesh::io::{self, Document, Format, Input, ReadOptions};
// A report with a `warnings` key: the library builds it, for the Python package too.
use chimesh::with_warnings as json_with_warnings;

use clap::{Parser, Subcommand};

/// chimesh — half-edge topology engine: advancing-front mesher, glued
/// surfaces, exact homology, PLY/OBJ/OFF/STL interchange.
#[derive(Parser, Debug)]
#[command(name = "chimesh", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Mesh a 2D domain with the advancing-front method.
    Mesh(mesh::Args),
    /// Build a classical surface by gluing a meshed square.
    Surface(surface::Args),
    /// Report the topology of a mesh file.
    Info(info::Args),
    /// Convert between PLY, OBJ, OFF and STL.
    Convert(convert::Args),
    /// Parse a mesh file and report structural problems.
    Check(check::Args),
    /// Print a canonical, order-independent text of a mesh.
    Canon(canon::Args),
    /// Say whether two files hold the same mesh.
    Diff(diff::Args),
    /// Render a mesh file to SVG.
    View(view::Args),
}

/// A failure the binary reports on stderr.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    #[error(transparent)]
    Io(#[from] chimesh::io::IoError),
    /// Standard output refused a write: the result is lost, so it is an error.
    #[error("cannot write to standard output: {0}")]
    Stdout(#[source] std::io::Error),
    /// A failure explained in words, with its exit code.
    #[error("{message}")]
    Message { message: String, code: u8 },
}

impl CliError {
    /// 2 for unreadable input or unwritable output; a message's own code.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Message { code, .. } => *code,
            _ => 2,
        }
    }
}

/// How a command reads its mesh: `--from` (the input's format when its name
/// does not say, as for standard input) and `--strict`. Flattened into every
/// command that reads a mesh.
#[derive(clap::Args, Debug)]
pub struct ReadArgs {
    /// Input format when the name does not say (`-` is standard input): ply,
    /// obj, off or stl (`stl-ascii` reads as `stl`: the bytes say which);
    /// without it the first bytes decide (a binary STL on standard input
    /// needs `--from stl`). gzip is recognised by its bytes.
    #[arg(long, value_name = "FORMAT", value_parser = parse_from)]
    pub from: Option<Format>,
    /// Refuse the file over any quirk the reader would otherwise read past with a warning.
    #[arg(long)]
    pub strict: bool,
    /// STL: keep the triangle soup (three vertices per facet) instead of
    /// welding corners at equal positions into shared vertices.
    #[arg(long)]
    pub no_weld: bool,
}

impl ReadArgs {
    /// Reads `input` as these arguments say and prints its warnings.
    pub fn read(&self, input: &Input) -> Result<Document, CliError> {
        let options = ReadOptions::default()
            .strict(self.strict)
            .no_weld(self.no_weld)
            // A command-line run reads files nobody rewrites under it, and
            // mapping saves a third of a big binary read.
            .mmap(true);
        let doc = io::read_input(input, self.from, &options)?;
        doc.warnings.iter().for_each(warn);
        Ok(doc)
    }
}

/// Any name `--to` takes: `ply` means "PLY", whichever encoding the header says.
fn parse_from(s: &str) -> Result<Format, String> {
    Format::from_name(s).ok_or_else(|| format!("expected {}, got `{s}`", Format::NAMES))
}

/// `--max-memory`: how much memory a job may use before it is refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MemoryBudget {
    /// What the machine has available now ([`chimesh::memory::available`]).
    Auto,
    /// A byte count given on the command line.
    Bytes(u64),
}

impl MemoryBudget {
    /// The budget in bytes and where it came from, for the refusal message;
    /// `None` when `auto` finds no limit to read (not Linux).
    fn resolve(self) -> Option<(u64, String)> {
        match self {
            MemoryBudget::Bytes(b) => Some((b, "the --max-memory budget".into())),
            MemoryBudget::Auto => chimesh::memory::available()
                .map(|a| (a.bytes, format!("available memory ({})", a.limited_by))),
        }
    }

    /// Refuses a job whose estimate `needed` bytes exceeds the budget.
    fn check(self, what: &str, needed: f64) -> Result<(), CliError> {
        match self.resolve() {
            Some((budget, source)) if needed > budget as f64 => Err(CliError::Message {
                message: over_memory(what, needed, budget, &source),
                code: 2,
            }),
            _ => Ok(()),
        }
    }
}

/// The refusal: the estimate, the budget and the way out.
fn over_memory(what: &str, needed: f64, budget: u64, source: &str) -> String {
    format!(
        "{what} would need about {} of memory, more than the {} of {source}; \
         use a larger --h, or --max-memory BYTES to set the budget yourself",
        chimesh::memory::human(needed),
        chimesh::memory::human(budget as f64),
    )
}

/// Parses `auto` or a byte count with an optional binary suffix
/// (`K`, `M`, `G`, `T`, optionally followed by `iB` or `B`).
fn parse_memory_budget(s: &str) -> Result<MemoryBudget, String> {
    if s.eq_ignore_ascii_case("auto") {
        return Ok(MemoryBudget::Auto);
    }
    let digits = s.trim_end_matches(|c: char| c.is_ascii_alphabetic());
    let suffix = s[digits.len()..].to_ascii_uppercase();
    let shift = match suffix.trim_end_matches("IB").trim_end_matches('B') {
        "" => 0,
        "K" => 10,
        "M" => 20,
        "G" => 30,
        "T" => 40,
        _ => return Err(format!("unknown size suffix `{suffix}` (use K, M, G or T)")),
    };
    let n: u64 = digits
        .parse()
        .map_err(|_| format!("expected `auto` or a byte count such as 4G, got `{s}`"))?;
    n.checked_mul(1 << shift)
        .map(MemoryBudget::Bytes)
        .ok_or_else(|| format!("{s} bytes is more than 2^64"))
}

pub fn run(cli: Cli) -> Result<ExitCode, CliError> {
    match cli.command {
        Command::Mesh(a) => mesh::run(a),
        Command::Surface(a) => surface::run(a),
        Command::Info(a) => info::run(a),
        Command::Convert(a) => convert::run(a),
        Command::Check(a) => check::run(a),
        Command::Canon(a) => canon::run(a),
        Command::Diff(a) => diff::run(a),
        Command::View(a) => view::run(a),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn memory_budgets_parse() {
        assert_eq!(parse_memory_budget("auto"), Ok(MemoryBudget::Auto));
        assert_eq!(parse_memory_budget("1000"), Ok(MemoryBudget::Bytes(1000)));
        assert_eq!(parse_memory_budget("4G"), Ok(MemoryBudget::Bytes(4 << 30)));
        assert_eq!(
            parse_memory_budget("512MiB"),
            Ok(MemoryBudget::Bytes(512 << 20))
        );
        assert_eq!(parse_memory_budget("2kb"), Ok(MemoryBudget::Bytes(2048)));
        assert!(parse_memory_budget("4X").is_err());
        assert!(parse_memory_budget("-1").is_err());
        assert!(parse_memory_budget("99999999999T").is_err());
    }
}
