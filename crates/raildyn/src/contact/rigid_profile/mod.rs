//! The rigid contact on measured profiles: the gap between a wheel and its rail at a pose
//! (`gap`), the wheelset's roll and height that close both gaps (`roll`), the contact table over
//! the lateral displacement that curving, stability and the time domain read (`table`), the
//! search without roll (`search`, EN 15302's Δr) and the wheelset of two placed profiles
//! (`wheelset`).

mod gap;
mod roll;
pub mod search;
pub mod table;
pub mod wheelset;
