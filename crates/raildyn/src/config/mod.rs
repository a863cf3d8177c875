//! The vehicle-and-track model as a TOML configuration.
//!
//! Every key carries its unit in its name. The embedded default ([`Config::default`]) holds the
//! paper's values; each parameter the paper does not give has an assumed default whose reason is
//! in its doc comment (and in `docs/model.md`). [`load`] layers a config file and `--set`-style
//! overrides over the defaults, converts `_mm` keys and `"1:N"` inclinations, and validates.

mod error;
mod inclination;
mod load;
mod validate;

pub use error::{ConfigError, Location};
pub use inclination::Inclination;
pub use load::{load, load_over, parse_override};

use crate::analysis::curving::{CurveCase, CurvingModel, GRAVITY_M_S2};
use crate::contact::profile_wheelset::{ContactTable, ProfileWheelset, WheelOnRail};
use crate::contact::{Conical, ContactError, ContactGeometry, TwoArc, TwoArcExact, TwoArcLinear};
use crate::creep::kalker::shear_modulus;
use crate::creep::{
    CreepError, CreepLaw, Fastsim, GridLayout, HertzContact, KalkerCoefficients, LinearKalker,
    Polach, ShenHedrickElkins, TractionBound, hertz, kalker_coefficients,
};
use crate::profile;
use crate::vehicle::linear::{
    CentredContact, LinearEffects, LinearSystem, WheelsetInertia, WheelsetMatrices,
    wheelset_matrices,
};
use crate::vehicle::{BogieParameters, CoefficientSource, ContactEffects, CreepModel};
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
}

/// Operating conditions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Operation {
    /// `V`, running speed for curving, m/s. Assumed 20 m/s (72 km/h): the paper's eq. (12) has a
    /// speed but the paper does not state it.
    pub speed_m_s: f64,
}

impl Default for Operation {
    fn default() -> Self {
        Self { speed_m_s: 20.0 }
    }
}

/// The wheelset.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Wheelset {
    /// `m`, wheelset mass, kg. Paper: 1500 kg.
    pub mass_kg: f64,
    /// `Ix`, roll moment of inertia, kg·m². Assumed 930: not in the paper; the Manchester
    /// benchmark wheelset's 1120 kg·m² (Iwnicki 1998, m = 1813 kg) scaled by mass to 1500 kg.
    pub roll_inertia_kg_m2: f64,
    /// `Iy`, spin moment of inertia about the axle, kg·m². Assumed 93: the Manchester benchmark's
    /// 112 kg·m² scaled by mass, as for `Ix`.
    pub spin_inertia_kg_m2: f64,
    /// `Iz`, yaw moment of inertia, kg·m². Assumed 930, as `Ix`.
    pub yaw_inertia_kg_m2: f64,
    /// `r0`, rolling radius in the centred position, m. Paper: 0.45 m.
    pub rolling_radius_m: f64,
    /// `e0`, half distance between the contact points in the centred position, m. Paper: 0.75 m.
    pub contact_half_distance_m: f64,
    /// `W`, vertical load carried by the wheelset onto the rails (axle load), kg. Paper, Table 1:
    /// 17 000 kg loaded, 0 for its weightless "unloaded" case (then no gravitational stiffness).
    pub load_kg: f64,
}

impl Default for Wheelset {
    fn default() -> Self {
        Self {
            mass_kg: 1500.0,
            roll_inertia_kg_m2: 930.0,
            spin_inertia_kg_m2: 93.0,
            yaw_inertia_kg_m2: 930.0,
            rolling_radius_m: 0.45,
            contact_half_distance_m: 0.75,
            load_kg: 17_000.0,
        }
    }
}

/// Contact geometry model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ContactModel {
    /// The paper's linearised closed forms (eq. 1–5, A.25–A.50).
    TwoArcLinear,
    /// Exact rigid contact of the two arcs.
    TwoArcExact,
    /// Textbook cone on knife-edge rails (`r_j = r0 ± γe·y`).
    Conical,
    /// Real wheel and rail profiles (`wheel_profile`, `rail_profile`), rigid contact with roll,
    /// tabulated over ±`profile_table_y_max_m` and interpolated.
    Profiles,
}

impl ContactModel {
    /// The config spelling.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::TwoArcLinear => "two-arc-linear",
            Self::TwoArcExact => "two-arc-exact",
            Self::Conical => "conical",
            Self::Profiles => "profiles",
        }
    }
}

