//! The rules a [`Config`] must satisfy. Each error names the key, the value and the rule.

use super::{CoefficientsFrom, Config, ConfigError, ContactModel};
use crate::contact::TwoArc;
use crate::creep::{Fastsim, Polach};
use std::f64::consts::FRAC_PI_2;

fn positive(key: &str, v: f64) -> Result<(), ConfigError> {
    if v > 0.0 {
        Ok(())
    } else {
        Err(ConfigError::invalid(key, v, "must be positive"))
    }
}

fn non_negative(key: &str, v: f64) -> Result<(), ConfigError> {
    if v >= 0.0 {
        Ok(())
    } else {
        Err(ConfigError::invalid(key, v, "must not be negative"))
    }
}

/// Checks every rule; the first broken one is returned.
pub(crate) fn validate(c: &Config) -> Result<(), ConfigError> {
    validate_bodies(c)?;
    validate_suspension(c)?;
    let t = &c.track;
    if t.curve_radius_m == 0.0 {
        return Err(ConfigError::invalid(
            "track.curve_radius_m",
            t.curve_radius_m,
            "must be non-zero (positive for a left-hand curve, negative for a right-hand one)",
        ));
    }
    positive("track.gauge_m", t.gauge_m)?;
    if t.cant_m.abs() >= t.gauge_m {
        return Err(ConfigError::invalid(
            "track.cant_m",
            t.cant_m,
            format!(
                "must be smaller in magnitude than track.gauge_m = {}",
                t.gauge_m
            ),
        ));
    }

    positive("operation.speed_m_s", c.operation.speed_m_s)?;
    validate_creep(c)?;
    validate_contact(c)?;
    validate_vehicle(c)?;
    super::ranges::check(c)
}

/// A preset that exists, or a description that is a vehicle (`vehicle::topology`), not both.
fn validate_vehicle(c: &Config) -> Result<(), ConfigError> {
    use crate::vehicle::topology::{Vehicle, presets};
    let v = &c.vehicle;
    let refuse = |key: &str, message: String| ConfigError::Type {
        key: key.to_string(),
        message,
        location: super::Location::Unknown,
    };
    if let Some(p) = &v.preset {
        if v.is_described() {
            return Err(refuse(
                "vehicle.preset",
                format!(
                    "{p:?} is given beside a description ([[vehicle.body]], [[vehicle.wheelset]], [[vehicle.element]]): give one of the two"
                ),
            ));
        }
        if !presets::names().contains(&p.as_str()) {
            return Err(refuse(
                "vehicle.preset",
                format!(
                    "unknown preset {p:?}; expected one of {}",
                    presets::names().join(", ")
                ),
            ));
        }
    }
    if v.is_described() {
        Vehicle::new(&v.description()).map_err(|e| {
            // The message names the place from the section down (`vehicle.element[1] …`).
            let text = e.to_string();
            let text = text
                .strip_prefix("vehicle.")
                .or_else(|| text.strip_prefix("vehicle: "))
                .unwrap_or(&text)
                .to_string();
            refuse("vehicle", text)
        })?;
    }
    Ok(())
}

/// The bodies' masses, inertias and dimensions.
fn validate_bodies(c: &Config) -> Result<(), ConfigError> {
    let w = &c.wheelset;
    positive("wheelset.mass_kg", w.mass_kg)?;
    positive("wheelset.roll_inertia_kg_m2", w.roll_inertia_kg_m2)?;
    positive("wheelset.spin_inertia_kg_m2", w.spin_inertia_kg_m2)?;
    positive("wheelset.yaw_inertia_kg_m2", w.yaw_inertia_kg_m2)?;
    positive("wheelset.rolling_radius_m", w.rolling_radius_m)?;
    positive(
        "wheelset.contact_half_distance_m",
        w.contact_half_distance_m,
    )?;
    non_negative("wheelset.load_kg", w.load_kg)?;

    let b = &c.bogie;
    positive("bogie.mass_kg", b.mass_kg)?;
    positive("bogie.yaw_inertia_kg_m2", b.yaw_inertia_kg_m2)?;
    positive("bogie.roll_inertia_kg_m2", b.roll_inertia_kg_m2)?;
    positive("bogie.pitch_inertia_kg_m2", b.pitch_inertia_kg_m2)?;
    positive("bogie.half_wheelbase_m", b.half_wheelbase_m)?;
    positive(
        "bogie.centre_of_gravity_height_m",
        b.centre_of_gravity_height_m,
    )?;
    let cb = &c.car_body;
    positive("car_body.mass_kg", cb.mass_kg)?;
    positive("car_body.yaw_inertia_kg_m2", cb.yaw_inertia_kg_m2)?;
    positive("car_body.roll_inertia_kg_m2", cb.roll_inertia_kg_m2)?;
    positive("car_body.pitch_inertia_kg_m2", cb.pitch_inertia_kg_m2)?;
    positive("car_body.half_bogie_distance_m", cb.half_bogie_distance_m)?;
    positive(
        "car_body.centre_of_gravity_height_m",
        cb.centre_of_gravity_height_m,
    )?;
    Ok(())
}

