//! `raildyn simulate`: the nonlinear equations integrated in time: the free or
//! restrained wheelset, the bogie and the 17-DOF vehicle with nonlinear wheelsets and linear
//! suspensions (with the configured bump stops and yaw dampers), on straight track or through a
//! curve entry, with a lateral alignment irregularity from a file.

use super::load_config;
use super::simulate_text::{bounce_line, envelope_lines, unsigned_zero};
use crate::UsageError;
use crate::output::{Num, emit, emit_bytes};
use raildyn::analysis::simulation::{
    SystemHistory, TrackInput, WheelsetRun, simulate_on_track_until_stopped,
};
use raildyn::model::Model;
use raildyn::numerics::ode::OdeOptions;
use raildyn::track::irregularity::LateralAlignment;
use raildyn::track::layout::TrackLayout;
use raildyn::vehicle::StabilityModel;
use serde::Serialize;
use std::fmt::Write as _;
use std::io::IsTerminal;
use std::path::PathBuf;

/// Output format of `raildyn simulate`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// The summary for reading.
    Table,
    /// One JSON document: the summary, the solver's statistics and the series.
    Json,
    /// The time series, comma-separated with a header line (SI units).
    Csv,
    /// The time series as an Apache Parquet file (needs --out).
    Parquet,
}

