//! raildyn's outputs rendered and written, for the command line and the Python package alike:
//! the paper's study as a report ([`report::write_report`]: HTML, Markdown, SVG and PNG figures,
//! CSV data), line charts ([`plot`]), files written atomically and what a write in progress
//! leaves behind ([`output`], [`cleanup`]), and the stamp that says what made an output
//! ([`stamp`]). No physics: the library `raildyn` computes, this crate renders.

pub mod cleanup;
pub mod output;
pub mod plot;
pub mod report;
pub mod stamp;

/// An error caused by the user's input (exit status 2 of the binary, `ValueError` in Python),
/// as opposed to a failure of the run.
#[derive(Debug)]
pub struct UsageError(pub String);

impl std::fmt::Display for UsageError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for UsageError {}
