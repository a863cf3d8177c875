//! `raildyn curve`: steady-state curving of the bogie and its two wheelsets (the paper's model),
//! or of a whole vehicle (`curve_vehicle`).

use super::load_config;
use crate::UsageError;
use crate::output::{Format, Num, Table, emit};
use raildyn::analysis::curving;
use raildyn::analysis::{CurvingError, CurvingResult};
use raildyn::config::Param;
use raildyn::model::Model;
use std::path::PathBuf;

/// Options of `raildyn curve`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Curve radius Rc, m; positive for a left-hand curve, negative for a right-hand one
    /// (default: track.curve_radius_m).
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    radius_m: Option<f64>,
    /// Running speed V, m/s (default: operation.speed_m_s).
    #[arg(long, value_name = "M/S", allow_negative_numbers = true)]
    speed_m_s: Option<f64>,
    /// Set the cant that balances the centrifugal acceleration (a_q = 0) instead of track.cant_m.
    #[arg(long)]
    balanced: bool,
    /// The model: bogie (the paper's eq. 10–13: a bogie with its share of the body, the body on
    /// the chord and laterally free; the default) or vehicle (the whole vehicle, every bogie and
    /// wheelset solved: the time domain's equations at rest in the curve). A configured vehicle
    /// (vehicle.preset, a description) is solved whole.
    #[arg(long, value_parser = ["bogie", "vehicle"])]
    model: Option<String>,
    /// Output format: table (mm and mrad), json or csv (SI units).
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
    /// Write to this file (atomically) instead of standard output.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

fn failure(e: CurvingError) -> anyhow::Error {
    match e {
        CurvingError::Invalid(_) => UsageError(e.to_string()).into(),
        // No equilibrium (off the tread, a wheel lifting, no convergence): the run failed.
        other => anyhow::Error::new(other),
    }
}

/// Runs the command.
pub fn run(given: &super::Given, args: &Args) -> anyhow::Result<()> {
    let mut cfg = load_config(given)?;
    // The options are the keys' values for this run, checked by the keys' own ranges (the one
    // place a range lives; unchecked, `--radius-m 1e300` would print three hundred digits).
    for (option, param, v) in [
        ("--radius-m", Param::TrackCurveRadiusM, args.radius_m),
        ("--speed-m-s", Param::OperationSpeedMS, args.speed_m_s),
    ] {
        if let Some(v) = v {
            cfg = super::with_option(&cfg, option, param, v)?;
        }
    }
    let which = super::model_of(
        args.model.as_deref(),
        raildyn::vehicle::StabilityModel::Bogie,
        &cfg,
    )?;
    let model = Model::new(cfg).map_err(|e| UsageError(e.to_string()))?;
    let bogie = model.bogie().map_err(|e| UsageError(e.to_string()))?;
    let mut case = model.curve_case();
    if args.balanced {
        case.cant_m = case.balanced_cant_m(bogie.rail_centre_distance_m);
    }
    if which == raildyn::vehicle::StabilityModel::Vehicle {
        let r = curving::solve_vehicle(&model, which, &case).map_err(failure)?;
        for w in &r.warnings {
            eprintln!("warning: {w}");
        }
        let text = match args.format {
            Format::Json => serde_json::to_string_pretty(&r)? + "\n",
            Format::Csv => super::curve_vehicle::csv(&r),
            Format::Table => super::curve_vehicle::table(&r, case.radius_m, case.speed_m_s),
        };
        return emit(&text, args.out.as_deref());
    }
    let result = curving::solve(&bogie, &case, None).map_err(failure)?;
    for w in &result.warnings {
        eprintln!("warning: {w}");
    }
    let text = match args.format {
        Format::Json => serde_json::to_string_pretty(&result)? + "\n",
        Format::Csv => csv(&result),
        Format::Table => table(&result, case.radius_m, case.speed_m_s),
    };
    emit(&text, args.out.as_deref())
}