/// Wheel–rail contact geometry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Contact {
    /// Geometry model. Default `two-arc-linear`, the paper's.
    pub model: ContactModel,
    /// `R'`, transverse radius of the rail crown, m. Paper: 0.3 m.
    pub rail_transverse_radius_m: f64,
    /// `δ0`, contact angle on the rail crown in the centred position, rad; the effective angle is
    /// `δ'0 = δ0 + β` (eq. 5). Default 0.025 = atan(1/40) rounded, a new 1:40 tread (the paper's
    /// nomenclature lists "0.025 … new wheelset").
    pub central_contact_angle_rad: f64,
    /// `γe`, equivalent conicity; the wheel radius `R` follows from eq. (4). Paper: 0.2.
    /// Exactly one of this and `wheel_transverse_radius_m`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub equivalent_conicity: Option<f64>,
    /// `R`, transverse radius of the wheel tread arc, m (negative: convex tread).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wheel_transverse_radius_m: Option<f64>,
    /// Lateral displacement at which the flange touches, m: the analytic models have no flange,
    /// so curving flags `|y| ≥` this as flange contact. Default 0.007: S1002 on 60E1 at 1435 mm
    /// gauge and 1360 mm back-to-back shows the flange jump of Δr between 6.7 and 6.8 mm
    /// (EN 15302 case E2, `shared/data/en15302/E2_delta_r.csv`).
    pub flangeway_clearance_m: f64,
    /// Wheel profile for `model = "profiles"`: `s1002` or a file (`.prw`, `.ban`, or two columns
    /// `y z` in mm; UIC 519 frame, S from the tape circle toward the field side). A relative path
    /// is taken from the working directory. Default `s1002`.
    pub wheel_profile: String,
    /// Rail profile for `model = "profiles"`: `60e1` (inclined by `track.rail_inclination_rad`)
    /// or a file (`.prr`, `.ban`, two columns in mm) already in its inclined local frame (s from
    /// the top toward the field side, z up). Default `60e1`.
    pub rail_profile: String,
    /// Distance between the flange backs, m. Default 1.360 (EN 15302 E2, the Manchester
    /// benchmark).
    pub back_to_back_m: f64,
    /// Right wheel's profile when it differs from `wheel_profile` (same forms, mirrored frame).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wheel_profile_right: Option<String>,
    /// Right rail's profile when it differs from `rail_profile`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rail_profile_right: Option<String>,
    /// Right wheel's tape-circle radius when it differs from `wheelset.rolling_radius_m`, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rolling_radius_right_m: Option<f64>,
    /// Half-range of the profile contact table, m (the wheelset's shift must stay inside).
    /// Default 0.010, the range issue 3 asks for (past the S1002 flange contact at ≈6.3 mm).
    pub profile_table_y_max_m: f64,
    /// Step of the profile contact table, m. Default 0.00005, the step issue 3 asks for.
    pub profile_table_step_m: f64,
    /// Amplitude A of the harmonic (quasi-)linearisation of the contact geometry for the linear
    /// stability models, m: each slope (γe, Γ, k_δ, z_yy) becomes the gain of its function's
    /// fundamental over `y = A·sin θ` (`CentredContact::harmonic`). Unset: the derivatives at the
    /// centre for the analytic models, and 0.003 for `profiles` (EN 14363's equivalent conicity
    /// is taken at 3 mm; real profiles have contact jumps and no slope at the centre).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub linearisation_amplitude_m: Option<f64>,
    /// Smooth the wheel profiles (both wheels) for measured data: the RMS deviation, m, that
    /// the cubic smoothing spline keeps from the points (`Profile::smoothed`). Unset: the points
    /// are interpolated. A few µm suit a MiniProf measurement.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wheel_profile_smoothing_m: Option<f64>,
    /// The same for the rail profiles.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rail_profile_smoothing_m: Option<f64>,
}

/// The amplitude of the harmonic linearisation of tabulated profiles when
/// `contact.linearisation_amplitude_m` is unset, m: 3 mm, the amplitude at which EN 14363 (and
/// UIC 518 before it) evaluates the equivalent conicity of a wheelset.
pub const PROFILE_LINEARISATION_AMPLITUDE_M: f64 = 0.003;

impl Default for Contact {
    fn default() -> Self {
        Self {
            model: ContactModel::TwoArcLinear,
            rail_transverse_radius_m: 0.3,
            central_contact_angle_rad: 0.025,
            equivalent_conicity: Some(0.2),
            wheel_transverse_radius_m: None,
            flangeway_clearance_m: 0.007,
            wheel_profile: "s1002".into(),
            rail_profile: "60e1".into(),
            wheel_profile_right: None,
            rail_profile_right: None,
            rolling_radius_right_m: None,
            back_to_back_m: 1.360,
            profile_table_y_max_m: 0.010,
            profile_table_step_m: 0.00005,
            linearisation_amplitude_m: None,
            wheel_profile_smoothing_m: None,
            rail_profile_smoothing_m: None,
        }
    }
}

/// The track.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Track {
    /// `β`, rail inclination toward the track centre, rad, or `"1:N"`. Paper default: 0.
    pub rail_inclination_rad: Inclination,
    /// `Rc`, curve radius, m; positive for a left-hand curve. Paper default: 2000 m.
    pub curve_radius_m: f64,
    /// Cant (superelevation of the outer rail), m. Assumed 0: the paper's curves have none.
    pub cant_m: f64,
    /// Track gauge measured 14 mm below the top of rail, m. Assumed 1.435 (standard gauge).
    pub gauge_m: f64,
    /// Inclination of the right rail when it differs from `rail_inclination_rad` (rad or
    /// "1:N"); used by the built-in 60E1 of `contact.model = "profiles"` only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rail_inclination_right_rad: Option<Inclination>,
}

impl Default for Track {
    fn default() -> Self {
        Self {
            rail_inclination_rad: Inclination::from_rad(0.0),
            curve_radius_m: 2000.0,
            cant_m: 0.0,
            gauge_m: 1.435,
            rail_inclination_right_rad: None,
        }
    }
}

