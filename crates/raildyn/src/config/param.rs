//! Typed parameters: one [`Param`] for every key of the model, named by the same dotted key as
//! the TOML (`track.curve_radius_m`, `primary.longitudinal_stiffness_n_m`, …), and the one place
//! where `key=value` text becomes a typed change of a [`Config`] ([`Assignment::parse`], used by
//! `--set`, by the sweeps' `--param` and by the config loader).
//!
//! [`Config::with`] changes one parameter and validates the result exactly as loading does;
//! [`Config::with_all`] changes several and validates once; [`Config::set`] changes one without
//! validating (for a series of changes closed by [`Config::validate`]). Giving one of
//! `contact.equivalent_conicity` and `contact.wheel_transverse_radius_m` unsets the other (they
//! are two ways of giving one quantity). No TOML text is written or parsed to change a parameter.

use super::{Config, ConfigError, Location};
use toml::Value;

macro_rules! params {
    ($( $variant:ident => $section:ident . $field:ident : $kind:ident ; )*) => {
        /// A parameter of the model, named by its dotted config key (the variant's doc).
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
        #[non_exhaustive]
        pub enum Param {
            $(
                #[doc = concat!("`", stringify!($section), ".", stringify!($field), "`")]
                $variant,
            )*
        }

        impl Param {
            /// Every parameter, section by section in the order of the config file.
            pub const ALL: &'static [Param] = &[$(Param::$variant),*];

            /// The dotted key, e.g. `"track.curve_radius_m"`.
            pub fn key(self) -> &'static str {
                match self {
                    $(Param::$variant => concat!(stringify!($section), ".", stringify!($field)),)*
                }
            }

            /// Puts `value` into the field (serde's typing, so the messages are those of a
            /// file); `Err` with serde's message.
            fn store(self, c: &mut Config, value: Value) -> Result<(), String> {
                match self {
                    $(Param::$variant => param_store!($kind, c.$section.$field, value),)*
                }
            }

            /// The current value (`None` for an unset optional key).
            pub fn get(self, c: &Config) -> Option<Value> {
                match self {
                    $(Param::$variant => param_get!($kind, c.$section.$field),)*
                }
            }
        }
    };
}

macro_rules! param_store {
    (v, $place:expr, $value:ident) => {{
        $place = $value
            .try_into()
            .map_err(|e: toml::de::Error| e.message().to_string())?;
        Ok(())
    }};
    (o, $place:expr, $value:ident) => {{
        $place = Some(
            $value
                .try_into()
                .map_err(|e: toml::de::Error| e.message().to_string())?,
        );
        Ok(())
    }};
}

macro_rules! param_get {
    (v, $place:expr) => {
        Value::try_from(&$place).ok()
    };
    (o, $place:expr) => {
        $place.as_ref().and_then(|v| Value::try_from(v).ok())
    };
}