/// Options of `raildyn simulate`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    /// The model: the free wheelset, the wheelset on the `[restraint]` springs to a frame moving
    /// at V, the bogie (frame and two wheelsets, the secondary to a body moving straight) or the
    /// paper's 17-DOF vehicle; the wheelsets by their nonlinear equations, the suspensions linear.
    /// On real profiles (`contact.model=profiles`) the wheelsets run in the elastic multi-point
    /// contact, their height and roll balancing the load at every step, the contact from a table
    /// over each wheel's position and roll (about 4× the cost of the rigid table, which `--set
    /// contact.normal=rigid` selects; `--set contact.elastic_table=false` evaluates the direct
    /// search at every step, 3–6× slower); a wheel lifting off its rail or climbing its flange
    /// (the height and roll are quasi-static: a hard flange impact too) stops the run: the samples
    /// before the stop are still written (JSON: `stopped` with its time and reason), then the
    /// command fails with the reason.
    #[arg(long, value_parser = ["free-wheelset", "restrained-wheelset", "bogie", "vehicle"])]
    model: Option<String>,
    /// The track: `tangent` (straight); `curve`: --tangent-m of straight track, a clothoid of
    /// --transition-m over which the curvature and the cant rise linearly, then the circular
    /// curve of track.curve_radius_m (m, positive to the left) with track.cant_m (m, on the
    /// outer rail); `file`: straight track with the --irregularities file (which `tangent` and
    /// `curve` take too).
    #[arg(long, default_value = "tangent", value_parser = ["tangent", "curve", "file"])]
    scenario: String,
    /// Straight track before the transition (curve scenario), m from the leading axle's start.
    #[arg(
        long,
        default_value_t = 20.0,
        value_name = "M",
        allow_hyphen_values = true
    )]
    tangent_m: f64,
    /// Length of the clothoid transition (curve scenario), m (at least 1).
    #[arg(
        long,
        default_value_t = 60.0,
        value_name = "M",
        allow_hyphen_values = true
    )]
    transition_m: f64,
    /// Constant speed V, m/s (default: operation.speed_m_s).
    #[arg(
        long,
        value_name = "M/S",
        allow_hyphen_values = true,
        conflicts_with = "speed_from_m_s"
    )]
    speed_m_s: Option<f64>,
    /// A speed ramp: the speed at the start, m/s (with --speed-to-m-s; the speed imposed
    /// changes linearly over --duration-s, the ramp method of the nonlinear critical speed).
    #[arg(
        long,
        value_name = "M/S",
        allow_hyphen_values = true,
        requires = "speed_to_m_s"
    )]
    speed_from_m_s: Option<f64>,
    /// A speed ramp: the speed at the end, m/s.
    #[arg(
        long,
        value_name = "M/S",
        allow_hyphen_values = true,
        requires = "speed_from_m_s"
    )]
    speed_to_m_s: Option<f64>,
    /// Track irregularities: a CSV with the header
    /// `s_m,lateral_m[,cross_level_m][,gauge_m][,vertical_m]` (m; lateral alignment positive to
    /// the left, cross level the right rail's height over the left's, gauge the excess over
    /// track.gauge_m (each rail moved out by half of it, real profiles in elastic contact
    /// only), vertical level positive up; s along the track, the leading axle at s = 0 at the
    /// start), the alignment, gauge and level applied to each wheelset at its own position, the
    /// cross level to every body at its own as a local cant. A vertical level other than zero
    /// adds the bogie frames' and the body's bounce and pitch (columns `bogie1.bounce_m`,
    /// `car_body.pitch_rad`, …; docs/model.md §13.7), which load and unload the wheelsets.
    #[arg(long, value_name = "FILE")]
    irregularities: Option<PathBuf>,
    /// A lateral alignment generated from a published spectrum instead of a file:
    /// `ore-b176-high` (ORE B176's high-level density, A = 6.125e-7 m·rad, Ω_c = 0.8246 rad/m,
    /// Ω_r = 0.0206 rad/m; docs/model.md §13.5), 2 000 cosines with phases from --seed between
    /// --wavelength-min-m and --wavelength-max-m, over the distance run.
    #[arg(long, value_name = "SPECTRUM", value_parser = ["ore-b176-high"], conflicts_with = "irregularities")]
    spectrum: Option<String>,
    /// The seed of the generated alignment's phases (the same seed, the same track).
    #[arg(long, default_value_t = 1, requires = "spectrum")]
    seed: u64,
    /// The shortest wavelength of the generated alignment, m.
    #[arg(long, value_name = "M", default_value_t = 3.0, requires = "spectrum")]
    wavelength_min_m: f64,
    /// The longest wavelength of the generated alignment, m.
    #[arg(long, value_name = "M", default_value_t = 150.0, requires = "spectrum")]
    wavelength_max_m: f64,
    /// Simulated time, s (default 5 s unless --distance-m is given).
    #[arg(
        long,
        value_name = "S",
        allow_hyphen_values = true,
        conflicts_with = "distance_m"
    )]
    duration_s: Option<f64>,
    /// Distance to run instead of a time, m (the duration follows from the speed or the ramp).
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    distance_m: Option<f64>,
    /// Initial lateral displacement y(0), mm (at rest otherwise).
    #[arg(
        long,
        default_value_t = 1.0,
        value_name = "MM",
        allow_hyphen_values = true
    )]
    initial_lateral_mm: f64,
    /// Initial lateral displacement y(0) in metres instead of `--initial-lateral-mm`, m.
    #[arg(
        long,
        value_name = "M",
        allow_hyphen_values = true,
        conflicts_with = "initial_lateral_mm"
    )]
    initial_lateral_m: Option<f64>,
    /// Time between output samples, s.
    #[arg(
        long,
        default_value_t = 0.005,
        value_name = "S",
        allow_hyphen_values = true
    )]
    output_step_s: f64,
    /// The integrator: auto (Dormand–Prince 5(4), explicit, handing the rest of the run to BDF
    /// where it turns stiff with steps below 0.1 ms: a stiff damper or a crawling speed), dopri5
    /// (Dormand–Prince throughout) or bdf (diffsol's variable-order BDF, implicit, throughout:
    /// many times fewer evaluations where the creep modes are stiff and the motion smooth;
    /// docs/PERFORMANCE.md "Integrators compared").
    #[arg(long, default_value = "auto", value_parser = ["auto", "dopri5", "bdf"])]
    integrator: String,
    /// Relative tolerance of the integrator (absolute 1e-9 of the state).
    #[arg(
        long,
        default_value_t = 1e-6,
        value_name = "TOL",
        allow_hyphen_values = true
    )]
    rtol: f64,
    /// table: the summary; csv: the time series (time_s, distance_m, speed_m_s, then every
    /// state as <body>.<dof>_<unit>, then per wheelset Y/Q and ΔQ/Q of each wheel, the axle's
    /// ΣY in N, and per wheel the rail's lateral and vertical force in N, its wear number Tγ
    /// in N and its largest contact angle in rad, summed or taken over its contact patches,
    /// then per wheel its three most loaded patches by contact angle from the tread, each one's
    /// normal force in N and contact angle in rad, zeros where it has fewer); json: summary
    /// (over a vertical level also each body's largest bounce in m and pitch in rad), solver
    /// statistics and the series; parquet: the CSV's columns as an Apache Parquet file
    /// (DOUBLE columns, nulls for the CSV's empty cells; needs --out).
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
    /// Output file (written atomically; default: standard output).
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
}

