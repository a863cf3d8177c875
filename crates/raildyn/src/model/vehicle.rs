//! The vehicle a config describes: the bogie's parameters for curving, the wheelset's inertia,
//! and the suspension and bodies of the linear systems.

use crate::config::Config;
use crate::track::CurveCase;
use crate::track::GRAVITY_M_S2;
use crate::vehicle::BogieParameters;
use crate::vehicle::linear::WheelsetInertia;
use crate::vehicle::systems::{Body, SuspensionStage, VehicleParameters};
use crate::vehicle::topology::paper::{PaperVehicle, YawDamperLaw};

/// The bogie parameters in the totals the equilibrium needs: two axlebox springs per wheelset
/// (`2·Ky`, yaw `2·Kx·b²`), two secondary springs per bogie, half the body on each bogie.
pub fn bogie_parameters(config: &Config) -> BogieParameters {
    let (w, b, cb, p, s) = (
        &config.wheelset,
        &config.bogie,
        &config.car_body,
        &config.primary,
        &config.secondary,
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
        primary_yaw_n_m_rad: 2.0 * p.longitudinal_stiffness_n_m * p.half_lateral_spacing_m.powi(2),
        secondary_yaw_n_m_rad: 2.0
            * s.longitudinal_stiffness_n_m
            * s.half_lateral_spacing_m.powi(2),
        secondary_lateral_n_m: 2.0 * s.lateral_stiffness_n_m,
    }
}

/// The curve of `[track]` at the speed of `[operation]`.
pub fn curve_case(config: &Config) -> CurveCase {
    CurveCase {
        radius_m: config.track.curve_radius_m,
        speed_m_s: config.operation.speed_m_s,
        cant_m: config.track.cant_m,
    }
}

/// The wheelset's inertia and the load `W·g` it carries.
pub fn wheelset_inertia(config: &Config) -> WheelsetInertia {
    let w = &config.wheelset;
    WheelsetInertia {
        mass_kg: w.mass_kg,
        roll_inertia_kg_m2: w.roll_inertia_kg_m2,
        spin_inertia_kg_m2: w.spin_inertia_kg_m2,
        yaw_inertia_kg_m2: w.yaw_inertia_kg_m2,
        load_n: w.load_kg * GRAVITY_M_S2,
    }
}

/// Bodies, suspension and restraint of the linear systems.
pub fn vehicle_parameters(config: &Config) -> VehicleParameters {
    let (b, cb, p, s, r) = (
        &config.bogie,
        &config.car_body,
        &config.primary,
        &config.secondary,
        &config.restraint,
    );
    VehicleParameters {
        rolling_radius_m: config.wheelset.rolling_radius_m,
        bogie: Body {
            mass_kg: b.mass_kg,
            yaw_inertia_kg_m2: b.yaw_inertia_kg_m2,
            roll_inertia_kg_m2: b.roll_inertia_kg_m2,
            pitch_inertia_kg_m2: b.pitch_inertia_kg_m2,
            centre_of_gravity_height_m: b.centre_of_gravity_height_m,
        },
        half_wheelbase_m: b.half_wheelbase_m,
        car_body: Body {
            mass_kg: cb.mass_kg,
            yaw_inertia_kg_m2: cb.yaw_inertia_kg_m2,
            roll_inertia_kg_m2: cb.roll_inertia_kg_m2,
            pitch_inertia_kg_m2: cb.pitch_inertia_kg_m2,
            centre_of_gravity_height_m: cb.centre_of_gravity_height_m,
        },
        half_bogie_distance_m: cb.half_bogie_distance_m,
        primary: SuspensionStage {
            longitudinal_stiffness_n_m: p.longitudinal_stiffness_n_m,
            lateral_stiffness_n_m: p.lateral_stiffness_n_m,
            vertical_stiffness_n_m: p.vertical_stiffness_n_m,
            longitudinal_damping_n_s_m: p.longitudinal_damping_n_s_m,
            lateral_damping_n_s_m: p.lateral_damping_n_s_m,
            vertical_damping_n_s_m: p.vertical_damping_n_s_m,
            half_lateral_spacing_m: p.half_lateral_spacing_m,
        },
        secondary: SuspensionStage {
            longitudinal_stiffness_n_m: s.longitudinal_stiffness_n_m,
            lateral_stiffness_n_m: s.lateral_stiffness_n_m,
            vertical_stiffness_n_m: s.vertical_stiffness_n_m,
            longitudinal_damping_n_s_m: s.longitudinal_damping_n_s_m,
            lateral_damping_n_s_m: s.lateral_damping_n_s_m,
            vertical_damping_n_s_m: s.vertical_damping_n_s_m,
            half_lateral_spacing_m: s.half_lateral_spacing_m,
        },
        secondary_height_m: s.height_m,
        restraint: (r.lateral_stiffness_n_m, r.yaw_stiffness_n_m_rad),
    }
}

/// The paper's vehicles of `config`: its sections' bodies, suspension and wheelset, with the
/// secondary's yaw dampers and bump stops where it has them.
pub fn paper_vehicle(config: &Config) -> PaperVehicle {
    let s = &config.secondary;
    PaperVehicle {
        parameters: vehicle_parameters(config),
        wheelset: wheelset_inertia(config),
        load_kg: config.wheelset.load_kg,
        yaw_damper: (s.yaw_damper_damping_n_s_m > 0.0).then_some(YawDamperLaw {
            damping_n_s_m: s.yaw_damper_damping_n_s_m,
            blow_off_force_n: s.yaw_damper_blow_off_force_n,
            half_spacing_m: s.yaw_damper_half_spacing_m,
        }),
        bump_stop: s
            .bump_stop_clearance_m
            .map(|c| (c, s.bump_stop_stiffness_n_m)),
    }
}

/// `config` as the time domain runs `which`: the free wheelset has no restraint, whatever
/// `[restraint]` says (the restrained wheelset is the one on those springs).
pub fn time_domain_config(mut config: Config, which: crate::vehicle::StabilityModel) -> Config {
    if which == crate::vehicle::StabilityModel::FreeWheelset {
        config.restraint.lateral_stiffness_n_m = 0.0;
        config.restraint.yaw_stiffness_n_m_rad = 0.0;
    }
    config
}
