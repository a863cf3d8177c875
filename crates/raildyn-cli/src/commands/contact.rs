//! `raildyn contact`: the contact geometry versus lateral displacement.

use super::load_config;
use crate::UsageError;
use crate::output::{Format, Num, Table, emit};
use raildyn::config::{Config, ContactModel};
use raildyn::contact::rigid_profile::wheelset::ContactTable;
use raildyn::contact::{
    ContactError, ContactGeometry, ContactRow, TreadShape, TwoArcConstants, contact_table,
    symmetric_grid,
};
use raildyn::model;
use serde::Serialize;
use std::path::PathBuf;
use std::sync::Arc;

/// Options of `raildyn contact`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Largest lateral displacement of the wheelset, mm (the table runs from −y-max to +y-max).
    #[arg(
        long,
        default_value_t = 10.0,
        value_name = "MM",
        allow_negative_numbers = true
    )]
    pub(super) y_max_mm: f64,
    /// Step of the lateral displacement, mm.
    #[arg(
        long,
        default_value_t = 0.5,
        value_name = "MM",
        allow_negative_numbers = true
    )]
    y_step_mm: f64,
    /// Wheelset yaw angle relative to the track, rad (anticlockwise seen from above).
    #[arg(
        long,
        default_value_t = 0.0,
        value_name = "RAD",
        allow_negative_numbers = true
    )]
    pub(super) yaw_rad: f64,
    /// One pose under load instead of the table over y (the Manchester contact benchmark's
    /// form): the wheelset's lateral shift, mm (+ to the left). Each wheel's approach is solved
    /// so that the vertical force on it is --wheel-load-n; needs the elastic contact
    /// (contact.model = "profiles").
    #[arg(long, value_name = "MM", allow_negative_numbers = true)]
    pub(super) at_y_mm: Option<f64>,
    /// With --at-y-mm: the wheelset roll, rad (left wheel up; default: the rigid contact's roll
    /// at that shift).
    #[arg(
        long,
        value_name = "RAD",
        allow_negative_numbers = true,
        requires = "at_y_mm"
    )]
    pub(super) roll_rad: Option<f64>,
    /// With --at-y-mm: the vertical force of each rail on its wheel, N (default: half the
    /// static axle load of the config).
    #[arg(
        long,
        value_name = "N",
        allow_negative_numbers = true,
        requires = "at_y_mm"
    )]
    pub(super) wheel_load_n: Option<f64>,
    /// With --at-y-mm: running speed, m/s (default: operation.speed_m_s); the wheels spin at
    /// V/r0.
    #[arg(
        long,
        value_name = "M/S",
        allow_negative_numbers = true,
        requires = "at_y_mm"
    )]
    pub(super) speed_m_s: Option<f64>,
    /// With --at-y-mm: the wheelset's angular velocity about its axle, rad/s (rolling forward
    /// positive; default V/r0 with r0 = wheelset.rolling_radius_m). The benchmark prescribes it.
    #[arg(
        long,
        value_name = "RAD/S",
        allow_negative_numbers = true,
        requires = "at_y_mm"
    )]
    pub(super) spin_rad_s: Option<f64>,
    /// Output format: table (mm and mrad for reading), json or csv (SI units).
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub(super) format: Format,
    /// Write to this file (atomically) instead of standard output.
    #[arg(long, value_name = "FILE")]
    pub(super) out: Option<PathBuf>,
}

#[derive(Serialize)]
struct Report<'a> {
    model: &'static str,
    yaw_rad: f64,
    constants: TwoArcConstants,
    rows: &'a [ContactRow],
}

fn contact_error(e: ContactError) -> anyhow::Error {
    match e {
        ContactError::NoConvergence { .. } => anyhow::Error::new(e),
        other => UsageError(other.to_string()).into(),
    }
}