params! {
    WheelsetMassKg => wheelset.mass_kg: v;
    WheelsetRollInertiaKgM2 => wheelset.roll_inertia_kg_m2: v;
    WheelsetSpinInertiaKgM2 => wheelset.spin_inertia_kg_m2: v;
    WheelsetYawInertiaKgM2 => wheelset.yaw_inertia_kg_m2: v;
    WheelsetRollingRadiusM => wheelset.rolling_radius_m: v;
    WheelsetContactHalfDistanceM => wheelset.contact_half_distance_m: v;
    WheelsetLoadKg => wheelset.load_kg: v;
    ContactModel => contact.model: v;
    ContactRailTransverseRadiusM => contact.rail_transverse_radius_m: v;
    ContactCentralContactAngleRad => contact.central_contact_angle_rad: v;
    ContactEquivalentConicity => contact.equivalent_conicity: o;
    ContactWheelTransverseRadiusM => contact.wheel_transverse_radius_m: o;
    ContactFlangewayClearanceM => contact.flangeway_clearance_m: v;
    ContactWheelProfile => contact.wheel_profile: v;
    ContactRailProfile => contact.rail_profile: v;
    ContactBackToBackM => contact.back_to_back_m: v;
    ContactWheelProfileRight => contact.wheel_profile_right: o;
    ContactRailProfileRight => contact.rail_profile_right: o;
    ContactRollingRadiusRightM => contact.rolling_radius_right_m: o;
    ContactProfileTableYMaxM => contact.profile_table_y_max_m: v;
    ContactProfileTableStepM => contact.profile_table_step_m: v;
    ContactLinearisationAmplitudeM => contact.linearisation_amplitude_m: o;
    ContactLinearisation => contact.linearisation: v;
    ContactWheelProfileSmoothingM => contact.wheel_profile_smoothing_m: o;
    ContactRailProfileSmoothingM => contact.rail_profile_smoothing_m: o;
    ContactNormal => contact.normal: v;
    ContactPenetrationReduction => contact.penetration_reduction: v;
    ContactElasticTable => contact.elastic_table: v;
    ContactFlange => contact.flange: v;
    ContactFlangeAngleRad => contact.flange_angle_rad: v;
    TrackRailInclinationRad => track.rail_inclination_rad: v;
    TrackCurveRadiusM => track.curve_radius_m: v;
    TrackCantM => track.cant_m: v;
    TrackGaugeM => track.gauge_m: v;
    TrackRailInclinationRightRad => track.rail_inclination_right_rad: o;
    BogieMassKg => bogie.mass_kg: v;
    BogieYawInertiaKgM2 => bogie.yaw_inertia_kg_m2: v;
    BogieRollInertiaKgM2 => bogie.roll_inertia_kg_m2: v;
    BogiePitchInertiaKgM2 => bogie.pitch_inertia_kg_m2: v;
    BogieHalfWheelbaseM => bogie.half_wheelbase_m: v;
    BogieCentreOfGravityHeightM => bogie.centre_of_gravity_height_m: v;
    CarBodyMassKg => car_body.mass_kg: v;
    CarBodyYawInertiaKgM2 => car_body.yaw_inertia_kg_m2: v;
    CarBodyRollInertiaKgM2 => car_body.roll_inertia_kg_m2: v;
    CarBodyPitchInertiaKgM2 => car_body.pitch_inertia_kg_m2: v;
    CarBodyHalfBogieDistanceM => car_body.half_bogie_distance_m: v;
    CarBodyCentreOfGravityHeightM => car_body.centre_of_gravity_height_m: v;
    PrimaryLongitudinalStiffnessNM => primary.longitudinal_stiffness_n_m: v;
    PrimaryLateralStiffnessNM => primary.lateral_stiffness_n_m: v;
    PrimaryHalfLateralSpacingM => primary.half_lateral_spacing_m: v;
    PrimaryLateralDampingNSM => primary.lateral_damping_n_s_m: v;
    PrimaryLongitudinalDampingNSM => primary.longitudinal_damping_n_s_m: v;
    PrimaryVerticalStiffnessNM => primary.vertical_stiffness_n_m: v;
    PrimaryVerticalDampingNSM => primary.vertical_damping_n_s_m: v;
    SecondaryLongitudinalStiffnessNM => secondary.longitudinal_stiffness_n_m: v;
    SecondaryLateralStiffnessNM => secondary.lateral_stiffness_n_m: v;
    SecondaryHalfLateralSpacingM => secondary.half_lateral_spacing_m: v;
    SecondaryLateralDampingNSM => secondary.lateral_damping_n_s_m: v;
    SecondaryLongitudinalDampingNSM => secondary.longitudinal_damping_n_s_m: v;
    SecondaryVerticalStiffnessNM => secondary.vertical_stiffness_n_m: v;
    SecondaryVerticalDampingNSM => secondary.vertical_damping_n_s_m: v;
    SecondaryHeightM => secondary.height_m: v;
    SecondaryYawDamperDampingNSM => secondary.yaw_damper_damping_n_s_m: v;
    SecondaryYawDamperBlowOffForceN => secondary.yaw_damper_blow_off_force_n: o;
    SecondaryYawDamperHalfSpacingM => secondary.yaw_damper_half_spacing_m: v;
    SecondaryBumpStopClearanceM => secondary.bump_stop_clearance_m: o;
    SecondaryBumpStopStiffnessNM => secondary.bump_stop_stiffness_n_m: v;
    CreepLaw => creep.law: o;
    CreepCoefficients => creep.coefficients: v;
    CreepF11N => creep.f11_n: o;
    CreepF22N => creep.f22_n: o;
    CreepF23NM => creep.f23_n_m: o;
    CreepF33NM2 => creep.f33_n_m2: o;
    CreepYoungsModulusPa => creep.youngs_modulus_pa: v;
    CreepPoissonRatio => creep.poisson_ratio: v;
    CreepFrictionCoefficient => creep.friction_coefficient: v;
    CreepPolachKa => creep.polach_ka: v;
    CreepPolachKs => creep.polach_ks: v;
    CreepPolachFrictionRatio => creep.polach_friction_ratio: v;
    CreepPolachFrictionDecaySM => creep.polach_friction_decay_s_m: v;
    CreepFastsimCellsX => creep.fastsim_cells_x: v;
    CreepFastsimCellsY => creep.fastsim_cells_y: v;
    CreepFastsimBound => creep.fastsim_bound: v;
    CreepFastsimGridLayout => creep.fastsim_grid_layout: v;
    CreepFastsimFlexibility => creep.fastsim_flexibility: v;
    RestraintLateralStiffnessNM => restraint.lateral_stiffness_n_m: v;
    RestraintYawStiffnessNMRad => restraint.yaw_stiffness_n_m_rad: v;
    EffectsGravitationalStiffness => effects.gravitational_stiffness: v;
    EffectsSpinCreep => effects.spin_creep: v;
    EffectsGyroscopic => effects.gyroscopic: v;
    EffectsSpinPrestress => effects.spin_prestress: v;
    OperationSpeedMS => operation.speed_m_s: v;
    VehiclePreset => vehicle.preset: o;
}