#[derive(Serialize)]
struct Report<'a> {
    model: &'a str,
    speed_m_s: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    speed_to_m_s: Option<f64>,
    scenario: &'a str,
    duration_s: f64,
    initial_lateral_m: f64,
    /// Where the run stopped before its end (a wheel lift, a failed balance): the samples are
    /// those before it.
    #[serde(skip_serializing_if = "Option::is_none")]
    stopped: Option<Stopped>,
    summary: raildyn::analysis::simulation::WheelsetSummary,
    /// Per wheelset from the front: largest Y/Q, |ΣY|, unloading; when it flanged.
    forces: Vec<raildyn::analysis::simulation::WheelsetForceSummary>,
    /// Per body with bounce and pitch (over a vertical level): their largest values.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    vertical: Vec<raildyn::analysis::simulation::VerticalMaximum>,
    statistics: raildyn::numerics::ode::OdeStatistics,
    columns: Vec<String>,
    time_s: &'a [f64],
    states: &'a [Vec<f64>],
    /// Per sample, each wheelset's record's fields in the order of the columns.
    wheel_forces: Vec<Vec<f64>>,
}

fn csv(h: &SystemHistory) -> String {
    let mut s = String::from("time_s,distance_m,speed_m_s");
    for c in h.columns() {
        s.push(',');
        s.push_str(&c);
    }
    s.push('\n');
    for (i, state) in h.states.iter().enumerate() {
        let _ = write!(
            s,
            "{},{},{}",
            Num(h.time_s[i]),
            Num(h.distance_m[i]),
            Num(h.speed_m_s[i])
        );
        for v in state.iter().copied().chain(h.wheel_force_values(i)) {
            let _ = write!(s, ",{}", Num(v));
        }
        s.push('\n');
    }
    s
}

/// The tolerance in its range, and a Parquet output with its file.
fn check_options(args: &Args) -> anyhow::Result<()> {
    if !(args.rtol.is_finite() && args.rtol > 1e-14 && args.rtol < 0.1) {
        return Err(UsageError(format!(
            "--rtol {}: must lie in (1e-14, 0.1)",
            raildyn::invalid::number(args.rtol)
        ))
        .into());
    }
    if args.format == Format::Parquet && args.out.is_none() {
        return Err(UsageError(
            "--format parquet writes a binary file: give it with --out FILE.parquet".into(),
        )
        .into());
    }
    Ok(())
}