/// The suspensions' and the restraint's springs and dampers.
fn validate_suspension(c: &Config) -> Result<(), ConfigError> {
    let p = &c.primary;
    non_negative(
        "primary.longitudinal_stiffness_n_m",
        p.longitudinal_stiffness_n_m,
    )?;
    non_negative("primary.lateral_stiffness_n_m", p.lateral_stiffness_n_m)?;
    positive("primary.half_lateral_spacing_m", p.half_lateral_spacing_m)?;
    let s = &c.secondary;
    non_negative(
        "secondary.longitudinal_stiffness_n_m",
        s.longitudinal_stiffness_n_m,
    )?;
    non_negative("secondary.lateral_stiffness_n_m", s.lateral_stiffness_n_m)?;
    positive("secondary.half_lateral_spacing_m", s.half_lateral_spacing_m)?;
    positive("secondary.height_m", s.height_m)?;
    non_negative(
        "secondary.yaw_damper_damping_n_s_m",
        s.yaw_damper_damping_n_s_m,
    )?;
    positive(
        "secondary.yaw_damper_half_spacing_m",
        s.yaw_damper_half_spacing_m,
    )?;
    if let Some(f) = s.yaw_damper_blow_off_force_n {
        positive("secondary.yaw_damper_blow_off_force_n", f)?;
    }
    if let Some(g) = s.bump_stop_clearance_m {
        non_negative("secondary.bump_stop_clearance_m", g)?;
    }
    non_negative(
        "secondary.bump_stop_stiffness_n_m",
        s.bump_stop_stiffness_n_m,
    )?;
    for (key, v) in [
        ("primary.lateral_damping_n_s_m", p.lateral_damping_n_s_m),
        (
            "primary.longitudinal_damping_n_s_m",
            p.longitudinal_damping_n_s_m,
        ),
        ("secondary.lateral_damping_n_s_m", s.lateral_damping_n_s_m),
        (
            "secondary.longitudinal_damping_n_s_m",
            s.longitudinal_damping_n_s_m,
        ),
    ] {
        non_negative(key, v)?;
    }
    non_negative(
        "restraint.lateral_stiffness_n_m",
        c.restraint.lateral_stiffness_n_m,
    )?;
    non_negative(
        "restraint.yaw_stiffness_n_m_rad",
        c.restraint.yaw_stiffness_n_m_rad,
    )?;
    Ok(())
}

fn validate_creep(c: &Config) -> Result<(), ConfigError> {
    let cr = &c.creep;
    positive("creep.youngs_modulus_pa", cr.youngs_modulus_pa)?;
    if !(0.0..0.5).contains(&cr.poisson_ratio) {
        return Err(ConfigError::invalid(
            "creep.poisson_ratio",
            cr.poisson_ratio,
            "must lie in [0, 0.5)",
        ));
    }
    positive("creep.friction_coefficient", cr.friction_coefficient)?;
    let given = [
        ("creep.f11_n", cr.f11_n),
        ("creep.f22_n", cr.f22_n),
        ("creep.f23_n_m", cr.f23_n_m),
        ("creep.f33_n_m2", cr.f33_n_m2),
    ];
    for (key, v) in given {
        match (cr.coefficients, v) {
            (CoefficientsFrom::Given, None) => {
                return Err(ConfigError::Type {
                    key: key.into(),
                    message: "required when creep.coefficients = \"given\"".into(),
                    location: super::Location::Unknown,
                });
            }
            (CoefficientsFrom::Given, Some(x)) => non_negative(key, x)?,
            (CoefficientsFrom::Hertz, Some(x)) => {
                return Err(ConfigError::invalid(
                    key,
                    x,
                    "is only used when creep.coefficients = \"given\" (it is \"hertz\")",
                ));
            }
            (CoefficientsFrom::Hertz, None) => {}
        }
    }
    // What the creep layer refuses, as config errors (the model layer builds these the same way).
    Polach::new(
        cr.polach_ka,
        cr.polach_ks,
        cr.polach_friction_ratio,
        cr.polach_friction_decay_s_m,
    )
    .map_err(|e| creep_key(&e))?;
    Fastsim::new(
        cr.fastsim_cells_x,
        cr.fastsim_cells_y,
        cr.fastsim_bound,
        cr.fastsim_grid_layout,
    )
    .map_err(|e| creep_key(&e))?;
    // Every vertical spring and damper: none negative.
    for (key, v) in [
        (
            "primary.vertical_stiffness_n_m",
            c.primary.vertical_stiffness_n_m,
        ),
        (
            "primary.vertical_damping_n_s_m",
            c.primary.vertical_damping_n_s_m,
        ),
        (
            "secondary.vertical_stiffness_n_m",
            c.secondary.vertical_stiffness_n_m,
        ),
        (
            "secondary.vertical_damping_n_s_m",
            c.secondary.vertical_damping_n_s_m,
        ),
    ] {
        non_negative(key, v)?;
    }
    if cr.coefficients == CoefficientsFrom::Hertz && c.contact.model == ContactModel::Conical {
        return Err(ConfigError::Type {
            key: "creep.coefficients".into(),
            message: "\"hertz\" needs a contact curvature, and the conical model's knife-edge rails have none; use coefficients = \"given\" with f11_n, f22_n, f23_n_m, f33_n_m2".into(),
            location: super::Location::Unknown,
        });
    }
    Ok(())
}