/// The sections of the config, in the order of the file.
const SECTIONS: [&str; 12] = [
    "wheelset",
    "contact",
    "track",
    "bogie",
    "car_body",
    "primary",
    "secondary",
    "creep",
    "restraint",
    "effects",
    "operation",
    "vehicle",
];

impl Param {
    /// The parameter of a dotted key as the config spells it (`None` for an unknown key).
    pub fn from_key(key: &str) -> Option<Param> {
        Self::ALL.iter().copied().find(|p| p.key() == key)
    }

    /// The section, e.g. `"track"`.
    pub fn section(self) -> &'static str {
        self.key().split_once('.').map_or("", |s| s.0)
    }

    /// Whether the key's value is text whatever it looks like: a profile's name or file (`60e1`
    /// is the rail, not the number 600), a preset's name.
    pub fn is_text(self) -> bool {
        use Param::*;
        matches!(
            self,
            ContactWheelProfile
                | ContactRailProfile
                | ContactWheelProfileRight
                | ContactRailProfileRight
                | VehiclePreset
        )
    }

    /// Whether the contact geometry depends on this parameter (a sweep over one rebuilds the
    /// geometry, over the others reuses it).
    pub fn shapes_contact_geometry(self) -> bool {
        use Param::*;
        self.section() == "contact"
            || matches!(
                self,
                TrackRailInclinationRad
                    | TrackRailInclinationRightRad
                    | TrackGaugeM
                    | WheelsetRollingRadiusM
                    | WheelsetContactHalfDistanceM
            )
    }

    /// The error for `key` that is not a parameter: the section's keys (or the sections) it
    /// could have been, as a file's unknown key is reported.
    fn unknown(key: &str) -> ConfigError {
        let (section, _) = key.split_once('.').unwrap_or((key, ""));
        let names: Vec<&str> = if SECTIONS.contains(&section) {
            Self::ALL
                .iter()
                .filter(|p| p.section() == section)
                .map(|p| &p.key()[section.len() + 1..])
                .collect()
        } else {
            SECTIONS.to_vec()
        };
        ConfigError::UnknownKey {
            key: if SECTIONS.contains(&section) {
                key.to_string()
            } else {
                section.to_string()
            },
            expected: format!("; expected one of {}", names.join(", ")),
            location: Location::Unknown,
        }
    }
}

impl std::fmt::Display for Param {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.key())
    }
}

impl std::str::FromStr for Param {
    type Err = ConfigError;

    /// A dotted key (`section.key`); an unknown one is refused with the keys it could have been.
    fn from_str(key: &str) -> Result<Param, ConfigError> {
        Param::from_key(key).ok_or_else(|| Param::unknown(key))
    }
}

