//! The track: the designed line along its length (`layout`: tangents, transitions and curves
//! with cant), its irregularities from a file (`irregularity`) or generated from a spectrum
//! (`spectrum`), and one curve at one speed for steady curving (`curve_case`). It knows nothing
//! of vehicles.

pub mod curve_case;
pub mod irregularity;
pub mod layout;
pub mod spectrum;

pub use curve_case::{CurveCase, GRAVITY_M_S2};
