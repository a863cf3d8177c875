//! `raildyn profile show FILE|NAME`: the points of a profile with slope and curvature.

use super::read_text;
use crate::UsageError;
use crate::output::{Format, Num, Table, emit};
use crate::plot::{Chart, svg};
use raildyn::profile::{Profile, track};
use raildyn::study::figure::{Colour, Line, Series};
use std::path::PathBuf;

/// `raildyn profile …`.
#[derive(Debug, clap::Subcommand)]
pub enum Command {
    /// Print a profile's points (mm) with slope and curvature, or draw it as SVG.
    Show(ShowArgs),
}

/// Options of `raildyn profile show`.
#[derive(Debug, clap::Args)]
pub struct ShowArgs {
    /// `s1002` (wheel, UIC 519 frame: S from the tape circle toward the field side, z up),
    /// `60e1` (rail head, z up from the top), a profile that ships with raildyn (`mbench-s1002`,
    /// `mbench-uic60`, `mbench-uic60-ban`, `uic519-a`, `-b`, `-h`, `-i`, `uic519-rail-a`;
    /// crates/raildyn/data/README.md), or a file: SIMPACK `.prw`/`.prr` (z down in the
    /// file: shown negated), MiniProf `.ban` (the benchmark rail's y toward the gauge side and z
    /// down: both negated), or two columns `y z` in raildyn's frame.
    source: String,
    /// Rail inclination for `60e1`, rad or "1:N".
    #[arg(long, default_value = "1:40")]
    inclination: String,
    /// Length unit of a plain two-column file.
    #[arg(long, default_value = "mm", value_parser = ["mm", "m"])]
    units: String,
    /// Smooth the profile (measured data): the RMS deviation in µm that the cubic smoothing
    /// spline keeps from the points; curvatures are then those of the smoothed curve.
    #[arg(long, value_name = "UM")]
    smooth_um: Option<f64>,
    /// Print every n-th point.
    #[arg(long, default_value_t = 10)]
    every: usize,
    /// Write an SVG drawing of the profile to this file instead of the table.
    #[arg(long, value_name = "FILE")]
    svg: Option<PathBuf>,
    /// Output format of the table.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
}

fn load(args: &ShowArgs) -> anyhow::Result<Profile> {
    let bad = |e: &dyn std::fmt::Display| UsageError(format!("{}: {e}", args.source));
    match args.source.to_lowercase().as_str() {
        "s1002" => track::s1002_profile().map_err(|e| bad(&e).into()),
        "60e1" | "uic60" => {
            let beta = raildyn::config::Inclination::parse(&args.inclination)
                .map_err(|e| UsageError(format!("--inclination {}: {e}", args.inclination)))?
                .rad();
            track::uic60_profile(beta).map_err(|e| bad(&e).into())
        }
        name if raildyn::profile::source::BUILT_IN_FILES
            .iter()
            .any(|f| f.0 == name) =>
        {
            raildyn::profile::source::load(name, 0.0).map_err(|e| UsageError(e).into())
        }
        _ => {
            let path = PathBuf::from(&args.source);
            let text = read_text(&path)?;
            let ext = path
                .extension()
                .and_then(|e| e.to_str())
                .unwrap_or("")
                .to_lowercase();
            let scale = if args.units == "m" { 1.0 } else { 1e-3 };
            // In raildyn's frames, as the contact model takes them.
            raildyn::profile::source::parse(&text, &ext, scale)
                .map_err(|e| UsageError(raildyn::text_file::located(&path, &e)).into())
        }
    }
}

/// Runs the command.
pub fn run(cmd: &Command) -> anyhow::Result<()> {
    let Command::Show(args) = cmd;
    if args.every == 0 {
        return Err(UsageError("--every 0: must be at least 1".into()).into());
    }
    let p = load(args)?;
    let p = match args.smooth_um {
        Some(um) if !(um > 0.0 && um <= 1000.0) => {
            return Err(UsageError(format!("--smooth-um {um}: must lie in (0, 1000] µm")).into());
        }
        Some(um) => p
            .smoothed(um * 1e-6)
            .map_err(|e| UsageError(format!("--smooth-um {um}: {e}")))?,
        None => p,
    };
    if let Some(path) = &args.svg {
        let chart = Chart {
            id: "profile".into(),
            columns: "y_mm,z_mm".into(),
            title: format!("profile {}", args.source),
            x_label: "y [mm]".into(),
            y_label: "z [mm]".into(),
            log_x: false,
            series: vec![Series::new(
                args.source.clone(),
                p.points().map(|(y, z)| (y * 1e3, z * 1e3)).collect(),
                Colour::Cycle(0),
                Line::Solid,
            )],
            y_range: None,
            note: None,
        };
        let text = svg(&chart).map_err(|e| anyhow::anyhow!(e))?;
        return crate::output::emit(&text, Some(path));
    }
    let rows: Vec<(f64, f64, f64, f64)> = p
        .points()
        .step_by(args.every)
        .filter_map(|(y, _)| p.eval(y).map(|(z, d, k)| (y, z, d, k)))
        .collect();
    let text = match args.format {
        Format::Json => {
            let v: Vec<serde_json::Value> = rows
                .iter()
                .map(|r| serde_json::json!({"y_m": r.0, "z_m": r.1, "slope": r.2, "curvature_per_m": r.3}))
                .collect();
            serde_json::to_string_pretty(&serde_json::json!({"points": v}))? + "\n"
        }
        Format::Csv => {
            let mut s = String::from("y_m,z_m,slope,curvature_per_m\n");
            for r in &rows {
                s.push_str(&format!(
                    "{},{},{},{}\n",
                    Num(r.0),
                    Num(r.1),
                    Num(r.2),
                    Num(r.3)
                ));
            }
            s
        }
        Format::Table => {
            let (a, b) = p.range();
            let mut s = format!(
                "profile {}: {} points, y from {:.3} to {:.3} mm{}\n\n",
                args.source,
                p.points().count(),
                a * 1e3,
                b * 1e3,
                args.smooth_um
                    .map_or(String::new(), |um| format!(", smoothed to {um} µm RMS"))
            );
            let mut t = Table::new(&["y[mm]", "z[mm]", "dz/dy", "curvature[1/m]"]);
            for r in &rows {
                t.row(vec![
                    format!("{:.3}", r.0 * 1e3),
                    format!("{:.4}", r.1 * 1e3),
                    format!("{:.4}", r.2),
                    format!("{:.3}", r.3),
                ]);
            }
            s.push_str(&t.render());
            s
        }
    };
    emit(&text, None)
}
