//! The contact and track sections of the configuration: the contact-geometry model and its
//! parameters (two arcs, cone, real profiles) and the track (inclination, curve, cant, gauge).

use super::Inclination;
use crate::contact::two_arc::Tread;
use serde::{Deserialize, Serialize};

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
    /// (EN 15302 case E2, `crates/raildyn/data/en15302/E2_delta_r.csv`).
    pub flangeway_clearance_m: f64,
    /// Wheel profile for `model = "profiles"`: `s1002` (generated), a wheel that ships with
    /// raildyn (`mbench-s1002`, `uic519-a`, `uic519-b`, `uic519-h`, `uic519-i`;
    /// `crates/raildyn/data/README.md`) or a file (`.prw`, `.ban`, or two columns `y z` in mm;
    /// UIC 519 frame, S from the tape circle toward the field side). A relative path is taken from
    /// the working directory. Default `s1002`.
    pub wheel_profile: String,
    /// Rail profile for `model = "profiles"`: `60e1` (generated, inclined by
    /// `track.rail_inclination_rad`), a rail that ships with raildyn (`mbench-uic60`,
    /// `mbench-uic60-ban`: 60E1 at 1:40; `uic519-rail-a`: at 1:20) or a file (`.prr`, `.ban`, two
    /// columns in mm); the shipped rails and files are already in their inclined local frame (s
    /// from the top toward the field side, z up). Default `60e1`.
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
    /// Default 0.010: past the S1002 flange contact at ≈6.3 mm.
    pub profile_table_y_max_m: f64,
    /// Step of the profile contact table, m. Default 0.00005: the table's error under that of
    /// the profiles' own splines (docs/model.md §11).
    pub profile_table_step_m: f64,
    /// Amplitude A of the harmonic (quasi-)linearisation of the contact geometry for the linear
    /// stability models, m: each slope (γe, Γ, k_δ, z_yy) becomes the gain of its function's
    /// fundamental over `y = A·sin θ` (`CentredContact::harmonic`). Unset: the derivatives at the
    /// centre for the analytic models, and 0.003 for `profiles` (EN 14363's equivalent conicity
    /// is taken at 3 mm; real profiles have contact jumps and no slope at the centre).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub linearisation_amplitude_m: Option<f64>,
    /// What the linear stability models linearise: `geometry` (default; the paper's: the rigid
    /// contact geometry's slopes at the centre, or over the harmonic motion of
    /// `linearisation_amplitude_m`) or `elastic` (real profiles in elastic contact only: the
    /// Jacobian of the time domain's nonlinear wheelset equations at the centred state, its
    /// patches balanced in height and roll, with the configured creep law's slope at zero
    /// creepage; docs/model.md §13.6).
    pub linearisation: Linearisation,
    /// Smooth the wheel profiles (both wheels) for measured data: the RMS deviation, m, that
    /// the cubic smoothing spline keeps from the points (`Profile::smoothed`). Unset: the points
    /// are interpolated. A few µm suit a MiniProf measurement.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wheel_profile_smoothing_m: Option<f64>,
    /// The same for the rail profiles.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rail_profile_smoothing_m: Option<f64>,
    /// Normal contact: `auto` (elastic for real profiles, rigid for the analytic models),
    /// `rigid` (one contact point per wheel, its load from equilibrium) or `elastic` (real
    /// profiles only: multi-point contact, loads from the interpenetration by Hertz's strip
    /// stiffness, docs/model.md §12). Default `auto`.
    pub normal: NormalContact,
    /// Factor on the interpenetration of the elastic contact, (0, 1]: 1 is Hertz's; the
    /// virtual-penetration methods of non-Hertzian contact take about 0.55 for the patch's
    /// shape (Kik & Piotrowski 2008). Default 1.
    pub penetration_reduction: f64,
    /// Whether the time domain evaluates the elastic contact from a table over each wheel's
    /// lateral position and roll, with the penetration at run time (`true`, default: 0.2–0.4 µs
    /// a wheel, the time domain 3–6× faster), or by the direct strip search at every evaluation
    /// (`false`: 2–6 µs). Poses outside the table and its cells that disagree with the direct
    /// search use the direct search either way, with a step of about 4e-4 of a wheel's load
    /// where they hand over. Steady curving, which balances its bodies to 1e-9, starts a cold
    /// solve from the table's equilibrium and ends on the direct search; `raildyn contact`
    /// always uses the direct search (docs/model.md §12.9).
    pub elastic_table: bool,
    /// Whether the analytic models (two arcs, cone) have a flange: `true` (default) gives them
    /// one at `flangeway_clearance_m` with the flank angle `flange_angle_rad`; `false` keeps the
    /// paper's treads without end (their wheelsets then run past the clearance unhindered).
    /// Real profiles have their own.
    pub flange: bool,
    /// `γ_f`, the flank angle of the flange the analytic models get (two arcs, cone), rad: it
    /// touches the rail's gauge corner past `flangeway_clearance_m`, loaded by Hertz for its
    /// approach (docs/model.md §12.8). Default 70° (1.2217 rad), S1002's flank.
    pub flange_angle_rad: f64,
}

/// How the normal contact is modelled (`contact.normal`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum NormalContact {
    /// Elastic for `profiles`, rigid for the analytic models.
    Auto,
    /// One contact point per wheel, its normal load a constraint force.
    Rigid,
    /// Elastic multi-point contact (real profiles).
    Elastic,
}

impl NormalContact {
    /// The config spelling.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Auto => "auto",
            Self::Rigid => "rigid",
            Self::Elastic => "elastic",
        }
    }
}

/// What the linear models linearise (`contact.linearisation`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Linearisation {
    /// The rigid contact geometry (centred slopes or the harmonic linearisation).
    Geometry,
    /// The nonlinear equations in elastic contact, differentiated at the centred state.
    Elastic,
    /// The nonlinear equations the time domain integrates, differentiated at the centred state,
    /// on any geometry and with any creep law (the creep coefficients' change with the pose and
    /// the load included, which the geometry's linearisation leaves out); on real profiles in
    /// elastic contact the same as `elastic`.
    Jacobian,
}

impl Linearisation {
    /// The config spelling.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Geometry => "geometry",
            Self::Elastic => "elastic",
            Self::Jacobian => "jacobian",
        }
    }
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
            linearisation: Linearisation::Geometry,
            wheel_profile_smoothing_m: None,
            rail_profile_smoothing_m: None,
            normal: NormalContact::Auto,
            penetration_reduction: 1.0,
            elastic_table: true,
            flange: true,
            flange_angle_rad: 70.0f64.to_radians(),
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

impl Contact {
    /// The tread of the two-arc models: the conicity when given, else the wheel radius (exactly
    /// one of them is given in a validated config).
    pub fn tread(&self) -> Tread {
        match (self.equivalent_conicity, self.wheel_transverse_radius_m) {
            (_, Some(r)) => Tread::WheelRadius(r),
            (g, None) => Tread::Conicity(g.unwrap_or(f64::NAN)),
        }
    }
}

impl Contact {
    /// Whether the elastic multi-point contact is used (`normal = "elastic"`, or `"auto"` with
    /// real profiles).
    pub fn is_elastic(&self) -> bool {
        match self.normal {
            NormalContact::Elastic => true,
            NormalContact::Rigid => false,
            NormalContact::Auto => self.model == ContactModel::Profiles,
        }
    }
}