/// Runs the command.
pub fn run(given: &super::Given, args: &Args) -> anyhow::Result<()> {
    let cfg = load_config(given)?;
    if let Some(y_mm) = args.at_y_mm {
        return super::contact_loaded::run(cfg, y_mm, args);
    }
    let check = |name: &str, v: f64, ok: bool, rule: &str| {
        if ok {
            Ok(())
        } else {
            Err(UsageError(format!(
                "--{name} {}: {rule}",
                raildyn::invalid::number(v)
            )))
        }
    };
    let (ymax, step, yaw) = (args.y_max_mm, args.y_step_mm, args.yaw_rad);
    check(
        "y-max-mm",
        ymax,
        ymax.is_finite() && ymax >= 0.0,
        "must be a non-negative number of mm",
    )?;
    check(
        "y-step-mm",
        step,
        step.is_finite() && step > 0.0,
        "must be a positive number of mm",
    )?;
    check(
        "y-step-mm",
        step,
        ymax / step <= 1e6,
        "gives more than 2 000 001 rows; use a larger step",
    )?;
    check(
        "yaw-rad",
        yaw,
        yaw.is_finite() && yaw.abs() < 0.5,
        "must be a finite angle below 0.5 rad",
    )?;
    // A profile table is built once (≈10 ms for the default 401 shifts) and used for the rows,
    // the constants and the jumps.
    let profile_table = if cfg.contact.model == ContactModel::Profiles {
        Some(model::profile_table(&cfg).map_err(contact_error)?)
    } else {
        None
    };
    let geometry: Arc<dyn ContactGeometry> = match &profile_table {
        Some(t) => Arc::new(t.clone()),
        None => model::contact_geometry(&cfg).map_err(contact_error)?,
    };
    let ys = symmetric_grid(ymax * 1e-3, step * 1e-3).map_err(contact_error)?;
    let rows = contact_table(geometry.as_ref(), &ys, yaw).map_err(|e| match e {
        ContactError::OutsideDomain { .. } => UsageError(format!(
            "--y-max-mm {ymax}: {e} (model {}); reduce the range",
            geometry.name()
        ))
        .into(),
        e => contact_error(e),
    })?;
    let constants = model::constants(&cfg, geometry.as_ref()).map_err(contact_error)?;
    let text = match args.format {
        Format::Json => {
            let mut s = serde_json::to_string_pretty(&Report {
                model: geometry.name(),
                yaw_rad: yaw,
                constants,
                rows: &rows,
            })?;
            s.push('\n');
            s
        }
        Format::Csv if profile_table.is_some() && yaw != 0.0 => {
            return Err(UsageError(format!(
                "--yaw-rad {yaw} with contact.model = \"profiles\": the CSV is computed per shift \
                 by the profile search, which has no yaw; the table and JSON formats give the \
                 interpolated geometry with yaw to first order (the longitudinal contact \
                 positions X = ∓α(e − r·tan δ), radii and angles at zero yaw)"
            ))
            .into());
        }
        Format::Csv if profile_table.is_some() => profile_csv(&cfg, &ys)?,
        Format::Csv => csv(&rows),
        Format::Table => table(
            &cfg,
            geometry.name(),
            yaw,
            &constants,
            &rows,
            profile_table.as_ref(),
        ),
    };
    emit(&text, args.out.as_deref())
}

