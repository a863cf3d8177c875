//! `raildyn stability`: eigenvalues, modes and critical speed of the linear models.

use super::load_config;
use crate::UsageError;
use crate::output::{Format, Num, Table, emit};
use raildyn::analysis::stability::StabilityError;
use raildyn::model::Model;
use raildyn::study::stability_report::{StabilityReport, StabilityReportError, StabilityRequest};
use raildyn::vehicle::StabilityModel;
use std::path::PathBuf;

/// Options of `raildyn stability`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Model: free-wheelset (the paper's §3; the default), restrained-wheelset ([restraint]
    /// springs), bogie (frame and two wheelsets, body moving straight), vehicle (17 DOF). A
    /// configured vehicle (vehicle.preset or a description) is analysed whole: vehicle.
    #[arg(long, value_parser = ["free-wheelset", "restrained-wheelset", "bogie", "vehicle"])]
    model: Option<String>,
    /// Speed for the eigenvalues and modes, m/s (default: operation.speed_m_s).
    #[arg(long, value_name = "M/S", allow_negative_numbers = true)]
    speed_m_s: Option<f64>,
    /// Lower end of the critical-speed search, m/s.
    #[arg(
        long,
        default_value_t = 1.0,
        value_name = "M/S",
        allow_negative_numbers = true
    )]
    speed_min_m_s: f64,
    /// Upper end of the critical-speed search, m/s.
    #[arg(
        long,
        default_value_t = 300.0,
        value_name = "M/S",
        allow_negative_numbers = true
    )]
    speed_max_m_s: f64,
    /// Speeds of the geometric grid that brackets the critical speed (then refined to 1e-6).
    #[arg(long, default_value_t = 40, value_name = "N")]
    grid: usize,
    /// Print the root locus instead: all eigenvalues at N speeds over the search range (CSV
    /// `speed_m_s,re,im`).
    #[arg(long, value_name = "N")]
    root_locus: Option<usize>,
    /// Output format: table, json or csv.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
    /// Write to this file (atomically) instead of standard output.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

fn usage(e: StabilityError) -> anyhow::Error {
    match e {
        StabilityError::Eigen { .. } => anyhow::Error::new(e),
        other => UsageError(other.to_string()).into(),
    }
}

/// Runs the command.
pub fn run(given: &super::Given, args: &Args) -> anyhow::Result<()> {
    let cfg = load_config(given)?;
    super::check_speeds(
        &cfg,
        &[
            ("--speed-m-s", args.speed_m_s),
            ("--speed-min-m-s", Some(args.speed_min_m_s)),
            ("--speed-max-m-s", Some(args.speed_max_m_s)),
        ],
    )?;
    let model = super::model_of(args.model.as_deref(), StabilityModel::FreeWheelset, &cfg)?;
    if !(2..=100_000).contains(&args.grid) {
        return Err(UsageError(format!("--grid {}: must lie in 2 … 100 000", args.grid)).into());
    }
    let assembled = Model::new(cfg).map_err(|e| UsageError(e.to_string()))?;
    if let Some(n) = args.root_locus {
        let system = assembled
            .stability_system(model)
            .map_err(|e| UsageError(e.to_string()))?;
        if !(2..=100_000).contains(&n) {
            return Err(UsageError(format!("--root-locus {n}: must lie in 2 … 100 000")).into());
        }
        let (a, b) = (args.speed_min_m_s, args.speed_max_m_s);
        if !(a.is_finite() && a > 0.0 && b.is_finite() && b > a) {
            return Err(UsageError(format!(
                "--speed-min-m-s {a} --speed-max-m-s {b}: need 0 < min < max"
            ))
            .into());
        }
        let speeds: Vec<f64> = (0..n)
            .map(|i| a * (b / a).powf(i as f64 / (n - 1) as f64))
            .collect();
        let locus = system.root_locus(&speeds).map_err(usage)?;
        let mut s = String::from("speed_m_s,re,im\n");
        for (v, ev) in locus {
            for (re, im) in ev {
                s.push_str(&format!("{},{},{}\n", Num(v), Num(re), Num(im)));
            }
        }
        return emit(&s, args.out.as_deref());
    }
    let request = StabilityRequest {
        model,
        speed_m_s: args.speed_m_s,
        speed_min_m_s: args.speed_min_m_s,
        speed_max_m_s: args.speed_max_m_s,
        grid: args.grid,
    };
    let report = StabilityReport::compute(&assembled, &request).map_err(|e| match e {
        StabilityReportError::Stability(s) => usage(s),
        other => UsageError(other.to_string()).into(),
    })?;
    let text = match args.format {
        Format::Json => serde_json::to_string_pretty(&report)? + "\n",
        Format::Csv => csv(&report),
        Format::Table => table(&report),
    };
    emit(&text, args.out.as_deref())
}

