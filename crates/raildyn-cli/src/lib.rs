//! The `raildyn` command line's library: the commands (each parses its options, calls the
//! library `raildyn` and renders the result through `raildyn_report`: the report, charts, files
//! written atomically, the stamp). The binary (`src/main.rs`) parses the command line and calls
//! [`commands`].

pub mod commands;
pub mod output;

pub use raildyn_report::{UsageError, cleanup, plot, stamp};
