//! `raildyn report`: the paper's whole study rendered by `raildyn_report::report`, with its
//! summary on standard output.

use super::load_config;
use raildyn_report::report::write_report;
use std::path::PathBuf;

/// Options of `raildyn report`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Folder for index.html, report.md, the figures (SVG and PNG) and their data (CSV); created
    /// if missing, files replaced atomically.
    #[arg(long, default_value = "report", value_name = "DIR")]
    out: PathBuf,
}

/// Runs the command.
pub fn run(given: &super::Given, args: &Args) -> anyhow::Result<()> {
    let cfg = load_config(given)?;
    let written = write_report(&cfg, &args.out)?;
    print!("{}", written.summary);
    Ok(())
}
