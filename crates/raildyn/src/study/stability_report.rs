//! The linear stability of one model as a whole answer: the critical speed over a search range,
//! the eigenvalues and modes at one speed, and the contact's harmonic linearisation where one
//! was used. `raildyn stability --format json` prints it; the Python package returns it.

use crate::analysis::stability::{Instability, Mode, StabilityError};
use crate::invalid::InvalidInput;
use crate::model::{Model, ModelError};
use crate::vehicle::StabilityModel;
use serde::Serialize;

/// Where the critical speed is looked for, and the speed of the eigenvalues and modes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StabilityRequest {
    /// The model.
    pub model: StabilityModel,
    /// Speed of the eigenvalues and modes, m/s (`None`: `operation.speed_m_s`).
    pub speed_m_s: Option<f64>,
    /// Lower end of the critical-speed search, m/s.
    pub speed_min_m_s: f64,
    /// Upper end of the critical-speed search, m/s.
    pub speed_max_m_s: f64,
    /// Speeds of the geometric grid that brackets the critical speed (2 … 100 000).
    pub grid: usize,
}

impl StabilityRequest {
    /// The command line's defaults: 1–300 m/s, 40 speeds, eigenvalues at the configured speed.
    pub fn new(model: StabilityModel) -> Self {
        Self {
            model,
            speed_m_s: None,
            speed_min_m_s: 1.0,
            speed_max_m_s: 300.0,
            grid: 40,
        }
    }
}

/// The stability of one model (SI units: m/s, Hz, 1/s, rad/s).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StabilityReport {
    /// The model's name (`free-wheelset`, `restrained-wheelset`, `bogie`, `vehicle`).
    pub model: String,
    /// Lowest speed where the least damped eigenvalue's real part crosses zero, m/s.
    pub critical_speed_m_s: Option<f64>,
    /// Frequency of the eigenvalue that crosses, Hz (`None` for a divergence).
    pub hunting_frequency_hz: Option<f64>,
    /// Hunting (an oscillation) or divergence (a real eigenvalue).
    pub instability: Option<Instability>,
    /// Stable over the whole search range.
    pub stable_throughout: bool,
    /// Unstable already at its lowest speed.
    pub unstable_from_start: bool,
    /// Lower end of the search, m/s.
    pub speed_min_m_s: f64,
    /// Upper end of the search, m/s.
    pub speed_max_m_s: f64,
    /// Speed of the eigenvalues and modes, m/s.
    pub speed_m_s: f64,
    /// Every eigenvalue `[re 1/s, im rad/s]` at `speed_m_s`.
    pub eigenvalues: Vec<[f64; 2]>,
    /// The oscillating modes at `speed_m_s`.
    pub modes: Vec<Mode>,
    /// The harmonic linearisation of the contact geometry, when used (profiles, or
    /// `contact.linearisation_amplitude_m` set).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub linearisation: Option<Linearisation>,
    /// Whether the wheelset's matrices are the Jacobian of its nonlinear equations in elastic
    /// contact (`contact.linearisation = "elastic"`, docs/model.md §13.6) instead of the
    /// geometry's linearisation.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub elastic_linearisation: bool,
    /// What the linear model linearises: `contact.linearisation` ("geometry": the contact
    /// geometry's slopes with the centred contact's creep coefficients; "elastic", "jacobian":
    /// the Jacobian of the time domain's nonlinear equations at the centred state).
    pub linearised: &'static str,
}

/// The contact's harmonic linearisation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Linearisation {
    /// Amplitude of the harmonic motion, m.
    pub amplitude_m: f64,
    /// Equivalent conicity γe at that amplitude.
    pub equivalent_conicity: f64,
    /// Roll coefficient Γ, rad/m.
    pub roll_coefficient_rad_m: f64,
    /// Contact-angle slope k_δ, rad/m.
    pub contact_angle_slope_rad_m: f64,
}

/// Why a stability report could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StabilityReportError {
    /// The model could not be assembled (a configuration the linear model refuses).
    #[error(transparent)]
    Model(#[from] ModelError),
    /// A request outside its range (`grid`).
    #[error(transparent)]
    Invalid(#[from] InvalidInput),
    /// The analysis refused its inputs or did not converge.
    #[error(transparent)]
    Stability(#[from] StabilityError),
}

impl StabilityReport {
    /// Computes the report of `request` on an assembled model.
    pub fn compute(
        model: &Model,
        request: &StabilityRequest,
    ) -> Result<Self, StabilityReportError> {
        if !(2..=100_000).contains(&request.grid) {
            return Err(InvalidInput::new("grid", request.grid, "must lie in 2 … 100 000").into());
        }
        let cfg = model.config();
        let linearised = cfg.contact.linearisation;
        let elastic = linearised != crate::config::Linearisation::Geometry;
        // The geometry's linearisation is reported with its centred contact; the Jacobian has
        // no amplitude to report.
        let (system, centre) = if elastic {
            (model.stability_system(request.model)?, None)
        } else {
            let (centre, coefficients) = model.linearisation()?;
            (
                model.stability_system_of(request.model, &centre, &coefficients)?,
                Some(centre),
            )
        };
        let crit =
            system.critical_speed(request.speed_min_m_s, request.speed_max_m_s, request.grid)?;
        let v = request.speed_m_s.unwrap_or(cfg.operation.speed_m_s);
        let eigenvalues = system
            .eigenvalues(v)?
            .into_iter()
            .map(|(a, b)| [a, b])
            .collect();
        let modes = system.modes(v)?;
        let linearisation =
            centre
                .zip(cfg.linearisation_amplitude_m())
                .map(|(centre, amplitude_m)| Linearisation {
                    amplitude_m,
                    equivalent_conicity: centre.conicity,
                    roll_coefficient_rad_m: centre.roll_coefficient,
                    contact_angle_slope_rad_m: centre.contact_angle_slope,
                });
        Ok(Self {
            model: request.model.as_str().to_string(),
            critical_speed_m_s: crit.critical_speed_m_s,
            hunting_frequency_hz: crit.hunting_frequency_hz,
            instability: crit.instability,
            stable_throughout: crit.stable_throughout,
            unstable_from_start: crit.unstable_from_start,
            speed_min_m_s: crit.speed_min_m_s,
            speed_max_m_s: crit.speed_max_m_s,
            speed_m_s: v,
            eigenvalues,
            modes,
            linearisation,
            elastic_linearisation: elastic && model.elastic().is_some(),
            linearised: linearised.as_str(),
        })
    }
}