/// The bogie frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Bogie {
    /// `M`, bogie frame mass, kg. Paper: 3020 kg.
    pub mass_kg: f64,
    /// Yaw moment of inertia, kg·m². Assumed 3480: a uniform 3.0 m × 2.2 m plate of mass M,
    /// M·(3.0² + 2.2²)/12.
    pub yaw_inertia_kg_m2: f64,
    /// Roll moment of inertia, kg·m². Assumed 1280: the same frame as a 2.2 m × 0.5 m section,
    /// M·(2.2² + 0.5²)/12.
    pub roll_inertia_kg_m2: f64,
    /// `a`, half wheelbase, m. Assumed 1.25 (a 2.5 m wheelbase, typical of passenger bogies).
    pub half_wheelbase_m: f64,
    /// Height of the bogie frame's centre of gravity above the rail, m. Assumed 0.6 (a frame
    /// just above the axles at r0 = 0.45 m).
    pub centre_of_gravity_height_m: f64,
}

impl Default for Bogie {
    fn default() -> Self {
        Self {
            mass_kg: 3020.0,
            yaw_inertia_kg_m2: 3480.0,
            roll_inertia_kg_m2: 1280.0,
            half_wheelbase_m: 1.25,
            centre_of_gravity_height_m: 0.6,
        }
    }
}

/// The car body.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CarBody {
    /// `M̄`, car body mass, kg. Paper: 43 200 kg.
    pub mass_kg: f64,
    /// Yaw moment of inertia, kg·m². Assumed 2.54e6: a uniform 26.4 m × 2.9 m box of mass M̄,
    /// M̄·(26.4² + 2.9²)/12.
    pub yaw_inertia_kg_m2: f64,
    /// Roll moment of inertia, kg·m². Assumed 6.27e4: a 2.9 m × 3.0 m section, M̄·(2.9² + 3.0²)/12.
    pub roll_inertia_kg_m2: f64,
    /// `A`, half distance between the bogie centres, m. Assumed 9.5 (19 m bogie centres of a
    /// 26.4 m coach).
    pub half_bogie_distance_m: f64,
    /// Height of the body's centre of gravity above the rail, m. Assumed 1.8 (a passenger coach).
    pub centre_of_gravity_height_m: f64,
}

impl Default for CarBody {
    fn default() -> Self {
        Self {
            mass_kg: 43_200.0,
            yaw_inertia_kg_m2: 2.54e6,
            roll_inertia_kg_m2: 6.27e4,
            half_bogie_distance_m: 9.5,
            centre_of_gravity_height_m: 1.8,
        }
    }
}

/// Primary suspension, per axlebox spring: a wheelset's yaw stiffness to its bogie is
/// `2·Kx·b²`, its lateral stiffness `2·Ky`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Primary {
    /// `Kx`, longitudinal stiffness, N/m. Paper: 5e6 N/m.
    pub longitudinal_stiffness_n_m: f64,
    /// `Ky`, lateral stiffness, N/m. Paper: 5e6 N/m.
    pub lateral_stiffness_n_m: f64,
    /// `b`, half lateral spacing of the axlebox springs, m. Assumed 1.0 (springs 2.0 m apart,
    /// just outside the wheels at e0 = 0.75 m).
    pub half_lateral_spacing_m: f64,
    /// Lateral damping per axlebox, N·s/m. Assumed 0: the paper gives no damper values.
    pub lateral_damping_n_s_m: f64,
    /// Longitudinal damping per axlebox (at spacing b), N·s/m. Assumed 0, as above.
    pub longitudinal_damping_n_s_m: f64,
    /// Vertical stiffness per axlebox (roll of the bogie on its wheelsets), N/m. Assumed 1.2e6,
    /// of the order of the Manchester benchmark's 1.22 MN/m.
    pub vertical_stiffness_n_m: f64,
    /// Vertical damping per axlebox, N·s/m. Assumed 1e4 (a primary vertical damper).
    pub vertical_damping_n_s_m: f64,
}

impl Default for Primary {
    fn default() -> Self {
        Self {
            longitudinal_stiffness_n_m: 5e6,
            lateral_stiffness_n_m: 5e6,
            half_lateral_spacing_m: 1.0,
            lateral_damping_n_s_m: 0.0,
            longitudinal_damping_n_s_m: 0.0,
            vertical_stiffness_n_m: 1.2e6,
            vertical_damping_n_s_m: 1e4,
        }
    }
}

/// Secondary suspension, per spring (two per bogie).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Secondary {
    /// `K̄x`, longitudinal stiffness, N/m. Paper: 1.73e5 N/m.
    pub longitudinal_stiffness_n_m: f64,
    /// `K̄y`, lateral stiffness, N/m (the `Ky` of eq. 12, four springs under the body). Assumed
    /// 1.73e5, equal to `K̄x` as for an isotropic air spring or flexicoil.
    pub lateral_stiffness_n_m: f64,
    /// Half lateral spacing of the secondary springs, m. Assumed 1.0.
    pub half_lateral_spacing_m: f64,
    /// Lateral damping per secondary damper (two per bogie), N·s/m. Assumed 2e4, a typical
    /// coach lateral damper: the paper says dampers sit in parallel with the springs, no values.
    pub lateral_damping_n_s_m: f64,
    /// Longitudinal (yaw) damping per side at the secondary spacing, N·s/m. Assumed 0 (no yaw
    /// dampers in the paper's vehicle).
    pub longitudinal_damping_n_s_m: f64,
    /// Vertical stiffness per spring (roll of the body on the bogie), N/m. Assumed 4e5, an air
    /// spring of a coach.
    pub vertical_stiffness_n_m: f64,
    /// Vertical damping per spring, N·s/m. Assumed 2e4.
    pub vertical_damping_n_s_m: f64,
    /// Height of the secondary spring plane above the rail, m. Assumed 1.0.
    pub height_m: f64,
}