fn table(r: &StabilityReport) -> String {
    let verdict = match (
        r.critical_speed_m_s,
        r.stable_throughout,
        r.unstable_from_start,
    ) {
        (Some(v), _, _) => match r.hunting_frequency_hz {
            Some(f) => format!(
                "critical speed {v:.3} m/s ({:.1} km/h), hunting at {f:.3} Hz",
                v * 3.6
            ),
            None => format!(
                "critical speed {v:.3} m/s ({:.1} km/h), a divergence (a real eigenvalue crosses zero: no oscillation)",
                v * 3.6
            ),
        },
        (None, true, _) => format!(
            "stable throughout {}–{} m/s",
            r.speed_min_m_s, r.speed_max_m_s
        ),
        (None, _, _) => match r.instability {
            Some(raildyn::analysis::stability::Instability::Divergence) => format!(
                "unstable already at {} m/s, the lowest speed searched: a divergence (a real eigenvalue above zero)",
                r.speed_min_m_s
            ),
            _ => format!(
                "unstable already at {} m/s, the lowest speed searched: an oscillation grows",
                r.speed_min_m_s
            ),
        },
    };
    let mut s = format!("model {}: {verdict}\n", r.model);
    if let Some(l) = &r.linearisation {
        s.push_str(&format!(
            "contact linearised for a harmonic motion of amplitude {:.2} mm \
             (contact.linearisation_amplitude_m): γe = {:.5}, Γ = {:.5} rad/m, k_δ = {:.4} rad/m\n",
            l.amplitude_m * 1e3,
            l.equivalent_conicity,
            l.roll_coefficient_rad_m,
            l.contact_angle_slope_rad_m
        ));
    }
    if r.elastic_linearisation {
        s.push_str(&format!(
            "wheelsets linearised in elastic contact: the Jacobian of the nonlinear equations \
             at the centred state, height and roll balanced (contact.linearisation = {})\n",
            r.linearised
        ));
    } else if r.linearised == "jacobian" {
        s.push_str(
            "wheelsets linearised as the time domain runs them: the Jacobian of the nonlinear \
             equations at the centred state, the creep coefficients following the pose and the \
             load (contact.linearisation = jacobian)\n",
        );
    } else if r.linearisation.is_none() {
        s.push_str(
            "contact linearised at the centre: the geometry's slopes and the centred contact's \
             creep coefficients (contact.linearisation = geometry; `jacobian` differentiates \
             the nonlinear equations)\n",
        );
    }
    s.push_str(&format!("\nmodes at {} m/s:\n", r.speed_m_s));
    let mut t = Table::new(&["re[1/s]", "im[rad/s]", "f[Hz]", "ζ", "dominant DOF"]);
    for m in &r.modes {
        let dom = m
            .shape
            .iter()
            .max_by(|a, b| a.magnitude.total_cmp(&b.magnitude))
            .map_or(String::new(), |c| c.dof.clone());
        t.row(vec![
            format!("{:.4}", m.re),
            format!("{:.4}", m.im),
            format!("{:.3}", m.frequency_hz),
            format!("{:.4}", m.damping_ratio),
            dom,
        ]);
    }
    s.push_str(&t.render());
    s
}

/// One row per mode, the verdict's fields (the same on every row) first.
fn csv(report: &StabilityReport) -> String {
    // One row per mode; the verdict's fields, the same on every row, first.
    let mut s = String::from(
        "model,critical_speed_m_s,hunting_frequency_hz,instability,stable_throughout,\
unstable_from_start,speed_min_m_s,speed_max_m_s,speed_m_s,re,im,frequency_hz,damping_ratio\n",
    );
    let opt = |v: Option<f64>| v.map_or(String::new(), |x| Num(x).to_string());
    let case = format!(
        "{},{},{},{},{},{},{},{},{}",
        report.model,
        opt(report.critical_speed_m_s),
        opt(report.hunting_frequency_hz),
        report.instability.map_or("", |i| match i {
            raildyn::analysis::stability::Instability::Hunting => "hunting",
            raildyn::analysis::stability::Instability::Divergence => "divergence",
        }),
        report.stable_throughout,
        report.unstable_from_start,
        Num(report.speed_min_m_s),
        Num(report.speed_max_m_s),
        Num(report.speed_m_s),
    );
    for m in &report.modes {
        s.push_str(&format!(
            "{case},{},{},{},{}\n",
            Num(m.re),
            Num(m.im),
            Num(m.frequency_hz),
            Num(m.damping_ratio)
        ));
    }
    s
}