/// A wheel's CSV cells from its wheelset's name to its Nadal flag (the curve CSVs of the bogie and of a
/// whole vehicle share them): the wheelset's position, yaw and flange contact, the wheel's
/// creepages and forces, Y/Q and the Nadal limit at the flank angle with whether Y/Q passes it.
pub(super) fn wheel_cells(
    wheelset: &str,
    w: &raildyn::analysis::curving::CurvingWheelset,
    wh: &raildyn::analysis::curving::CurvingWheel,
) -> String {
    format!(
        "{wheelset},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
        wh.side,
        Num(w.lateral_m),
        w.lateral_rel_pure_rolling_outward_m
            .map_or(String::new(), |v| Num(v).to_string()),
        Num(w.yaw_rad),
        Num(w.angle_of_attack_rad),
        w.flange_contact,
        Num(wh.creepage.xi),
        Num(wh.creepage.eta),
        Num(wh.creepage.phi_per_m),
        Num(wh.creep_forces.fx_n),
        Num(wh.creep_forces.fy_n),
        Num(wh.creep_forces.mz_n_m),
        Num(wh.normal_force_n),
        Num(wh.lateral_force_n),
        Num(wh.vertical_force_n),
        Num(wh.y_over_q),
        wh.nadal_limit.map_or(String::new(), |v| Num(v).to_string()),
        wh.above_nadal,
    )
}

fn csv(r: &CurvingResult) -> String {
    let mut s = String::from(
        "wheelset,wheel,lateral_m,lateral_rel_pure_rolling_outward_m,yaw_rad,angle_of_attack_rad,flange_contact,\
xi,eta,phi_per_m,fx_n,fy_n,mz_n_m,normal_force_n,lateral_force_n,vertical_force_n,y_over_q,\
nadal_limit,above_nadal,t_gamma_n,bogie_lateral_m,bogie_yaw_rad,car_body_lateral_rel_bogie_m,pure_rolling_offset_m,equivalent_conicity,\
uncompensated_acceleration_m_s2,cant_m,converged,iterations,residual\n",
    );
    // The case's own quantities, the same on every row (as in the JSON, once).
    let case = format!(
        ",{},{},{},{},{},{},{},{},{},{}",
        Num(r.bogie.lateral_m),
        Num(r.bogie.yaw_rad),
        r.car_body_lateral_rel_bogie_m
            .map_or(String::new(), |v| Num(v).to_string()),
        r.pure_rolling_offset_m
            .map_or(String::new(), |v| Num(v).to_string()),
        Num(r.equivalent_conicity),
        Num(r.uncompensated_acceleration_m_s2),
        Num(r.cant_m),
        r.converged,
        r.iterations,
        Num(r.residual),
    );
    for (i, w) in r.wheelsets.iter().enumerate() {
        for wh in &w.wheels {
            s.push_str(&format!(
                "{},{}{case}\n",
                wheel_cells(if i == 0 { "leading" } else { "trailing" }, w, wh),
                Num(wh.t_gamma_n)
            ));
        }
    }
    s
}

fn table(r: &CurvingResult, radius: f64, speed: f64) -> String {
    let mut s = format!(
        "steady curving: Rc = {radius} m ({}), V = {speed} m/s, cant {:.1} mm, a_q = {:.3} m/s² outward\n\
         {} (γe = {:.4} at the centre); converged in {} iterations (residual {:.1e})\n\
         bogie: lateral {:.3} mm, yaw {:.4} mrad; car body {}\n\n",
        if radius > 0.0 {
            "left-hand"
        } else {
            "right-hand"
        },
        r.cant_m * 1e3,
        r.uncompensated_acceleration_m_s2,
        match r.pure_rolling_offset_m {
            Some(y0) => format!("pure-rolling offset y0 = {:.3} mm", y0 * 1e3),
            None => format!(
                "no pure-rolling offset: the profiles' rolling-radius difference stays short of this curve's {:.3} mm",
                r.pure_rolling_delta_r_m.abs() * 1e3
            ),
        },
        r.equivalent_conicity,
        r.iterations,
        r.residual,
        r.bogie.lateral_m * 1e3,
        r.bogie.yaw_rad * 1e3,
        r.car_body_lateral_rel_bogie_m.map_or(
            "laterally free of the bogie (secondary.lateral_stiffness_n_m = 0)".to_string(),
            |v| format!("{:.2} mm relative to the bogie", v * 1e3)
        ),
    );
    let mut t = Table::new(&[
        "wheelset",
        "y[mm]",
        "y*out[mm]",
        "yaw[mrad]",
        "attack[mrad]",
        "flange",
    ]);
    for (i, w) in r.wheelsets.iter().enumerate() {
        t.row(vec![
            if i == 0 { "leading" } else { "trailing" }.to_string(),
            format!("{:.3}", w.lateral_m * 1e3),
            w.lateral_rel_pure_rolling_outward_m
                .map_or("—".to_string(), |v| format!("{:.3}", v * 1e3)),
            format!("{:.4}", w.yaw_rad * 1e3),
            format!("{:.4}", w.angle_of_attack_rad * 1e3),
            if w.flange_contact { "yes" } else { "no" }.to_string(),
        ]);
    }
    s.push_str(&t.render());
    s.push('\n');
    let mut t = Table::new(&[
        "wheel", "ξ", "η", "φ[1/m]", "Fx[N]", "Fy[N]", "N[N]", "Y/Q", "Tγ[N]",
    ]);
    for (i, w) in r.wheelsets.iter().enumerate() {
        for wh in &w.wheels {
            t.row(vec![
                format!(
                    "{} {}",
                    if i == 0 { "leading" } else { "trailing" },
                    wh.side
                ),
                format!("{:.3e}", wh.creepage.xi),
                format!("{:.3e}", wh.creepage.eta),
                format!("{:.3e}", wh.creepage.phi_per_m),
                format!("{:.1}", wh.creep_forces.fx_n),
                format!("{:.1}", wh.creep_forces.fy_n),
                format!("{:.0}", wh.normal_force_n),
                format!("{:.4}", wh.y_over_q),
                format!("{:.2}", wh.t_gamma_n),
            ]);
        }
    }
    s.push_str(&t.render());
    if r.wheelsets
        .iter()
        .any(|w| w.wheels.iter().any(|wh| !wh.patches.is_empty()))
    {
        s.push('\n');
        s.push_str(&patches(r));
    }
    s
}

