//! Parameter studies on top of the analyses: the paper's figures and its whole study as data
//! ([`report::paper_study`]), and sweeps of any analysis over a grid of typed parameters.

pub mod critical_speed;
pub mod curve_entry_section;
pub mod figure;
pub mod hunting_section;
pub mod paper_curving;
pub mod paper_profiles;
pub mod paper_stability;
pub mod profile_curving;
pub mod report;
mod report_figures;
mod report_verdicts;
pub mod stability_report;
pub mod sweep;
