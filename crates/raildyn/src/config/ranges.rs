//! The physical range of every numeric key: a value outside it is refused when the config is
//! validated, naming the key, the value and the range (`raildyn config ranges` prints the
//! table). The ranges are wide — they admit every railway vehicle, test rig and idealisation
//! raildyn's analyses are for (a laterally rigid primary at 1e12 N/m, an unloaded wheelset) — and
//! exist to stop what no vehicle is (a 1e300 kg wheelset, a negative damper, a 1e-12 m flangeway)
//! before an analysis turns it into a number.

use super::param::Param;
use super::{Config, ConfigError};

/// One key's range: `[min, max]`, each end included or not, and what it is for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// Lowest value.
    pub min: f64,
    /// Whether `min` itself is allowed.
    pub min_included: bool,
    /// Highest value.
    pub max: f64,
    /// Whether `max` itself is allowed.
    pub max_included: bool,
    /// Whether 0 is excluded (a radius of curvature: its sign says which way).
    pub nonzero: bool,
}

impl Range {
    const fn closed(min: f64, max: f64) -> Self {
        Self {
            min,
            min_included: true,
            max,
            max_included: true,
            nonzero: false,
        }
    }

    const fn open(min: f64, max: f64) -> Self {
        Self {
            min,
            min_included: false,
            max,
            max_included: false,
            nonzero: false,
        }
    }

    const fn below(min: f64, max: f64) -> Self {
        Self {
            min,
            min_included: true,
            max,
            max_included: false,
            nonzero: false,
        }
    }

    const fn above(min: f64, max: f64) -> Self {
        Self {
            min,
            min_included: false,
            max,
            max_included: true,
            nonzero: false,
        }
    }

    /// The range without 0.
    const fn except_zero(self) -> Self {
        Self {
            nonzero: true,
            ..self
        }
    }

    /// Whether `v` lies in the range.
    pub fn contains(&self, v: f64) -> bool {
        let lo = if self.min_included {
            v >= self.min
        } else {
            v > self.min
        };
        let hi = if self.max_included {
            v <= self.max
        } else {
            v < self.max
        };
        lo && hi && !(self.nonzero && v == 0.0)
    }

    /// `[a, b]`, `(a, b]`, … (`except 0` where it is excluded).
    pub fn text(&self) -> String {
        format!(
            "{}{}, {}{}{}",
            if self.min_included { '[' } else { '(' },
            short(self.min),
            short(self.max),
            if self.max_included { ']' } else { ')' },
            if self.nonzero { " except 0" } else { "" }
        )
    }
}