impl Default for Secondary {
    fn default() -> Self {
        Self {
            longitudinal_stiffness_n_m: 1.73e5,
            lateral_stiffness_n_m: 1.73e5,
            half_lateral_spacing_m: 1.0,
            lateral_damping_n_s_m: 2e4,
            longitudinal_damping_n_s_m: 0.0,
            vertical_stiffness_n_m: 4e5,
            vertical_damping_n_s_m: 2e4,
            height_m: 1.0,
        }
    }
}

/// Where the creep coefficients come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CreepCoefficients {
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

/// FASTSIM's traction bound (config spelling).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FastsimBound {
    /// Kalker's parabolic bound.
    Parabolic,
    /// The Hertzian (elliptic) bound.
    Elliptic,
}

/// FASTSIM's grid layout (config spelling).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FastsimLayout {
    /// Kalker's strips (converges to the continuum simplified theory).
    Strips,
    /// CONTACT's rectangular grid over 1.1 × the ellipse (reproduces CONTACT's FASTSIM runs).
    Contact,
}

/// Creep coefficients, material and the creep-force law.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Creep {
    /// Creep-force law. Default `linear`: the paper's Kalker linear theory (its eq. 6).
    pub law: CreepLawName,
    /// Source of the coefficients. Default `hertz`: the paper says they depend on E, ν and the
    /// ellipse but gives no values.
    pub coefficients: CreepCoefficients,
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
    pub fastsim_bound: FastsimBound,
    /// FASTSIM grid layout. Default `strips`.
    pub fastsim_grid_layout: FastsimLayout,
}

impl Default for Creep {
    fn default() -> Self {
        Self {
            coefficients: CreepCoefficients::Hertz,
            f11_n: None,
            f22_n: None,
            f23_n_m: None,
            f33_n_m2: None,
            youngs_modulus_pa: 2.1e11,
            poisson_ratio: 0.28,
            friction_coefficient: 0.4,
            law: CreepLawName::Linear,
            polach_ka: 1.0,
            polach_ks: 1.0,
            polach_friction_ratio: 1.0,
            polach_friction_decay_s_m: 0.0,
            fastsim_cells_x: 48,
            fastsim_cells_y: 44,
            fastsim_bound: FastsimBound::Parabolic,
            fastsim_grid_layout: FastsimLayout::Strips,
        }
    }
}

/// Restraint of a single wheelset to a frame moving at the vehicle speed (totals).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Restraint {
    /// Lateral stiffness, N/m. Default 0: the paper's §3 wheelset is free.
    pub lateral_stiffness_n_m: f64,
    /// Yaw stiffness, N·m/rad. Default 0 (free wheelset).
    pub yaw_stiffness_n_m_rad: f64,
}

impl Default for Restraint {
    fn default() -> Self {
        Self {
            lateral_stiffness_n_m: 0.0,
            yaw_stiffness_n_m_rad: 0.0,
        }
    }
}

/// Switches for individual physical effects (all on by default).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Effects {
    /// Lateral and yaw components of the normal forces (gravitational stiffness).
    pub gravitational_stiffness: bool,
    /// Spin creepage and the f23, f33 terms.
    pub spin_creep: bool,
    /// Gyroscopic coupling from the spin inertia `Iy` and `V/r0`.
    pub gyroscopic: bool,
}

impl Default for Effects {
    fn default() -> Self {
        Self {
            gravitational_stiffness: true,
            spin_creep: true,
            gyroscopic: true,
        }
    }
}

impl Config {
    /// `δ'0 = δ0 + β`, rad (eq. 5).
    pub fn effective_contact_angle_rad(&self) -> f64 {
        self.contact.central_contact_angle_rad + self.track.rail_inclination_rad.rad()
    }

    /// The two-arc pair these parameters describe (whatever `contact.model` says).
    ///
    /// The config should have been validated ([`load`] does it); an invalid one gives the contact
    /// layer's error.
    pub fn two_arc(&self) -> Result<TwoArc, ContactError> {
        let w = &self.wheelset;
        let c = &self.contact;
        let delta0 = self.effective_contact_angle_rad();
        match (c.equivalent_conicity, c.wheel_transverse_radius_m) {
            (_, Some(r)) => TwoArc::from_wheel_radius(
                w.rolling_radius_m,
                w.contact_half_distance_m,
                c.rail_transverse_radius_m,
                delta0,
                r,
            ),
            (g, None) => TwoArc::from_conicity(
                w.rolling_radius_m,
                w.contact_half_distance_m,
                c.rail_transverse_radius_m,
                delta0,
                g.unwrap_or(f64::NAN),
            ),
        }
    }

    /// The contact geometry this config describes.
    pub fn contact_geometry(&self) -> Result<Box<dyn ContactGeometry>, ContactError> {
        Ok(match self.contact.model {
            ContactModel::Conical => Box::new(Conical::new(
                self.wheelset.rolling_radius_m,
                self.wheelset.contact_half_distance_m,
                self.contact.equivalent_conicity.unwrap_or(f64::NAN),
            )?),
            ContactModel::TwoArcLinear => Box::new(TwoArcLinear::new(self.two_arc()?)),
            ContactModel::TwoArcExact => Box::new(TwoArcExact::new(self.two_arc()?)),
            ContactModel::Profiles => Box::new(self.profile_table()?),
        })
    }

