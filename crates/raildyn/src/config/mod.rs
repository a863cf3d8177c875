//! The vehicle-and-track model as a TOML configuration: the schema, loading, units and
//! validation — nothing is built here (the `model` layer assembles the physical models from a
//! validated [`Config`]).
//!
//! Every key carries its unit in its name. The embedded default ([`Config::default`]) holds the
//! paper's values; each parameter the paper does not give has an assumed default whose reason is
//! in its doc comment (and in `docs/model.md`). [`load`] layers a config file and `--set`-style
//! overrides over the defaults, converts `_mm` keys and `"1:N"` inclinations, and validates;
//! [`Config::with`] changes one typed [`Param`] and validates exactly as loading does.

mod assignment;
mod contact;
mod creep;
mod error;
mod inclination;
mod load;
mod param;
pub mod ranges;
mod validate;
mod vehicle;

pub use crate::vehicle::Effects;
pub use assignment::{Assignment, Target, Unit};
pub use contact::{
    Contact, ContactModel, Linearisation, NormalContact, PROFILE_LINEARISATION_AMPLITUDE_M, Track,
};
pub use creep::{CoefficientsFrom, Creep, CreepLawName};
pub use error::{ConfigError, Location};
pub use inclination::Inclination;
pub use load::{Layer, load, load_layers, load_over};
pub use param::{Param, ParamValue};
pub use vehicle::{
    Bogie, CarBody, Operation, Primary, Restraint, Secondary, VehicleSection, Wheelset,
};

use serde::{Deserialize, Serialize};

/// The whole model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Config {
    /// The wheelset.
    pub wheelset: Wheelset,
    /// Wheel–rail contact geometry.
    pub contact: Contact,
    /// The track.
    pub track: Track,
    /// The bogie frame.
    pub bogie: Bogie,
    /// The car body.
    pub car_body: CarBody,
    /// Primary suspension (wheelset–bogie), per axlebox spring.
    pub primary: Primary,
    /// Secondary suspension (bogie–body), per spring.
    pub secondary: Secondary,
    /// Creep coefficients and material.
    pub creep: Creep,
    /// Restraint of a single wheelset to a frame (stability of the restrained wheelset).
    pub restraint: Restraint,
    /// Switches for individual physical effects.
    pub effects: Effects,
    /// Operating conditions.
    pub operation: Operation,
    /// The vehicle: the paper's (the sections above), a preset, or a description.
    #[serde(default, skip_serializing_if = "VehicleSection::is_paper")]
    pub vehicle: VehicleSection,
}

impl Config {
    /// `δ'0 = δ0 + β`, rad (eq. 5).
    pub fn effective_contact_angle_rad(&self) -> f64 {
        self.contact.central_contact_angle_rad + self.track.rail_inclination_rad.rad()
    }

    /// The creep-force law in use: `creep.law`, or where it is unset the default of the
    /// contact model: Polach's law (saturating at μN, Kalker's slope at zero with the default
    /// `polach_ka = polach_ks = 1`) on real profiles, the paper's linear law on its analytic
    /// geometries.
    pub fn creep_law(&self) -> CreepLawName {
        match (self.creep.law, self.contact.model) {
            (Some(law), _) => law,
            (None, ContactModel::Profiles) => CreepLawName::Polach,
            (None, _) => CreepLawName::Linear,
        }
    }

    /// The amplitude of the harmonic linearisation in use, m (`None`: centred derivatives):
    /// `contact.linearisation_amplitude_m`, or [`PROFILE_LINEARISATION_AMPLITUDE_M`] for
    /// `contact.model = "profiles"` when it is unset.
    pub fn linearisation_amplitude_m(&self) -> Option<f64> {
        match (self.contact.linearisation_amplitude_m, self.contact.model) {
            (Some(a), _) => Some(a),
            (None, ContactModel::Profiles) => Some(PROFILE_LINEARISATION_AMPLITUDE_M),
            (None, _) => None,
        }
    }
}
