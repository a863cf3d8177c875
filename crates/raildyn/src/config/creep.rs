//! The creep section of the configuration: the creep-force law, where the coefficients come from,
//! the material, friction, and the parameters of Polach's law and of FASTSIM.

use crate::creep::{Flexibility, GridLayout, TractionBound};
use serde::{Deserialize, Serialize};

/// Where the creep coefficients come from (`creep.coefficients`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CoefficientsFrom {
    /// From the Hertz ellipse of each contact and Kalker's table.
    Hertz,
    /// Taken from `f11_n`, `f22_n`, `f23_n_m`, `f33_n_m2`.
    Given,
}

/// Which creep-force law the analyses use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CreepLawName {
    /// Kalker's linear theory (the paper's).
    Linear,
    /// Shen–Hedrick–Elkins saturation of the linear forces.
    ShenHedrickElkins,
    /// Polach's law.
    Polach,
    /// Kalker's FASTSIM.
    Fastsim,
}

impl CreepLawName {
    /// The config spelling.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Linear => "linear",
            Self::ShenHedrickElkins => "shen-hedrick-elkins",
            Self::Polach => "polach",
            Self::Fastsim => "fastsim",
        }
    }
}

/// Creep coefficients, material and the creep-force law.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Creep {
    /// Creep-force law. Unset, [`Config::creep_law`](super::Config::creep_law) takes
    /// `linear` (the paper's Kalker linear theory, its eq. 6) on the paper's analytic
    /// geometries and `polach` on real profiles, whose flanges ask several times μN of a law
    /// that does not saturate (docs/model.md §3).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub law: Option<CreepLawName>,
    /// Source of the coefficients. Default `hertz`: the paper says they depend on E, ν and the
    /// ellipse but gives no values.
    pub coefficients: CoefficientsFrom,
    /// `f11` (the paper's C11), longitudinal creep coefficient per wheel, N.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub f11_n: Option<f64>,
    /// `f22` (C22), lateral creep coefficient per wheel, N.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub f22_n: Option<f64>,
    /// `f23` (C23), lateral/spin coefficient per wheel, N·m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub f23_n_m: Option<f64>,
    /// `f33` (C33), spin coefficient per wheel, N·m².
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub f33_n_m2: Option<f64>,
    /// Young's modulus of wheel and rail, Pa. Assumed 2.1e11 (steel).
    pub youngs_modulus_pa: f64,
    /// Poisson's ratio. Assumed 0.28 (steel; the value of CONTACT's reference cases).
    pub poisson_ratio: f64,
    /// Coefficient of friction `μ` (Polach's static `μ0`). Assumed 0.4 (dry rail).
    pub friction_coefficient: f64,
    /// Polach's `kA`, reduction factor in the area of adhesion. Default 1 (the original law,
    /// whose initial slope is Kalker's).
    pub polach_ka: f64,
    /// Polach's `kS`, reduction factor in the area of slip (≤ kA). Default 1.
    pub polach_ks: f64,
    /// Polach's `A = μ∞/μ0`. Default 1: friction independent of slip velocity.
    pub polach_friction_ratio: f64,
    /// Polach's `B`, decay of friction with slip velocity, s/m. Default 0.
    pub polach_friction_decay_s_m: f64,
    /// FASTSIM cells along the rolling direction. Default 48 (CONTACT's tractcurv grid).
    pub fastsim_cells_x: usize,
    /// FASTSIM cells (strips) across. Default 44.
    pub fastsim_cells_y: usize,
    /// FASTSIM traction bound. Default `parabolic` (Kalker's original).
    pub fastsim_bound: TractionBound,
    /// FASTSIM grid layout. Default `strips`.
    pub fastsim_grid_layout: GridLayout,
    /// FASTSIM's flexibilities. Default `blended` (full sliding opposes the slip).
    pub fastsim_flexibility: Flexibility,
}

impl Default for Creep {
    fn default() -> Self {
        Self {
            coefficients: CoefficientsFrom::Hertz,
            f11_n: None,
            f22_n: None,
            f23_n_m: None,
            f33_n_m2: None,
            youngs_modulus_pa: 2.1e11,
            poisson_ratio: 0.28,
            friction_coefficient: 0.4,
            law: None,
            polach_ka: 1.0,
            polach_ks: 1.0,
            polach_friction_ratio: 1.0,
            polach_friction_decay_s_m: 0.0,
            fastsim_cells_x: 48,
            fastsim_cells_y: 44,
            fastsim_bound: TractionBound::Parabolic,
            fastsim_grid_layout: GridLayout::Strips,
            fastsim_flexibility: Flexibility::Blended,
        }
    }
}

impl Creep {
    /// The f-coefficients given in this section (zero where not given; validation requires all
    /// four with `coefficients = "given"`).
    pub fn given_coefficients(&self) -> crate::creep::CreepCoefficients {
        crate::creep::CreepCoefficients {
            f11_n: self.f11_n.unwrap_or(0.0),
            f22_n: self.f22_n.unwrap_or(0.0),
            f23_n_m: self.f23_n_m.unwrap_or(0.0),
            f33_n_m2: self.f33_n_m2.unwrap_or(0.0),
        }
    }
}