    /// The profile wheelset this config describes (`model = "profiles"`).
    pub fn profile_wheelset(&self) -> Result<ProfileWheelset, ContactError> {
        let c = &self.contact;
        let beta = self.track.rail_inclination_rad.rad();
        let beta_right = self
            .track
            .rail_inclination_right_rad
            .map_or(beta, |b| b.rad());
        let side = |wheel_key: &'static str,
                    wheel: &str,
                    rail_key: &'static str,
                    rail: &str,
                    beta: f64,
                    r0: f64|
         -> Result<WheelOnRail, ContactError> {
            let smooth = |p: profile::Profile, rms: Option<f64>, key: &'static str| match rms {
                Some(rms) => p.smoothed(rms).map_err(|e| ContactError::Profile {
                    key,
                    message: e.to_string(),
                }),
                None => Ok(p),
            };
            let (wheel_name, rail_name) = (wheel, rail);
            let wheel =
                profile::source::load(wheel, beta).map_err(|message| ContactError::Profile {
                    key: wheel_key,
                    message,
                })?;
            profile::source::check_wheel(&wheel).map_err(|e| ContactError::Profile {
                key: wheel_key,
                message: format!("{wheel_name}: {e}"),
            })?;
            let wheel = smooth(
                wheel,
                c.wheel_profile_smoothing_m,
                "contact.wheel_profile_smoothing_m",
            )?;
            let rail =
                profile::source::load(rail, beta).map_err(|message| ContactError::Profile {
                    key: rail_key,
                    message,
                })?;
            profile::source::check_rail(&rail).map_err(|e| ContactError::Profile {
                key: rail_key,
                message: format!("{rail_name}: {e}"),
            })?;
            let rail = smooth(
                rail,
                c.rail_profile_smoothing_m,
                "contact.rail_profile_smoothing_m",
            )?;
            let offset =
                profile::track::centred_offset(&rail, self.track.gauge_m, c.back_to_back_m).ok_or(
                    ContactError::Profile {
                        key: rail_key,
                        message: "the rail head does not reach 14 mm below its top on the \
                                  gauge side, so the gauge point is undefined"
                            .into(),
                    },
                )?;
            Ok(WheelOnRail {
                wheel,
                rail,
                rolling_radius_m: r0,
                rail_offset_m: offset,
            })
        };
        let r0 = self.wheelset.rolling_radius_m;
        let left = side(
            "contact.wheel_profile",
            &c.wheel_profile,
            "contact.rail_profile",
            &c.rail_profile,
            beta,
            r0,
        )?;
        let right = side(
            if c.wheel_profile_right.is_some() {
                "contact.wheel_profile_right"
            } else {
                "contact.wheel_profile"
            },
            c.wheel_profile_right.as_deref().unwrap_or(&c.wheel_profile),
            if c.rail_profile_right.is_some() {
                "contact.rail_profile_right"
            } else {
                "contact.rail_profile"
            },
            c.rail_profile_right.as_deref().unwrap_or(&c.rail_profile),
            beta_right,
            c.rolling_radius_right_m.unwrap_or(r0),
        )?;
        Ok(ProfileWheelset::asymmetric(left, right, c.back_to_back_m))
    }

    /// The contact table over ±`profile_table_y_max_m` (`model = "profiles"`).
    pub fn profile_table(&self) -> Result<ContactTable, ContactError> {
        let c = &self.contact;
        let ys = crate::contact::symmetric_grid(c.profile_table_y_max_m, c.profile_table_step_m)?;
        ContactTable::new(&self.profile_wheelset()?, &ys)
    }

    /// The creep-force law this config selects.
    pub fn creep_law(&self) -> Result<Box<dyn CreepLaw>, CreepError> {
        let c = &self.creep;
        Ok(match c.law {
            CreepLawName::Linear => Box::new(LinearKalker),
            CreepLawName::ShenHedrickElkins => Box::new(ShenHedrickElkins),
            CreepLawName::Polach => Box::new(self.polach()?),
            CreepLawName::Fastsim => Box::new(self.fastsim()?),
        })
    }

    /// Polach's law with this config's parameters.
    pub fn polach(&self) -> Result<Polach, CreepError> {
        let c = &self.creep;
        Polach::new(
            c.polach_ka,
            c.polach_ks,
            c.polach_friction_ratio,
            c.polach_friction_decay_s_m,
        )
    }

    /// FASTSIM with this config's grid.
    pub fn fastsim(&self) -> Result<Fastsim, CreepError> {
        let c = &self.creep;
        Fastsim::new(
            c.fastsim_cells_x,
            c.fastsim_cells_y,
            match c.fastsim_bound {
                FastsimBound::Parabolic => TractionBound::Parabolic,
                FastsimBound::Elliptic => TractionBound::Elliptic,
            },
            match c.fastsim_grid_layout {
                FastsimLayout::Strips => GridLayout::Strips,
                FastsimLayout::Contact => GridLayout::Contact,
            },
        )
    }

    /// Hertz ellipse, Kalker's coefficients (with `coefficients = "hertz"`) and the
    /// f-coefficients of one contact with curvature half-sums `A`, `B` (1/m) and normal load `N`.
    pub fn contact_mechanics(
        &self,
        a_per_m: f64,
        b_per_m: f64,
        normal_load_n: f64,
    ) -> Result<ContactMechanics, CreepError> {
        let c = &self.creep;
        let ellipse = hertz(
            a_per_m,
            b_per_m,
            normal_load_n,
            c.youngs_modulus_pa,
            c.poisson_ratio,
        )?;
        Ok(match c.coefficients {
            CreepCoefficients::Hertz => {
                let k = kalker_coefficients(ellipse.a_m / ellipse.b_m, c.poisson_ratio)?;
                let g = shear_modulus(c.youngs_modulus_pa, c.poisson_ratio);
                ContactMechanics {
                    ellipse,
                    kalker: Some(k),
                    coefficients: crate::creep::CreepCoefficients::from_kalker(
                        ellipse.a_m,
                        ellipse.b_m,
                        g,
                        &k,
                    )?,
                }
            }
            CreepCoefficients::Given => ContactMechanics {
                ellipse,
                kalker: None,
                coefficients: self.given_coefficients(),
            },
        })
    }

    /// The f-coefficients of `[creep]` (zero where not given; validation requires all four with
    /// `coefficients = "given"`).
    fn given_coefficients(&self) -> crate::creep::CreepCoefficients {
        let c = &self.creep;
        crate::creep::CreepCoefficients {
            f11_n: c.f11_n.unwrap_or(0.0),
            f22_n: c.f22_n.unwrap_or(0.0),
            f23_n_m: c.f23_n_m.unwrap_or(0.0),
            f33_n_m2: c.f33_n_m2.unwrap_or(0.0),
        }
    }

    /// The creep model (law, coefficient source, friction) the vehicle analyses use.
    pub fn creep_model(&self) -> Result<CreepModel, CreepError> {
        let c = &self.creep;
        let source = match c.coefficients {
            CreepCoefficients::Hertz => CoefficientSource::Hertz {
                youngs_modulus_pa: c.youngs_modulus_pa,
                poisson_ratio: c.poisson_ratio,
            },
            CreepCoefficients::Given => CoefficientSource::Given {
                coefficients: self.given_coefficients(),
                youngs_modulus_pa: c.youngs_modulus_pa,
                poisson_ratio: c.poisson_ratio,
            },
        };
        Ok(CreepModel {
            law: self.creep_law()?,
            source,
            friction: c.friction_coefficient,
        })
    }

    /// The bogie parameters in the totals the equilibrium needs.
    pub fn bogie_parameters(&self) -> BogieParameters {
        let (w, b, cb, p, s) = (
            &self.wheelset,
            &self.bogie,
            &self.car_body,
            &self.primary,
            &self.secondary,
        );
        BogieParameters {
            wheelset_mass_kg: w.mass_kg,
            axle_load_n: w.load_kg * GRAVITY_M_S2,
            rolling_radius_m: w.rolling_radius_m,
            bogie_mass_kg: b.mass_kg,
            body_share_kg: 0.5 * cb.mass_kg,
            half_wheelbase_m: b.half_wheelbase_m,
            half_bogie_distance_m: cb.half_bogie_distance_m,
            primary_lateral_n_m: 2.0 * p.lateral_stiffness_n_m,
            primary_yaw_n_m_rad: 2.0
                * p.longitudinal_stiffness_n_m
                * p.half_lateral_spacing_m.powi(2),
            secondary_yaw_n_m_rad: 2.0
                * s.longitudinal_stiffness_n_m
                * s.half_lateral_spacing_m.powi(2),
            secondary_lateral_n_m: 2.0 * s.lateral_stiffness_n_m,
        }
    }

    /// The steady-curving model of this config.
    pub fn curving_model(&self) -> Result<CurvingModel, ModelError> {
        Ok(CurvingModel {
            bogie: self.bogie_parameters(),
            geometry: self.contact_geometry()?,
            creep: self.creep_model()?,
            effects: ContactEffects {
                gravitational_stiffness: self.effects.gravitational_stiffness,
                spin_creep: self.effects.spin_creep,
            },
            flangeway_clearance_m: self.contact.flangeway_clearance_m,
            rail_centre_distance_m: 2.0 * self.wheelset.contact_half_distance_m,
        })
    }

    /// The curve of `[track]` at the speed of `[operation]`.
    pub fn curve_case(&self) -> CurveCase {
        CurveCase {
            radius_m: self.track.curve_radius_m,
            speed_m_s: self.operation.speed_m_s,
            cant_m: self.track.cant_m,
        }
    }
}