/// A creep-layer parameter error as a config error on its `creep.` key.
fn creep_key(e: &crate::creep::CreepError) -> ConfigError {
    let crate::creep::CreepError::Invalid(i) = e;
    let key = match i.name.as_ref() {
        "grid_nx" => "creep.fastsim_cells_x".to_string(),
        "grid_ny" => "creep.fastsim_cells_y".to_string(),
        other => format!("creep.{other}"),
    };
    ConfigError::invalid(&key, &i.value, i.rule.clone())
}

fn validate_contact(c: &Config) -> Result<(), ConfigError> {
    let k = &c.contact;
    let (gamma, radius) = (k.equivalent_conicity, k.wheel_transverse_radius_m);
    match (gamma, radius) {
        (Some(_), Some(_)) | (None, None) => {
            return Err(ConfigError::Type {
                key: "contact".into(),
                message: format!(
                    "give exactly one of equivalent_conicity and wheel_transverse_radius_m ({})",
                    if gamma.is_some() {
                        "both are given"
                    } else {
                        "neither is given"
                    }
                ),
                location: super::Location::Unknown,
            });
        }
        (Some(g), None) => positive("contact.equivalent_conicity", g)?,
        (None, Some(_)) if k.model == ContactModel::Conical => {
            return Err(ConfigError::Type {
                key: "contact.wheel_transverse_radius_m".into(),
                message: "the conical model takes contact.equivalent_conicity, not a wheel radius"
                    .into(),
                location: super::Location::Unknown,
            });
        }
        (None, Some(_)) => {}
    }
    positive("contact.flangeway_clearance_m", k.flangeway_clearance_m)?;
    if !(k.back_to_back_m > 1.0 && k.back_to_back_m < c.track.gauge_m) {
        return Err(ConfigError::invalid(
            "contact.back_to_back_m",
            k.back_to_back_m,
            "must lie between 1 m and the track gauge",
        ));
    }
    if !(k.flange_angle_rad > 0.0 && k.flange_angle_rad < 0.5 * std::f64::consts::PI) {
        return Err(ConfigError::invalid(
            "contact.flange_angle_rad",
            k.flange_angle_rad,
            "must lie between 0 and π/2 (1.5708 rad)",
        ));
    }
    if !(k.penetration_reduction > 0.0 && k.penetration_reduction <= 1.0) {
        return Err(ConfigError::invalid(
            "contact.penetration_reduction",
            k.penetration_reduction,
            "must lie in (0, 1]",
        ));
    }
    if k.normal == super::NormalContact::Elastic && k.model != ContactModel::Profiles {
        return Err(ConfigError::Type {
            key: "contact.normal".into(),
            message: format!(
                "\"elastic\" needs real profiles (contact.model = \"profiles\"); the {} model's contact is rigid",
                k.model.as_str()
            ),
            location: super::Location::Unknown,
        });
    }
    if k.linearisation == super::Linearisation::Elastic
        && (k.model != ContactModel::Profiles || k.normal == super::NormalContact::Rigid)
    {
        return Err(ConfigError::Type {
            key: "contact.linearisation".into(),
            message: format!(
                "\"elastic\" linearises the elastic contact of real profiles (contact.model = \"profiles\", contact.normal = \"auto\" or \"elastic\"); {}",
                if k.model == ContactModel::Profiles {
                    "here contact.normal = \"rigid\"".to_string()
                } else {
                    format!("the {} model's contact is rigid", k.model.as_str())
                }
            ),
            location: super::Location::Unknown,
        });
    }
    validate_profiles(c)?;
    if k.model == ContactModel::Conical {
        return Ok(());
    }
    validate_two_arc(c)
}