/// The profile contact computed at each shift (not interpolated), with the positions on wheel
/// and rail, the curvatures and the two-point flags.
fn profile_csv(cfg: &Config, ys: &[f64]) -> anyhow::Result<String> {
    let ws = model::profile_wheelset(cfg).map_err(contact_error)?;
    let none = |y: f64| {
        UsageError(format!(
            "no contact inside both profiles' ranges at y = {:.3} mm (the profiles do not touch, \
             or the touch lies at a profile's end); reduce --y-max-mm",
            y * 1e3
        ))
    };
    let z0 = ws.row(0.0).ok_or_else(|| none(0.0))?.centre_height_m;
    let mut s = String::from("y_m,roll_rad,centre_height_m,delta_r_m");
    for side in ["left", "right"] {
        for col in [
            "rolling_radius_m",
            "contact_angle_rad",
            "lateral_position_m",
            "wheel_position_m",
            "rail_position_m",
            "wheel_rolling_curvature_per_m",
            "wheel_lateral_curvature_per_m",
            "rail_lateral_curvature_per_m",
            "two_point",
        ] {
            s.push_str(&format!(",{side}_{col}"));
        }
    }
    s.push('\n');
    for &y in ys {
        let r = ws.row(y).ok_or_else(|| none(y))?;
        let mut cells = vec![
            format!("{}", Num(y)),
            format!("{}", Num(r.roll_rad)),
            format!("{}", Num(r.centre_height_m - z0)),
            format!(
                "{}",
                Num(r.left.contact.rolling_radius_m - r.right.contact.rolling_radius_m)
            ),
        ];
        for w in [&r.left, &r.right] {
            let k = w
                .contact
                .curvatures
                .unwrap_or(raildyn::contact::ContactCurvatures {
                    wheel_rolling_per_m: f64::NAN,
                    wheel_lateral_per_m: f64::NAN,
                    rail_rolling_per_m: f64::NAN,
                    rail_lateral_per_m: f64::NAN,
                });
            for v in [
                w.contact.rolling_radius_m,
                w.contact.contact_angle_rad,
                w.contact.lateral_position_m,
                w.wheel_position_m,
                w.rail_position_m,
                k.wheel_rolling_per_m,
                k.wheel_lateral_per_m,
                k.rail_lateral_per_m,
            ] {
                cells.push(Num(v).to_string());
            }
            cells.push(if w.two_point { "1" } else { "0" }.into());
        }
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    Ok(s)
}

fn csv(rows: &[ContactRow]) -> String {
    let mut s = String::from(
        "y_m,roll_rad,centre_height_m,delta_r_m,\
left_rolling_radius_m,left_contact_angle_rad,left_lateral_position_m,left_longitudinal_position_m,\
right_rolling_radius_m,right_contact_angle_rad,right_lateral_position_m,right_longitudinal_position_m\n",
    );
    for r in rows {
        let (l, q) = (&r.left, &r.right);
        let cells = [
            r.y_m,
            r.roll_rad,
            r.centre_height_m,
            r.delta_r_m,
            l.rolling_radius_m,
            l.contact_angle_rad,
            l.lateral_position_m,
            l.longitudinal_position_m,
            q.rolling_radius_m,
            q.contact_angle_rad,
            q.lateral_position_m,
            q.longitudinal_position_m,
        ];
        let line: Vec<String> = cells.iter().map(|v| Num(*v).to_string()).collect();
        s.push_str(&line.join(","));
        s.push('\n');
    }
    s
}

fn table(
    cfg: &Config,
    model: &str,
    yaw: f64,
    k: &TwoArcConstants,
    rows: &[ContactRow],
    profile_table: Option<&ContactTable>,
) -> String {
    let beta = cfg.track.rail_inclination_rad.rad();
    let shape = match k.tread_shape {
        TreadShape::Concave => "concave",
        TreadShape::Straight => "straight",
        TreadShape::Convex => "convex",
    };
    let radius = if k.wheel_transverse_radius_m.is_finite() {
        format!("{:.4} m", k.wheel_transverse_radius_m)
    } else {
        "∞".to_string()
    };
    if let Some(table) = profile_table {
        let mut s = profile_header(cfg, yaw, k, &radius, table);
        s.push_str(&rows_table(rows));
        return s;
    }
    let mut s = format!(
        "contact model {model}: δ'0 = δ0 + β = {:.5} rad (β = {beta:.5} rad), yaw {yaw} rad\n\
         γe = {:.5}   Γ = {:.5} rad/m   R = {radius} ({shape} tread)   R' = {} m   r0 = {} m   e0 = {} m\n\n",
        k.effective_contact_angle_rad,
        k.equivalent_conicity,
        k.roll_coefficient,
        cfg.contact.rail_transverse_radius_m,
        cfg.wheelset.rolling_radius_m,
        cfg.wheelset.contact_half_distance_m,
    );
    s.push_str(&rows_table(rows));
    s
}

/// The header of a profile table: the pair, the central constants, the jumps, the right side.
fn profile_header(
    cfg: &Config,
    yaw: f64,
    k: &TwoArcConstants,
    radius: &str,
    table: &ContactTable,
) -> String {
    let beta = cfg.track.rail_inclination_rad.rad();
    let c = &cfg.contact;
    let mut s = format!(
        "contact model profiles: wheel {} on rail {}, β = {beta:.5} rad, gauge {} m, \
         back-to-back {} m, r0 = {} m, yaw {yaw} rad\n\
         centre: δ0 = {:.5} rad   dΔr/dy/2 = {:.5}   dψ/dy = {:.5} rad/m   R = {radius}\n\
         (rigid contact with roll, a table over ±{} mm at {} mm, interpolated){}\n\n",
        c.wheel_profile,
        c.rail_profile,
        cfg.track.gauge_m,
        c.back_to_back_m,
        cfg.wheelset.rolling_radius_m,
        k.effective_contact_angle_rad,
        k.equivalent_conicity,
        k.roll_coefficient,
        c.profile_table_y_max_m * 1e3,
        c.profile_table_step_m * 1e3,
        if yaw != 0.0 {
            "\n(yaw to first order only: it moves the contacts longitudinally, X = ∓α(e − r·tan δ); \
             radii, angles and roll are those at zero yaw)"
        } else {
            ""
        },
    );
    {
        let jumps: Vec<String> = table
            .jumps()
            .iter()
            .map(|j| {
                format!(
                    "{} wheel at y = {:.4} mm (contact {:.1}→{:.1} mm)",
                    j.wheel,
                    0.5 * (j.y_from_m + j.y_to_m) * 1e3,
                    j.position_from_m * 1e3,
                    j.position_to_m * 1e3
                )
            })
            .collect();
        if !jumps.is_empty() {
            s.push_str(&format!(
                "contact-point jumps (located to 1 µm; the tabulated \
                 geometry steps there):\n  {}\n\n",
                jumps.join("\n  ")
            ));
        }
    }
    let right: Vec<String> = [
        c.wheel_profile_right.as_ref().map(|w| format!("wheel {w}")),
        c.rail_profile_right.as_ref().map(|r| format!("rail {r}")),
        c.rolling_radius_right_m.map(|r| format!("r0 = {r} m")),
        cfg.track
            .rail_inclination_right_rad
            .map(|b| format!("β = {:.5} rad", b.rad())),
    ]
    .into_iter()
    .flatten()
    .collect();
    if table
        .jumps()
        .iter()
        .any(|j| j.y_to_m > -1e-4 - 1e-12 && j.y_from_m < 1e-4 + 1e-12)
    {
        if let Some(i) = s.find("centre: ") {
            let end = s[i..].find('\n').map_or(s.len(), |e| i + e);
            s.insert_str(
                end,
                "  (a contact jump within ±0.1 mm of the centre: these slopes span it)",
            );
        }
    }
    if !right.is_empty() {
        s.insert_str(
            s.find('\n').map_or(0, |i| i + 1),
            &format!("right side differs: {}\n", right.join(", ")),
        );
    }
    s
}

fn rows_table(rows: &[ContactRow]) -> String {
    let mut t = Table::new(&[
        "y[mm]", "ψ[mrad]", "z[mm]", "Δr[mm]", "r1[mm]", "r2[mm]", "δ1[rad]", "δ2[rad]", "e1[mm]",
        "e2[mm]",
    ]);
    for r in rows {
        t.row(vec![
            format!("{:.2}", r.y_m * 1e3),
            format!("{:.4}", r.roll_rad * 1e3),
            format!("{:.4}", r.centre_height_m * 1e3),
            format!("{:.4}", r.delta_r_m * 1e3),
            format!("{:.3}", r.left.rolling_radius_m * 1e3),
            format!("{:.3}", r.right.rolling_radius_m * 1e3),
            format!("{:.5}", r.left.contact_angle_rad),
            format!("{:.5}", r.right.contact_angle_rad),
            format!("{:.3}", r.left.lateral_position_m * 1e3),
            format!("{:.3}", r.right.lateral_position_m * 1e3),
        ]);
    }
    t.render()
}