fn short(v: f64) -> String {
    if v == std::f64::consts::FRAC_PI_2 {
        "π/2".into()
    } else if v != 0.0 && !(1e-3..1e5).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// The range of `p`, for the numeric keys (`None`: text, switches, and the keys whose rule
/// depends on others, which `validate` checks).
pub fn range(p: Param) -> Option<Range> {
    use Param::*;
    Some(match p {
        // A wheelset of 0.3–3 t, an axle load up to 50 t (0: unloaded, for stability with
        // given coefficients).
        WheelsetMassKg => Range::above(0.0, 1e4),
        WheelsetRollInertiaKgM2 | WheelsetSpinInertiaKgM2 | WheelsetYawInertiaKgM2 => {
            Range::above(0.0, 1e5)
        }
        WheelsetRollingRadiusM | ContactRollingRadiusRightM => Range::closed(0.1, 1.0),
        WheelsetContactHalfDistanceM => Range::closed(0.2, 1.5),
        WheelsetLoadKg => Range::closed(0.0, 5e4),
        ContactRailTransverseRadiusM => Range::above(0.0, 10.0),
        ContactEquivalentConicity => Range::above(0.0, 2.0),
        ContactWheelTransverseRadiusM => Range::closed(-100.0, 100.0).except_zero(),
        // The flange's clearance: a gap of 1 to 50 mm.
        ContactFlangewayClearanceM => Range::closed(1e-3, 0.05),
        ContactBackToBackM => Range::open(1.0, 2.0),
        ContactProfileTableYMaxM => Range::closed(1e-3, 0.05),
        ContactProfileTableStepM => Range::closed(1e-6, 1e-3),
        // At least a micrometre: the harmonic gains are the rolling radius's (about 0.45 m)
        // fundamental over the amplitude, and below it they lose their digits to round-off
        // (1e-15 m gave the free wheelset's Vc as 27.3 m/s instead of 18.9, 1e-20 m γe = 2 698).
        ContactLinearisationAmplitudeM => Range::closed(1e-6, 0.02),
        ContactWheelProfileSmoothingM | ContactRailProfileSmoothingM => Range::above(0.0, 1e-3),
        ContactPenetrationReduction => Range::above(0.0, 1.0),
        ContactFlangeAngleRad => Range::open(0.0, std::f64::consts::FRAC_PI_2),
        CreepPoissonRatio => Range::below(0.0, 0.5),
        TrackCurveRadiusM => Range::closed(-1e12, 1e12).except_zero(),
        TrackCantM => Range::closed(-0.5, 0.5),
        TrackGaugeM => Range::closed(0.3, 3.0),
        BogieMassKg => Range::above(0.0, 5e4),
        BogieYawInertiaKgM2 | BogieRollInertiaKgM2 | BogiePitchInertiaKgM2 => {
            Range::above(0.0, 1e6)
        }
        BogieHalfWheelbaseM => Range::closed(0.2, 5.0),
        BogieCentreOfGravityHeightM | CarBodyCentreOfGravityHeightM | SecondaryHeightM => {
            Range::above(0.0, 5.0)
        }
        CarBodyMassKg => Range::above(0.0, 5e5),
        CarBodyYawInertiaKgM2 | CarBodyRollInertiaKgM2 | CarBodyPitchInertiaKgM2 => {
            Range::above(0.0, 1e9)
        }
        CarBodyHalfBogieDistanceM => Range::closed(0.5, 50.0),
        // Springs from none to rigid (1e13 N/m: a laterally rigid primary is 1e12).
        PrimaryLongitudinalStiffnessNM
        | PrimaryLateralStiffnessNM
        | PrimaryVerticalStiffnessNM
        | SecondaryLongitudinalStiffnessNM
        | SecondaryLateralStiffnessNM
        | SecondaryVerticalStiffnessNM
        | RestraintLateralStiffnessNM
        | RestraintYawStiffnessNMRad => Range::closed(0.0, 1e13),
        PrimaryLateralDampingNSM
        | PrimaryLongitudinalDampingNSM
        | PrimaryVerticalDampingNSM
        | SecondaryLateralDampingNSM
        | SecondaryLongitudinalDampingNSM
        | SecondaryVerticalDampingNSM
        | SecondaryYawDamperDampingNSM => Range::closed(0.0, 1e10),
        PrimaryHalfLateralSpacingM
        | SecondaryHalfLateralSpacingM
        | SecondaryYawDamperHalfSpacingM => Range::above(0.0, 3.0),
        SecondaryYawDamperBlowOffForceN => Range::above(0.0, 1e7),
        SecondaryBumpStopClearanceM => Range::closed(0.0, 0.5),
        SecondaryBumpStopStiffnessNM => Range::closed(0.0, 1e10),
        CreepF11N | CreepF22N | CreepF23NM | CreepF33NM2 => Range::closed(0.0, 1e12),
        CreepYoungsModulusPa => Range::closed(1e9, 1e13),
        CreepFrictionCoefficient => Range::above(0.0, 2.0),
        CreepPolachFrictionDecaySM => Range::closed(0.0, 100.0),
        // Up to 300 m/s (1 080 km/h).
        OperationSpeedMS => Range::above(0.0, 300.0),
        _ => return None,
    })
}

/// The rule of `p` as text, for the table of keys: its range with its unit, or the rule that
/// validation applies to it (the keys whose range depends on other keys, the enums, the
/// switches).
pub fn rule(p: Param) -> String {
    use Param::*;
    if let Some(r) = range(p) {
        return match depends(p) {
            Some(more) => format!("{} {}, {more}", r.text(), unit_note(p)),
            None => format!("{} {}", r.text(), unit_note(p)),
        };
    }
    match p {
        ContactModel => "two-arc-linear | two-arc-exact | conical | profiles",
        ContactCentralContactAngleRad | TrackRailInclinationRad => {
            "δ'0 = δ0 + β in (0, π/2) rad, and e0·cos δ'0 − r0·sin δ'0 > 0"
        }
        TrackRailInclinationRightRad => "|β| < 0.2 rad (a number or \"1:N\")",
        ContactWheelProfile
        | ContactRailProfile
        | ContactWheelProfileRight
        | ContactRailProfileRight => "a bundled profile's name or a file path",
        ContactNormal => "auto | rigid | elastic",
        ContactLinearisation => {
            "geometry | elastic | jacobian (elastic: real profiles in elastic contact; jacobian: any)"
        }
        ContactFlange
        | ContactElasticTable
        | EffectsGravitationalStiffness
        | EffectsSpinCreep
        | EffectsGyroscopic
        | EffectsSpinPrestress => "true | false",
        CreepLaw => "linear | shen-hedrick-elkins | polach | fastsim",
        CreepCoefficients => "hertz | given (then f11, f22, f23, f33 are required)",
        CreepPolachKa | CreepPolachKs | CreepPolachFrictionRatio => "(0, 1] dimensionless",
        CreepFastsimCellsX | CreepFastsimCellsY => "1 … 10 000 cells",
        CreepFastsimBound => "parabolic | elliptic",
        CreepFastsimGridLayout => "strips | contact",
        CreepFastsimFlexibility => "blended | constant",
        VehiclePreset => {
            return format!(
                "{} (unset: paper), or a description: [[vehicle.body]], [[vehicle.wheelset]], [[vehicle.element]]",
                crate::vehicle::topology::presets::names().join(" | ")
            );
        }
        _ => "see docs/model.md §8",
    }
    .to_string()
}

/// What validation asks of a numeric key beyond its range: the rules that depend on other keys
/// (`validate`), for the table of keys.
pub fn depends(p: Param) -> Option<&'static str> {
    use Param::*;
    Some(match p {
        WheelsetLoadKg => "0 only with creep.coefficients = \"given\" (Hertz needs a load)",
        ContactBackToBackM => "and below track.gauge_m",
        TrackGaugeM => "and above contact.back_to_back_m and |track.cant_m|",
        ContactProfileTableStepM => {
            "and at most 2000 steps per side (profile_table_y_max_m / step)"
        }
        ContactLinearisationAmplitudeM => "and below contact.profile_table_y_max_m on profiles",
        ContactWheelTransverseRadiusM => {
            "negative for a convex tread, beyond contact.rail_transverse_radius_m if positive; \
             exactly one of it and contact.equivalent_conicity"
        }
        ContactEquivalentConicity => "exactly one of it and contact.wheel_transverse_radius_m",
        CreepF11N | CreepF22N | CreepF23NM | CreepF33NM2 => {
            "only with creep.coefficients = \"given\", which needs all four"
        }
        TrackCantM => "and smaller in magnitude than track.gauge_m",
        _ => return None,
    })
}

