//! The paper's study recomputed ([`report::paper_study`]): Figures 5–9 from curving sweeps
//! (`curving`), Figures 10–11 and Table 1 from the free wheelset's stability (`stability`), the
//! measured profiles (`profiles`, `profile_curving`), nonlinear hunting and the curve entry as
//! sections of their own, the figures as data (`figures`) and the claims checked (`verdicts`).

pub mod curve_entry_section;
pub mod curving;
mod figures;
pub mod hunting_section;
pub mod profile_curving;
pub mod profiles;
pub mod report;
pub mod stability;
mod verdicts;