/// The speeds the options give.
fn speeds_given(args: &Args) -> [(&'static str, Option<f64>); 3] {
    [
        ("--speed-m-s", args.speed_m_s),
        ("--speed-from-m-s", args.speed_from_m_s),
        ("--speed-to-m-s", args.speed_to_m_s),
    ]
}

/// Runs the command.
pub fn run(given: &super::Given, args: &Args) -> anyhow::Result<()> {
    let cfg = load_config(given)?;
    super::check_speeds(&cfg, &speeds_given(args))?;
    let which = super::model_of(args.model.as_deref(), StabilityModel::FreeWheelset, &cfg)?;
    let cfg = raildyn::model::time_domain_config(cfg, which);
    // The model as resolved, for the outputs that name it.
    let args = &Args {
        model: Some(which.as_str().to_string()),
        ..args.clone()
    };
    let speed = args
        .speed_from_m_s
        .or(args.speed_m_s)
        .unwrap_or(cfg.operation.speed_m_s);
    check_options(args)?;
    let layout = scenario_layout(args, &cfg)?;
    let duration_s = duration(args, speed)?;
    let model = Model::new(cfg).map_err(|e| UsageError(e.to_string()))?;
    let run = WheelsetRun {
        speed_m_s: speed,
        speed_to_m_s: args.speed_to_m_s,
        duration_s,
        initial_lateral_m: initial_lateral_m(args),
        output_step_s: args.output_step_s,
        options: OdeOptions {
            rtol: args.rtol,
            method: raildyn::numerics::ode::Method::parse(&args.integrator).unwrap_or_default(),
            ..OdeOptions::default()
        },
    };
    let bar = progress_bar(args, duration_s);
    let progress = |t: f64| {
        bar.set_position((t * 1000.0) as u64);
        bar.set_message(format!("{t:.1} s"));
    };
    let alignment = match (&args.irregularities, &args.spectrum) {
        (Some(path), _) => Some(
            LateralAlignment::parse(&super::read_text(path)?)
                .map_err(|e| UsageError(format!("{}: {e}", path.display())))?,
        ),
        (None, Some(_)) => Some(generated_alignment(args, run.distance_at(duration_s))?),
        (None, None) => None,
    };
    let track = TrackInput {
        layout: layout.as_ref(),
        alignment: alignment.as_ref(),
    };
    let outcome = simulate_on_track_until_stopped(&model, which, &run, track, &progress);
    bar.finish_and_clear();
    let outcome = outcome.map_err(|e| {
        UsageError(
            e.to_string()
                .replace("speed_to_m_s", "--speed-to-m-s")
                .replace("speed_m_s", "--speed-m-s")
                .replace("duration_s", "--duration-s")
                .replace("output_step_s", "--output-step-s")
                .replace(
                    "initial_lateral_m",
                    if args.initial_lateral_m.is_some() {
                        "--initial-lateral-m"
                    } else {
                        "--initial-lateral-mm (in m)"
                    },
                ),
        )
    })?;
    let history = outcome.history;
    // A run that stops (a wheel lifts, the balance fails, the geometry is left) still writes
    // the samples before the stop, then fails with the reason (docs/model.md §13.4).
    let stop = outcome.stopped.map(|e| Stopped {
        time_s: history.time_s.last().copied(),
        reason: e.to_string(),
    });
    match (&stop, history.time_s.is_empty()) {
        (Some(stop), true) => Err(anyhow::anyhow!("the integration stopped: {}", stop.reason)),
        (Some(stop), false) => {
            write_history(args, speed, duration_s, &run, &history, Some(stop))?;
            let place = match &args.out {
                Some(p) => format!(" to {}", p.display()),
                None => String::new(),
            };
            Err(anyhow::anyhow!(
                "the integration stopped: {} (the samples up to t = {:.4} s are written{place})",
                stop.reason,
                stop.time_s.unwrap_or(0.0)
            ))
        }
        (None, _) => write_history(args, speed, duration_s, &run, &history, None),
    }
}

/// Writes `history` in `--format` to `--out` (or stdout), with where it stopped.
fn write_history(
    args: &Args,
    speed: f64,
    duration_s: f64,
    run: &WheelsetRun,
    history: &SystemHistory,
    stop: Option<&Stopped>,
) -> anyhow::Result<()> {
    let summary = history.summary();
    match args.format {
        // A binary file (--out checked above).
        Format::Parquet => {
            let bytes = super::simulate_parquet::parquet(history)?;
            emit_bytes(&bytes, args.out.as_deref())
        }
        Format::Csv => emit(&csv(history), args.out.as_deref()),
        Format::Json => emit(
            &(serde_json::to_string_pretty(&Report {
                model: args.model.as_deref().unwrap_or_default(),
                speed_m_s: speed,
                speed_to_m_s: args.speed_to_m_s,
                scenario: &args.scenario,
                duration_s,
                initial_lateral_m: run.initial_lateral_m,
                stopped: stop.cloned(),
                summary,
                forces: history.force_summaries(),
                vertical: history.vertical_maxima(),
                statistics: history.statistics,
                columns: history.columns(),
                time_s: &history.time_s,
                states: &history.states,
                wheel_forces: history.wheel_force_rows(),
            })? + "\n"),
            args.out.as_deref(),
        ),
        Format::Table => emit(
            &table(args, speed, duration_s, history, stop),
            args.out.as_deref(),
        ),
    }
}

/// Where and why a run stopped before its end (the JSON's `stopped`).
#[derive(Debug, Clone, Serialize)]
struct Stopped {
    /// The last sample's time, s.
    time_s: Option<f64>,
    /// The integrator's message.
    reason: String,
}

/// The layout of `--scenario` (`None`: straight track).
fn scenario_layout(
    args: &Args,
    cfg: &raildyn::config::Config,
) -> anyhow::Result<Option<TrackLayout>> {
    Ok(match args.scenario.as_str() {
        "curve" => Some(
            TrackLayout::curve_entry(
                args.tangent_m,
                args.transition_m,
                cfg.track.curve_radius_m,
                cfg.track.cant_m,
            )
            .map_err(|e| {
                UsageError(
                    e.to_string()
                        .replace("tangent_m", "--tangent-m")
                        .replace("transition_m", "--transition-m")
                        .replace("radius_m", "track.curve_radius_m")
                        .replace("cant_m", "track.cant_m"),
                )
            })?,
        ),
        "file" if args.irregularities.is_none() => {
            return Err(
                UsageError("--scenario file needs --irregularities FILE".to_string()).into(),
            );
        }
        _ => None,
    })
}

/// The alignment of --spectrum over `distance_m` (m) run by the leading axle.
fn generated_alignment(args: &Args, distance_m: f64) -> anyhow::Result<LateralAlignment> {
    use raildyn::track::spectrum::{ORE_B176_HIGH_ALIGNMENT, Realisation};
    let mut r = Realisation::new(distance_m + 1.0, args.seed);
    r.wavelengths_m = (args.wavelength_min_m, args.wavelength_max_m);
    r.step_m = r.step_m.min(args.wavelength_min_m / 4.0);
    r.alignment(&ORE_B176_HIGH_ALIGNMENT).map_err(|e| {
        UsageError(
            e.to_string()
                .replace("wavelengths_m", "--wavelength-min-m:--wavelength-max-m")
                .replace("step_m", "--wavelength-min-m / 4 (the sampling step)")
                .replace("length_m", "the distance run"),
        )
        .into()
    })
}

/// The run's duration, s: --duration-s, or --distance-m at the speed or over the ramp.
/// y(0), m: `--initial-lateral-m`, or `--initial-lateral-mm` in metres.
fn initial_lateral_m(args: &Args) -> f64 {
    args.initial_lateral_m
        .unwrap_or(args.initial_lateral_mm * 1e-3)
}

fn duration(args: &Args, speed: f64) -> anyhow::Result<f64> {
    let duration_s = match (args.duration_s, args.distance_m) {
        (Some(t), _) => t,
        // D = (V0 + V1)·T/2 on a ramp, V·T at constant speed.
        (None, Some(d)) => 2.0 * d / (speed + args.speed_to_m_s.unwrap_or(speed)),
        (None, None) => 5.0,
    };
    if !(duration_s.is_finite() && duration_s > 0.0) {
        return Err(UsageError(format!(
            "--distance-m / --duration-s: the duration {duration_s} s must be positive"
        ))
        .into());
    }
    Ok(duration_s)
}

/// A bar on stderr (a terminal only, not with --quiet), in simulated seconds, redrawn every
/// 250 ms: visible within a second of wall time on a long run.
fn progress_bar(args: &Args, duration_s: f64) -> indicatif::ProgressBar {
    if args.quiet || !std::io::stderr().is_terminal() {
        indicatif::ProgressBar::hidden()
    } else {
        let b = indicatif::ProgressBar::new((duration_s * 1000.0).ceil() as u64);
        b.set_style(
            indicatif::ProgressStyle::with_template("{bar:40} {msg} of simulated time, eta {eta}")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        b.enable_steady_tick(std::time::Duration::from_millis(250));
        b
    }
}

/// The summary as text.
fn table(
    args: &Args,
    speed: f64,
    duration_s: f64,
    history: &SystemHistory,
    stopped: Option<&Stopped>,
) -> String {
    let summary = history.summary();
    let st = history.statistics;
    let motion = match summary.motion {
        "steady" => "holds its amplitude (a limit cycle, or a neutral motion)",
        // Too few cycles before a stop say nothing of the motion.
        "aperiodic" if stopped.is_some() => "stopped before its oscillation could be judged",
        "aperiodic" => "does not oscillate",
        m => m,
    };
    let at = match args.speed_to_m_s {
        Some(to) => format!("V from {speed} to {to} m/s"),
        None => format!("V = {speed} m/s"),
    };
    let mut s = format!(
        "{} at {at} for {} s from y(0) = {} mm (the leading wheelset): the motion {motion}\n",
        args.model.as_deref().unwrap_or_default(),
        duration_s,
        initial_lateral_m(args) * 1e3
    );
    if let Some(stop) = stopped {
        let _ = writeln!(
            s,
            "the run stopped after t = {:.4} s ({}): what follows is of the samples before it",
            stop.time_s.unwrap_or(0.0),
            stop.reason
        );
    }
    let _ = writeln!(
        s,
        "max |y| = {:.4} mm; RMS y over the second half {:.4} mm",
        summary.max_abs_lateral_m * 1e3,
        summary.rms_lateral_second_half_m * 1e3
    );
    s.push_str(&envelope_lines(&summary, speed));
    if let (Some(state), Some(forces)) = (history.states.last(), history.wheel_forces.last()) {
        let (iy, ia) = history.wheelsets[0];
        let _ = writeln!(
            s,
            "at the end ({:.1} m): leading wheelset y = {:.4} mm, yaw = {:.4} mrad; its Y/Q left {:.3}, right {:.3}, ΣY {:.2} kN",
            history.distance_m.last().copied().unwrap_or(0.0),
            unsigned_zero(state[iy] * 1e3, 4),
            unsigned_zero(state[ia] * 1e3, 4),
            forces[0].left_y_over_q,
            forces[0].right_y_over_q,
            unsigned_zero(forces[0].sum_y_n * 1e-3, 2)
        );
    }
    s.push_str(&bounce_line(history));
    for (n, f) in history.force_summaries().iter().enumerate() {
        let flange = match f.flange_contact_from_s {
            Some(t) => format!(
                "flange contact from {t:.2} s ({:.1} % of the samples)",
                100.0 * f.flange_contact_share
            ),
            None => "no flange contact".into(),
        };
        let _ = writeln!(
            s,
            "wheelset {}: max Y/Q {:.3}, max |ΣY| {:.2} kN, max unloading ΔQ/Q {:.3}; {flange}",
            n + 1,
            f.max_y_over_q,
            f.max_abs_sum_y_n * 1e-3,
            f.max_unloading
        );
    }
    let solver = match st.bdf_from_s {
        _ if args.integrator == "bdf" => "BDF (diffsol)".to_string(),
        Some(t) => format!(
            "Dormand–Prince 5(4), from t = {t:.3e} s BDF (diffsol): the run turned stiff (steps held below 0.1 ms)"
        ),
        None => "Dormand–Prince 5(4)".to_string(),
    };
    let _ = if stopped.is_some() {
        writeln!(
            s,
            "solver: {solver}, rtol {}: stopped before the end (its statistics are not kept)",
            args.rtol
        )
    } else {
        writeln!(
            s,
            "solver: {solver}, rtol {}: {} steps, {} rejected, {} evaluations",
            args.rtol, st.steps, st.rejected, st.evaluations
        )
    };
    s
}
