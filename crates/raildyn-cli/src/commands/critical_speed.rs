//! `raildyn critical-speed`: the nonlinear critical speed by the ramp method, the
//! initial-disturbance method or a bifurcation diagram of constant-speed runs
//! (`raildyn::analysis::hunting`), with the linear critical speed beside it.

use super::load_config;
use crate::UsageError;
use crate::output::{Format, Num, emit};
use raildyn::analysis::hunting::RampOutcome;
use raildyn::analysis::simulation::SimulationError;
use raildyn::model::Model;
use raildyn::study::critical_speed::{
    CriticalSpeedError, CriticalSpeedRequest, Method, NonlinearCriticalSpeed,
    nonlinear_critical_speed,
};
use raildyn::vehicle::StabilityModel;
use std::fmt::Write as _;
use std::path::PathBuf;

/// Options of `raildyn critical-speed`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The model (as `raildyn simulate`).
    #[arg(long, value_parser = ["free-wheelset", "restrained-wheelset", "bogie", "vehicle"])]
    model: Option<String>,
    /// ramp: one run with the speed falling from --speed-from-m-s to --speed-to-m-s over
    /// --duration-s, the critical speed where the last swing of |y| reaches --threshold-mm;
    /// disturbance: bisection between --speed-to-m-s and --speed-from-m-s for the speed above
    /// which --initial-lateral-mm no longer decays in --duration-s; bifurcation: the
    /// limit-cycle amplitude (largest |y| of the last quarter of each run) at every speed of
    /// --speeds. A run decays when its envelope falls faster than 2e-3 1/s over its second
    /// half.
    #[arg(long, default_value = "ramp", value_parser = ["ramp", "disturbance", "bifurcation"])]
    method: String,
    /// Upper speed, m/s (default: 1.2 × the linear critical speed).
    #[arg(long, value_name = "M/S", allow_hyphen_values = true)]
    speed_from_m_s: Option<f64>,
    /// Lower speed, m/s (default: 0.6 × the linear critical speed).
    #[arg(long, value_name = "M/S", allow_hyphen_values = true)]
    speed_to_m_s: Option<f64>,
    /// Speeds of the bifurcation diagram, m/s: `start:stop:step` or `v1,v2,…` (default: 13
    /// speeds over the two speeds above).
    #[arg(long, value_name = "M/S")]
    speeds: Option<String>,
    /// Simulated time: of the ramp, or of each constant-speed run, s (default 60 for the
    /// ramp, 10 for the others).
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    duration_s: Option<f64>,
    /// The leading wheelset's initial lateral displacement, mm (default 5 for the ramp and the
    /// bifurcation diagram, onto the limit cycle; 1 for the disturbance method).
    #[arg(long, value_name = "MM", allow_hyphen_values = true)]
    initial_lateral_mm: Option<f64>,
    /// The ramp's threshold on |y|, mm.
    #[arg(
        long,
        default_value_t = 0.5,
        value_name = "MM",
        allow_hyphen_values = true
    )]
    threshold_mm: f64,
    /// The disturbance method's bracket width, m/s.
    #[arg(
        long,
        default_value_t = 0.25,
        value_name = "M/S",
        allow_hyphen_values = true
    )]
    tolerance_m_s: f64,
    /// table, json, or csv (the bifurcation diagram's or the runs' speed, amplitude; the ramp's
    /// peaks).
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
    /// Output file (written atomically; default: standard output).
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

fn failure(e: CriticalSpeedError) -> anyhow::Error {
    match e {
        CriticalSpeedError::Simulation(SimulationError::Integration(ref i)) => {
            let left = matches!(
                i,
                raildyn::numerics::ode::OdeError::Rhs {
                    error: raildyn::vehicle::wheelset::dynamics::DynamicsError::Geometry(_),
                    ..
                }
            );
            if left {
                anyhow::anyhow!(
                    "{e}\n(the ramp's run left the contact geometry: the wheel climbed its flange or ran beyond the profile table's shifts; start the ramp lower with --speed-from-m-s, or see where with --method bifurcation)"
                )
            } else {
                anyhow::anyhow!("{e}")
            }
        }
        other => UsageError(
            other
                .to_string()
                .replace("speed_from_m_s", "--speed-from-m-s")
                .replace("speed_to_m_s", "--speed-to-m-s")
                .replace("duration_s", "--duration-s")
                .replace("threshold_m", "--threshold-mm (in m)")
                .replace("tolerance_m_s", "--tolerance-m-s")
                .replace("initial_lateral_m", "--initial-lateral-mm (in m)"),
        )
        .into(),
    }
}