/// The linear models of the stability analysis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum StabilityModel {
    /// The paper's free wheelset (§3).
    FreeWheelset,
    /// The wheelset on `[restraint]` springs to a frame moving at V.
    RestrainedWheelset,
    /// Bogie frame and two wheelsets, the body moving straight.
    Bogie,
    /// The paper's 17 degrees of freedom: car body and two bogies (lateral, yaw, roll), four
    /// wheelsets (lateral, yaw; roll tied).
    Vehicle,
}

impl Config {
    /// The centred contact of the configured geometry: slopes by central differences at the
    /// centre, or by harmonic linearisation at `contact.linearisation_amplitude_m` (always for
    /// profiles, at 3 mm unless set).
    pub fn centred_contact(&self) -> Result<CentredContact, ContactError> {
        self.centred_contact_of(self.contact_geometry()?.as_ref())
    }

    /// [`Config::centred_contact`] of a geometry already built from this config.
    fn centred_contact_of(
        &self,
        geometry: &dyn ContactGeometry,
    ) -> Result<CentredContact, ContactError> {
        match self.linearisation_amplitude_m() {
            Some(a) => CentredContact::harmonic(geometry, a),
            None => CentredContact::from_geometry(geometry),
        }
    }

    /// What the linear models take from the contact: the centred contact and the centred creep
    /// coefficients, from one build of the geometry (a profile table is the costly part).
    pub fn linearisation(
        &self,
    ) -> Result<(CentredContact, crate::creep::CreepCoefficients), ModelError> {
        let geometry = self.contact_geometry()?;
        Ok((
            self.centred_contact_of(geometry.as_ref())?,
            self.creep_coefficients_of(geometry.as_ref())?,
        ))
    }