/// The elastic contact's patches of every wheel, and each wheelset's ΣY against Prud'homme's
/// limit and each wheel's Y/Q against Nadal's.
fn patches(r: &CurvingResult) -> String {
    let mut t = Table::new(&[
        "wheel",
        "patch",
        "S[mm]",
        "δ[rad]",
        "pen[µm]",
        "width[mm]",
        "N[N]",
        "Fx[N]",
        "Fy[N]",
        "Y[N]",
        "Q[N]",
        "Tγ[N]",
    ]);
    let mut limits = Table::new(&[
        "wheelset",
        "ΣY[N]",
        "Prud'homme[N]",
        "left Y/Q",
        "Nadal",
        "right Y/Q",
        "Nadal",
    ]);
    let elastic = r.wheelsets.iter().any(|w| {
        w.wheels
            .iter()
            .any(|wh| wh.patches.iter().any(|p| p.width_m.is_some()))
    });
    for (i, w) in r.wheelsets.iter().enumerate() {
        let name = if i == 0 { "leading" } else { "trailing" };
        for wh in &w.wheels {
            let sigma = if wh.side == "left" { 1.0 } else { -1.0 };
            for (k, p) in wh.patches.iter().enumerate() {
                t.row(vec![
                    format!("{name} {}", wh.side),
                    (k + 1).to_string(),
                    milli(p.wheel_position_m, 1e3, 3),
                    format!("{:.4}", p.contact.contact_angle_rad),
                    milli(p.interpenetration_m, 1e6, 2),
                    milli(p.width_m, 1e3, 2),
                    format!("{:.0}", p.normal_force_n),
                    format!("{:.1}", p.creep_forces.fx_n),
                    format!("{:.1}", p.creep_forces.fy_n),
                    format!("{:.1}", -sigma * p.lateral_force_n),
                    format!("{:.1}", p.vertical_force_n),
                    format!("{:.2}", p.t_gamma_n),
                ]);
            }
        }
        let nadal = |n: Option<f64>| n.map_or("—".to_string(), |v| format!("{v:.3}"));
        // Above Nadal's limit: flagged where the eye reads it.
        let y_over_q = |h: &raildyn::analysis::curving::CurvingWheel| {
            format!("{:.4}{}", h.y_over_q, if h.above_nadal { " !" } else { "" })
        };
        limits.row(vec![
            name.to_string(),
            format!("{:.0}", w.sum_y_outward_n),
            format!("{:.0}", w.prudhomme_limit_n),
            y_over_q(&w.wheels[0]),
            nadal(w.wheels[0].nadal_limit),
            y_over_q(&w.wheels[1]),
            nadal(w.wheels[1].nadal_limit),
        ]);
    }
    let kind = if elastic {
        "elastic contact"
    } else {
        "rigid contact: 1 the tread, 2 the frictionless analytic flange"
    };
    format!(
        "contact patches ({kind}; Y toward the wheel's field side, Q vertical):\n{}\n{}",
        t.render(),
        limits.render()
    )
}

/// `v·scale` to `digits` decimals, or "—" where the patch has no such value (the rigid contact's).
fn milli(v: Option<f64>, scale: f64, digits: usize) -> String {
    v.map_or("—".to_string(), |v| format!("{:.digits$}", v * scale))
}