/// Runs the command.
pub fn run(given: &super::Given, args: &Args) -> anyhow::Result<()> {
    let cfg = load_config(given)?;
    super::check_speeds(
        &cfg,
        &[
            ("--speed-from-m-s", args.speed_from_m_s),
            ("--speed-to-m-s", args.speed_to_m_s),
        ],
    )?;
    let which = super::model_of(args.model.as_deref(), StabilityModel::Bogie, &cfg)?;
    let cfg = raildyn::model::time_domain_config(cfg, which);
    let model = Model::new(cfg).map_err(|e| UsageError(e.to_string()))?;
    let speeds = match &args.speeds {
        Some(spec) => Some(
            raildyn::study::sweep::parse_values(&format!("--speeds {spec}"), spec)
                .map_err(|e| UsageError(format!("--speeds {spec}: {}", e.reason)))?
                .iter()
                .map(|t| {
                    t.parse::<f64>().map_err(|_| {
                        UsageError(format!("--speeds {spec}: {t:?} is not a speed in m/s"))
                    })
                })
                .collect::<Result<Vec<_>, _>>()?,
        ),
        None => None,
    };
    for &v in speeds.iter().flatten() {
        super::check_speeds(model.config(), &[("--speeds", Some(v))])?;
    }
    let request = CriticalSpeedRequest {
        model: which,
        method: Method::parse(&args.method).unwrap_or(Method::Ramp),
        speed_from_m_s: args.speed_from_m_s,
        speed_to_m_s: args.speed_to_m_s,
        speeds,
        duration_s: args.duration_s,
        initial_lateral_m: args.initial_lateral_mm.map(|mm| mm * 1e-3),
        threshold_m: args.threshold_mm * 1e-3,
        tolerance_m_s: args.tolerance_m_s,
    };
    let report = nonlinear_critical_speed(&model, &request).map_err(failure)?;
    let text = match args.format {
        Format::Json => serde_json::to_string_pretty(&report)? + "\n",
        Format::Csv => csv(&report),
        Format::Table => table(&report, args),
    };
    emit(&text, args.out.as_deref())
}

fn csv(r: &NonlinearCriticalSpeed) -> String {
    let mut s = String::new();
    if let Some(ramp) = &r.ramp {
        s.push_str("speed_m_s,peak_abs_lateral_m\n");
        for (v, y) in &ramp.peaks {
            let _ = writeln!(s, "{},{}", Num(*v), Num(*y));
        }
    } else {
        let runs = r
            .bifurcation
            .as_deref()
            .or(r.disturbance.as_ref().map(|d| d.runs.as_slice()))
            .unwrap_or(&[]);
        s.push_str("speed_m_s,amplitude_m,previous_amplitude_m,decays\n");
        for p in runs {
            let _ = writeln!(
                s,
                "{},{},{},{}",
                Num(p.speed_m_s),
                Num(p.amplitude_m),
                Num(p.previous_amplitude_m),
                p.decays
            );
        }
    }
    s
}

/// The table's first line: the model and its linear critical speed, with the elastic
/// linearisation named where it is the one.
fn first_line(r: &NonlinearCriticalSpeed) -> String {
    let linear = r
        .linear_critical_speed_m_s
        .map_or("none in 1–300 m/s".into(), |v| format!("{v:.3} m/s"));
    let of = if r.elastic_linearisation {
        " (elastic linearisation, contact.linearisation = elastic)"
    } else {
        ""
    };
    format!("model {}: linear critical speed {linear}{of}\n", r.model)
}

