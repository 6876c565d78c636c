//! One module per subcommand; each turns its arguments into library calls
//! and prints the outcome.

mod canon;
mod check;
mod convert;
mod diff;
mod info;
mod mesh;
mod output;
mod surface;
mod view;

pub use output::{stderr_line, warn, Stdout};

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// chimesh — half-edge topology engine: advancing-front mesher, glued
/// surfaces, exact homology, PLY/OBJ interchange.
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
    /// Convert between PLY and OBJ.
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