/// Every numeric key against its range; the first outside is the error.
pub(super) fn check(c: &Config) -> Result<(), ConfigError> {
    for &p in Param::ALL {
        let Some(r) = range(p) else { continue };
        let v = match p.get(c) {
            Some(toml::Value::Float(f)) => f,
            Some(toml::Value::Integer(i)) => i as f64,
            _ => continue,
        };
        if !r.contains(v) {
            return Err(ConfigError::invalid(
                p.key(),
                v,
                format!("must lie in {} ({})", r.text(), unit_note(p)),
            ));
        }
    }
    Ok(())
}

/// The unit of the key as words, from its spelling.
fn unit_note(p: Param) -> &'static str {
    let k = p.key();
    if k.ends_with("_kg") {
        "kg"
    } else if k.ends_with("_kg_m2") {
        "kg·m²"
    } else if k.ends_with("_n_s_m") {
        "N·s/m"
    } else if k.ends_with("_n_m_rad") {
        "N·m/rad"
    } else if k.ends_with("_n_m") && k.contains("stiffness") {
        "N/m"
    } else if k.ends_with("_n_m") {
        "N·m"
    } else if k.ends_with("_rad") {
        "rad"
    } else if k.ends_with("_pa") {
        "Pa"
    } else if k.ends_with("_m_s") {
        "m/s"
    } else if k.ends_with("_s_m") {
        "s/m"
    } else if k.ends_with("_m") {
        "m"
    } else if k.ends_with("_n") {
        "N"
    } else if k.ends_with("_n_m2") {
        "N·m²"
    } else {
        "dimensionless"
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_defaults_lie_in_their_ranges() {
        assert!(check(&Config::default()).is_ok());
        let r = range(Param::ContactFlangewayClearanceM).unwrap();
        assert!(!r.contains(1e-12) && r.contains(0.007));
        assert_eq!(r.text(), "[0.001, 0.05]");
        assert_eq!(Range::above(0.0, 1e13).text(), "(0, 1e13]");
    }

    /// docs/model.md §8.1 lists every key with the rule given here.
    #[test]
    fn the_table_in_the_model_doc_is_the_code() {
        let doc = include_str!("../../../../docs/model.md");
        for &p in Param::ALL {
            let row = format!("| `{}` | {} |", p.key(), rule(p).replace('|', "\\|"));
            assert!(doc.contains(&row), "docs/model.md §8.1 lacks {row}");
        }
    }

    /// The outside test's cases (issue 14, item 8): each refused naming the key.
    #[test]
    fn what_no_vehicle_is_is_refused_with_its_key() {
        for (p, v) in [
            (Param::ContactFlangewayClearanceM, 1e-12),
            (Param::WheelsetContactHalfDistanceM, 1e12),
            (Param::PrimaryVerticalStiffnessNM, -5.0),
            (Param::SecondaryVerticalDampingNSM, -1.0),
            (Param::WheelsetLoadKg, 1e300),
        ] {
            let e = Config::default().with(p, v).unwrap_err().to_string();
            assert!(e.contains(p.key()), "{e}");
        }
    }
}
