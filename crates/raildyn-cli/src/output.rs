//! The commands' output formats; numbers, tables and the atomic writing are
//! `raildyn_report::output`'s.

pub use raildyn_report::output::*;

/// Output format of a command.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Aligned columns for reading (units in the header).
    Table,
    /// One JSON document (SI units, unit in each field name).
    Json,
    /// Comma-separated values with a header line (SI units).
    Csv,
}