    /// The amplitude of the harmonic linearisation in use, m (`None`: centred derivatives).
    pub fn linearisation_amplitude_m(&self) -> Option<f64> {
        match (self.contact.linearisation_amplitude_m, self.contact.model) {
            (Some(a), _) => Some(a),
            (None, ContactModel::Profiles) => Some(PROFILE_LINEARISATION_AMPLITUDE_M),
            (None, _) => None,
        }
    }

    /// Creep coefficients of the centred wheel: given, or Hertz under `N = W·g/(2·cos δ'0)`.
    pub fn centred_creep_coefficients(
        &self,
    ) -> Result<crate::creep::CreepCoefficients, ModelError> {
        if self.creep.coefficients == CreepCoefficients::Given {
            return Ok(self.given_coefficients());
        }
        self.creep_coefficients_of(self.contact_geometry()?.as_ref())
    }

    /// [`Config::centred_creep_coefficients`] on a geometry already built from this config.
    fn creep_coefficients_of(
        &self,
        geometry: &dyn ContactGeometry,
    ) -> Result<crate::creep::CreepCoefficients, ModelError> {
        if self.creep.coefficients == CreepCoefficients::Given {
            return Ok(self.given_coefficients());
        }
        let centre = geometry.evaluate(0.0, 0.0)?;
        let k = centre.left.curvatures.ok_or(CreepError::Invalid {
            name: "contact curvature",
            value: f64::NAN,
            rule: "the contact model has none (knife-edge rails)",
        })?;
        let n = self.wheelset.load_kg * GRAVITY_M_S2 / (2.0 * centre.left.contact_angle_rad.cos());
        Ok(self
            .contact_mechanics(k.a_per_m(), k.b_per_m(), n)?
            .coefficients)
    }

    /// The wheelset's linear matrices with the given coefficients.
    pub fn wheelset_matrices_with(
        &self,
        coefficients: &crate::creep::CreepCoefficients,
    ) -> Result<WheelsetMatrices, ModelError> {
        Ok(self.wheelset_matrices_of(&self.centred_contact()?, coefficients))
    }

    /// The wheelset's linear matrices about `centre` with the given coefficients.
    fn wheelset_matrices_of(
        &self,
        centre: &CentredContact,
        coefficients: &crate::creep::CreepCoefficients,
    ) -> WheelsetMatrices {
        let w = &self.wheelset;
        wheelset_matrices(
            centre,
            &WheelsetInertia {
                mass_kg: w.mass_kg,
                roll_inertia_kg_m2: w.roll_inertia_kg_m2,
                spin_inertia_kg_m2: w.spin_inertia_kg_m2,
                yaw_inertia_kg_m2: w.yaw_inertia_kg_m2,
                load_n: w.load_kg * GRAVITY_M_S2,
            },
            coefficients,
            LinearEffects {
                gravitational_stiffness: self.effects.gravitational_stiffness,
                spin_creep: self.effects.spin_creep,
                gyroscopic: self.effects.gyroscopic,
            },
        )
    }

    /// The linear system of a stability model.
    pub fn stability_system(&self, model: StabilityModel) -> Result<LinearSystem, ModelError> {
        let (centre, f) = self.linearisation()?;
        Ok(self.stability_system_of(model, &centre, &f))
    }

    /// [`Config::stability_system`] with the creep coefficients given.
    pub fn stability_system_with(
        &self,
        model: StabilityModel,
        f: &crate::creep::CreepCoefficients,
    ) -> Result<LinearSystem, ModelError> {
        Ok(self.stability_system_of(model, &self.centred_contact()?, f))
    }

    /// [`Config::stability_system`] about a centred contact and with creep coefficients already
    /// at hand ([`Config::linearisation`]).
    pub fn stability_system_of(
        &self,
        model: StabilityModel,
        centre: &CentredContact,
        f: &crate::creep::CreepCoefficients,
    ) -> LinearSystem {
        let ws = self.wheelset_matrices_of(centre, f);
        match model {
            StabilityModel::FreeWheelset | StabilityModel::RestrainedWheelset => {
                let mut s = LinearSystem::zeros(&["wheelset lateral", "wheelset yaw"]);
                s.add_wheelset(0, 1, &ws);
                if model == StabilityModel::RestrainedWheelset {
                    let r = &self.restraint;
                    s.add_coupling(&[(0, 1.0)], r.lateral_stiffness_n_m, 0.0);
                    s.add_coupling(&[(1, 1.0)], r.yaw_stiffness_n_m_rad, 0.0);
                }
                s
            }
            StabilityModel::Bogie => {
                let mut s = LinearSystem::zeros(&[
                    "bogie lateral",
                    "bogie yaw",
                    "leading wheelset lateral",
                    "leading wheelset yaw",
                    "trailing wheelset lateral",
                    "trailing wheelset yaw",
                ]);
                let (p, sec, b) = (&self.primary, &self.secondary, &self.bogie);
                s.add_mass(0, b.mass_kg);
                s.add_mass(1, b.yaw_inertia_kg_m2);
                let a = b.half_wheelbase_m;
                for (iy, ia, x) in [(2, 3, a), (4, 5, -a)] {
                    s.add_wheelset(iy, ia, &ws);
                    s.add_coupling(
                        &[(iy, 1.0), (0, -1.0), (1, -x)],
                        2.0 * p.lateral_stiffness_n_m,
                        2.0 * p.lateral_damping_n_s_m,
                    );
                    let b2 = p.half_lateral_spacing_m.powi(2);
                    s.add_coupling(
                        &[(ia, 1.0), (1, -1.0)],
                        2.0 * p.longitudinal_stiffness_n_m * b2,
                        2.0 * p.longitudinal_damping_n_s_m * b2,
                    );
                }
                let b2 = sec.half_lateral_spacing_m.powi(2);
                s.add_coupling(
                    &[(0, 1.0)],
                    2.0 * sec.lateral_stiffness_n_m,
                    2.0 * sec.lateral_damping_n_s_m,
                );
                s.add_coupling(
                    &[(1, 1.0)],
                    2.0 * sec.longitudinal_stiffness_n_m * b2,
                    2.0 * sec.longitudinal_damping_n_s_m * b2,
                );
                s
            }
            StabilityModel::Vehicle => self.vehicle_system(&ws, centre.roll_coefficient),
        }
    }