fn table(r: &NonlinearCriticalSpeed, args: &Args) -> String {
    let mut s = first_line(r);
    match (&r.ramp, &r.disturbance, &r.bifurcation) {
        (Some(ramp), _, _) => {
            let verdict = match ramp.outcome {
                RampOutcome::DiesOut => format!(
                    "the limit cycle dies out at {:.3} m/s (the last swing of |y| ≥ {} mm)",
                    ramp.critical_speed_m_s.unwrap_or(f64::NAN),
                    args.threshold_mm
                ),
                RampOutcome::HuntsToTheEnd => format!(
                    "still hunting at {:.3} m/s, the ramp's end: lower --speed-to-m-s",
                    r.speed_to_m_s
                ),
                RampOutcome::DecaysAtTheStart => format!(
                    "the {} mm disturbance decays as the ramp begins (its last swing of |y| ≥ {} mm at {:.3} m/s, within the first tenth of the ramp): no limit cycle at {:.3} m/s; raise --speed-from-m-s",
                    r.initial_lateral_m * 1e3,
                    args.threshold_mm,
                    ramp.peaks
                        .iter()
                        .rev()
                        .find(|p| p.1 >= args.threshold_mm * 1e-3)
                        .map_or(f64::NAN, |p| p.0),
                    r.speed_from_m_s
                ),
                RampOutcome::NeverHunts => format!(
                    "no swing reaches {} mm: no hunting at {:.3} m/s from {} mm; raise --speed-from-m-s or --initial-lateral-mm",
                    args.threshold_mm,
                    r.speed_from_m_s,
                    r.initial_lateral_m * 1e3
                ),
            };
            let _ = writeln!(
                s,
                "ramp {:.3} → {:.3} m/s over {} s from y(0) = {} mm: {verdict}",
                r.speed_from_m_s,
                r.speed_to_m_s,
                r.duration_s,
                r.initial_lateral_m * 1e3
            );
        }
        (_, Some(d), _) => {
            let verdict = match (d.critical_speed_m_s, d.decays_at_m_s, d.persists_at_m_s) {
                (Some(v), Some(a), Some(b)) => {
                    format!("decays at {a:.3} m/s and not at {b:.3} m/s: critical speed {v:.3} m/s")
                }
                (_, Some(_), _) => format!("decays even at {:.3} m/s", r.speed_from_m_s),
                _ => format!("does not decay even at {:.3} m/s", r.speed_to_m_s),
            };
            let _ = writeln!(
                s,
                "y(0) = {} mm, {} s per run, {} runs: the disturbance {verdict}",
                r.initial_lateral_m * 1e3,
                r.duration_s,
                d.runs.len()
            );
        }
        (_, _, Some(points)) => {
            let _ = writeln!(
                s,
                "limit-cycle amplitude (largest |y| of each run's last quarter) from y(0) = {} mm, {} s per run:",
                r.initial_lateral_m * 1e3,
                r.duration_s
            );
            for p in points {
                if let Some(t) = p.left_geometry_at_s {
                    let _ = writeln!(
                        s,
                        "  {:>8.3} m/s  left the contact geometry at t = {t:.3} s (flange climb, or beyond the profile table's shifts)",
                        p.speed_m_s
                    );
                    continue;
                }
                let _ = writeln!(
                    s,
                    "  {:>8.3} m/s  {:>7.3} mm  σ {:>8}  {}",
                    p.speed_m_s,
                    p.amplitude_m * 1e3,
                    p.envelope_rate_per_s
                        .map_or("–".into(), |r| format!("{r:+.4}")),
                    if p.decays { "decays" } else { "persists" }
                );
            }
            let _ = writeln!(
                s,
                "nonlinear critical speed (the lowest speed from which on no run decays): {}",
                r.nonlinear_critical_speed_m_s
                    .map_or("none in the speeds run".into(), |v| format!("{v:.3} m/s"))
            );
        }
        _ => {}
    }
    s
}