/// A value for [`Config::with`]: a number in the key's SI unit (a count for the FASTSIM cells,
/// radians for an inclination), a switch, or text (an enum's spelling, a profile, `"1:40"`).
#[derive(Debug, Clone, PartialEq)]
pub enum ParamValue {
    /// A number in the key's unit.
    Number(f64),
    /// A switch.
    Bool(bool),
    /// Text.
    Text(String),
}

impl From<f64> for ParamValue {
    fn from(v: f64) -> Self {
        Self::Number(v)
    }
}

impl From<usize> for ParamValue {
    fn from(v: usize) -> Self {
        Self::Number(v as f64)
    }
}

impl From<bool> for ParamValue {
    fn from(v: bool) -> Self {
        Self::Bool(v)
    }
}

impl From<&str> for ParamValue {
    fn from(v: &str) -> Self {
        Self::Text(v.to_string())
    }
}

impl From<String> for ParamValue {
    fn from(v: String) -> Self {
        Self::Text(v)
    }
}

impl ParamValue {
    /// As a TOML value: a whole number below 2⁵³ as an integer (so counts take it; not −0), any
    /// other number as a float.
    fn into_toml(self) -> Value {
        match self {
            Self::Number(x)
                if x.fract() == 0.0 && x.abs() < 9.0e15 && !(x == 0.0 && x.is_sign_negative()) =>
            {
                Value::Integer(x as i64)
            }
            Self::Number(x) => Value::Float(x),
            Self::Bool(b) => Value::Boolean(b),
            Self::Text(s) => Value::String(s),
        }
    }
}

/// Stores `value` in `param` of `c`, `key` the key as written for the errors.
pub(super) fn store(
    c: &mut Config,
    param: Param,
    value: Value,
    key: &str,
) -> Result<(), ConfigError> {
    if let Value::Float(x) = value {
        if !x.is_finite() {
            return Err(ConfigError::invalid(key, x, "must be a finite number"));
        }
    }
    param.store(c, value).map_err(|message| ConfigError::Type {
        key: key.to_string(),
        message,
        location: Location::Unknown,
    })?;
    // Two ways of giving one quantity: giving one unsets the other.
    match param {
        Param::ContactEquivalentConicity => c.contact.wheel_transverse_radius_m = None,
        Param::ContactWheelTransverseRadiusM => c.contact.equivalent_conicity = None,
        _ => {}
    }
    Ok(())
}

impl Config {
    /// Changes `param` to `value` without validating (close a series of changes with
    /// [`Config::validate`]); a value of the wrong type or a non-finite number is refused.
    pub fn set(&mut self, param: Param, value: impl Into<ParamValue>) -> Result<(), ConfigError> {
        store(self, param, value.into().into_toml(), param.key())
    }

    /// This config with `param` changed to `value`, validated exactly as [`super::load`]
    /// validates a file.
    ///
    /// ```
    /// use raildyn::config::{Config, Param};
    /// let c = Config::default().with(Param::TrackCurveRadiusM, 500.0)?;
    /// assert_eq!(c.track.curve_radius_m, 500.0);
    /// assert!(Config::default().with(Param::WheelsetMassKg, -1.0).is_err());
    /// # Ok::<(), raildyn::config::ConfigError>(())
    /// ```
    pub fn with(&self, param: Param, value: impl Into<ParamValue>) -> Result<Config, ConfigError> {
        let mut c = self.clone();
        c.set(param, value)?;
        c.validate()?;
        Ok(c)
    }

    /// This config with every change applied in order, then validated once (the first broken
    /// rule is reported, as for a file).
    pub fn with_all<V: Into<ParamValue>>(
        &self,
        changes: impl IntoIterator<Item = (Param, V)>,
    ) -> Result<Config, ConfigError> {
        let mut c = self.clone();
        for (p, v) in changes {
            c.set(p, v)?;
        }
        c.validate()?;
        Ok(c)
    }

    /// Checks every rule of the model; the first broken one is returned.
    pub fn validate(&self) -> Result<(), ConfigError> {
        super::validate::validate(self)
    }
}

#[cfg(test)]
#[path = "param_tests.rs"]
mod tests;