    /// The 17-DOF vehicle (docs/model.md §6.2).
    fn vehicle_system(&self, ws: &WheelsetMatrices, roll_coefficient: f64) -> LinearSystem {
        let mut names: Vec<String> =
            vec!["body lateral".into(), "body yaw".into(), "body roll".into()];
        for k in ["leading", "trailing"] {
            for d in ["lateral", "yaw", "roll"] {
                names.push(format!("{k} bogie {d}"));
            }
        }
        for k in ["leading", "trailing"] {
            for i in ["leading", "trailing"] {
                names.push(format!("{k} bogie {i} wheelset lateral"));
                names.push(format!("{k} bogie {i} wheelset yaw"));
            }
        }
        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
        let mut s = LinearSystem::zeros(&refs);
        let (p, sec, b, cb) = (&self.primary, &self.secondary, &self.bogie, &self.car_body);
        let r0 = self.wheelset.rolling_radius_m;
        let h1 = b.centre_of_gravity_height_m - r0; // bogie CG above the axles
        let h_bs = sec.height_m - b.centre_of_gravity_height_m; // secondary above bogie CG
        let h_cs = cb.centre_of_gravity_height_m - sec.height_m; // body CG above secondary
        s.add_mass(0, cb.mass_kg);
        s.add_mass(1, cb.yaw_inertia_kg_m2);
        s.add_mass(2, cb.roll_inertia_kg_m2);
        let (bp2, bs2) = (
            p.half_lateral_spacing_m.powi(2),
            sec.half_lateral_spacing_m.powi(2),
        );
        for (k, xk) in [
            (0usize, cb.half_bogie_distance_m),
            (1, -cb.half_bogie_distance_m),
        ] {
            let (by, ba, br) = (3 + 3 * k, 4 + 3 * k, 5 + 3 * k);
            s.add_mass(by, b.mass_kg);
            s.add_mass(ba, b.yaw_inertia_kg_m2);
            s.add_mass(br, b.roll_inertia_kg_m2);
            // Secondary: bogie point above its CG, body point below its CG.
            s.add_coupling(
                &[(by, 1.0), (br, -h_bs), (0, -1.0), (1, -xk), (2, -h_cs)],
                2.0 * sec.lateral_stiffness_n_m,
                2.0 * sec.lateral_damping_n_s_m,
            );
            s.add_coupling(
                &[(ba, 1.0), (1, -1.0)],
                2.0 * sec.longitudinal_stiffness_n_m * bs2,
                2.0 * sec.longitudinal_damping_n_s_m * bs2,
            );
            s.add_coupling(
                &[(br, 1.0), (2, -1.0)],
                2.0 * sec.vertical_stiffness_n_m * bs2,
                2.0 * sec.vertical_damping_n_s_m * bs2,
            );
            let a = b.half_wheelbase_m;
            for (i, xi) in [(0usize, a), (1, -a)] {
                let (wy, wa) = (9 + 4 * k + 2 * i, 10 + 4 * k + 2 * i);
                s.add_wheelset(wy, wa, ws);
                s.add_coupling(
                    &[(wy, 1.0), (by, -1.0), (ba, -xi), (br, -h1)],
                    2.0 * p.lateral_stiffness_n_m,
                    2.0 * p.lateral_damping_n_s_m,
                );
                s.add_coupling(
                    &[(wa, 1.0), (ba, -1.0)],
                    2.0 * p.longitudinal_stiffness_n_m * bp2,
                    2.0 * p.longitudinal_damping_n_s_m * bp2,
                );
                // Bogie roll against the wheelset's roll ψ = Γ·y.
                s.add_coupling(
                    &[(br, 1.0), (wy, -roll_coefficient)],
                    2.0 * p.vertical_stiffness_n_m * bp2,
                    2.0 * p.vertical_damping_n_s_m * bp2,
                );
            }
        }
        s
    }
}

/// A model that cannot be built from a (validated) config.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ModelError {
    /// The contact geometry.
    #[error(transparent)]
    Contact(#[from] ContactError),
    /// The creep model.
    #[error(transparent)]
    Creep(#[from] CreepError),
}

/// The contact mechanics of one contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactMechanics {
    /// The Hertz ellipse.
    pub ellipse: HertzContact,
    /// Kalker's coefficients (`None` when the f's are given).
    pub kalker: Option<KalkerCoefficients>,
    /// The f-coefficients used.
    pub coefficients: crate::creep::CreepCoefficients,
}