/// The keys of the profile model: the table's range and step, the linearisation amplitude, the
/// smoothing, the right side's differences and the profile names.
fn validate_profiles(c: &Config) -> Result<(), ConfigError> {
    let k = &c.contact;
    if !(k.profile_table_y_max_m > 0.0 && k.profile_table_y_max_m <= 0.05) {
        return Err(ConfigError::invalid(
            "contact.profile_table_y_max_m",
            k.profile_table_y_max_m,
            "must lie in (0, 0.05] m",
        ));
    }
    if !(k.profile_table_step_m > 0.0 && k.profile_table_y_max_m / k.profile_table_step_m <= 2000.0)
    {
        return Err(ConfigError::invalid(
            "contact.profile_table_step_m",
            k.profile_table_step_m,
            "must be positive with at most 2000 steps per side",
        ));
    }
    // Its range is checked with the others' (`ranges`).
    if let Some(a) = k.linearisation_amplitude_m {
        if k.model == ContactModel::Profiles && a >= k.profile_table_y_max_m {
            return Err(ConfigError::invalid(
                "contact.linearisation_amplitude_m",
                a,
                "must be below contact.profile_table_y_max_m (the motion must stay in the table)",
            ));
        }
    }
    for (key, v) in [
        (
            "contact.wheel_profile_smoothing_m",
            k.wheel_profile_smoothing_m,
        ),
        (
            "contact.rail_profile_smoothing_m",
            k.rail_profile_smoothing_m,
        ),
    ] {
        if let Some(v) = v {
            if !(v > 0.0 && v <= 1e-3) {
                return Err(ConfigError::invalid(
                    key,
                    v,
                    "must lie in (0, 1e-3] m (an RMS deviation)",
                ));
            }
        }
    }
    if let Some(b) = c.track.rail_inclination_right_rad {
        if b.rad().is_nan() || b.rad().abs() >= 0.2 {
            return Err(ConfigError::invalid(
                "track.rail_inclination_right_rad",
                b.rad(),
                "must be below 0.2 rad in magnitude",
            ));
        }
    }
    for (key, v) in [
        ("contact.wheel_profile", &k.wheel_profile),
        ("contact.rail_profile", &k.rail_profile),
        (
            "contact.wheel_profile_right",
            k.wheel_profile_right.as_ref().unwrap_or(&k.wheel_profile),
        ),
        (
            "contact.rail_profile_right",
            k.rail_profile_right.as_ref().unwrap_or(&k.rail_profile),
        ),
    ] {
        if v.trim().is_empty() {
            return Err(ConfigError::invalid(
                key,
                "\"\"",
                "must name a profile or a file",
            ));
        }
    }
    Ok(())
}

/// The two-arc pair: the rail crown, the effective contact angle and the wheel radius.
fn validate_two_arc(c: &Config) -> Result<(), ConfigError> {
    let k = &c.contact;
    let w = &c.wheelset;
    let radius = k.wheel_transverse_radius_m;
    positive(
        "contact.rail_transverse_radius_m",
        k.rail_transverse_radius_m,
    )?;
    let beta = c.track.rail_inclination_rad.rad();
    let delta = c.effective_contact_angle_rad();
    let angle_key = if beta != 0.0 {
        "track.rail_inclination_rad"
    } else {
        "contact.central_contact_angle_rad"
    };
    let angle_value = if beta != 0.0 {
        beta
    } else {
        k.central_contact_angle_rad
    };
    if !(delta > 0.0 && delta < FRAC_PI_2) {
        return Err(ConfigError::invalid(
            angle_key,
            angle_value,
            format!("δ'0 = δ0 + β = {delta} rad must lie in (0, π/2)"),
        ));
    }
    let d = w.contact_half_distance_m * delta.cos() - w.rolling_radius_m * delta.sin();
    if d <= 0.0 {
        return Err(ConfigError::invalid(
            angle_key,
            angle_value,
            format!(
                "e0·cos δ'0 − r0·sin δ'0 = {d} m must be positive (δ'0 = δ0 + β = {delta} rad; Γ and γe have a pole there)"
            ),
        ));
    }
    if let Some(r) = radius {
        let rp = k.rail_transverse_radius_m;
        if r == 0.0 {
            return Err(ConfigError::invalid(
                "contact.wheel_transverse_radius_m",
                r,
                "must be non-zero (negative for a convex tread)",
            ));
        }
        if r > 0.0 && r <= rp {
            return Err(ConfigError::invalid(
                "contact.wheel_transverse_radius_m",
                r,
                format!(
                    "a concave wheel arc must be wider than the rail crown (R > R' = {rp} m); with 0 < R <= R' there is no single contact point"
                ),
            ));
        }
    }
    // Guard the remaining cases of the contact layer (none expected after the rules above).
    TwoArc::from_tread(
        w.rolling_radius_m,
        w.contact_half_distance_m,
        k.rail_transverse_radius_m,
        delta,
        k.tread(),
    )
    .map_err(|e| ConfigError::invalid("contact", "", e.to_string()))?;
    Ok(())
}
