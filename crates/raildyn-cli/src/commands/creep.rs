//! `raildyn creep`: Hertz ellipse, Kalker's coefficients and creep forces at one contact.

use super::load_config;
use crate::UsageError;
use crate::output::{Format, Num, Table, emit};
use raildyn::config::{Config, CreepLawName};
use raildyn::creep::{CreepError, CreepForces, CreepInput, CreepLaw};
use raildyn::creep::{GridLayout, TractionBound};
use raildyn::model;
use raildyn::track::GRAVITY_M_S2;
use serde::Serialize;
use std::path::PathBuf;

/// Options of `raildyn creep`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Half sum A of the relative curvatures in the rolling direction, 1/m (default: the
    /// configured contact geometry, left wheel, centred wheelset).
    #[arg(long, value_name = "1/M", allow_negative_numbers = true)]
    a_per_m: Option<f64>,
    /// Half sum B of the relative curvatures across, 1/m (default as for --a-per-m).
    #[arg(long, value_name = "1/M", allow_negative_numbers = true)]
    b_per_m: Option<f64>,
    /// Normal load N on the contact, N (default: wheelset.load_kg·g/2 over cos δ'0).
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    normal_load_n: Option<f64>,
    /// Creepages "ξ,η,φ": longitudinal and lateral (dimensionless), spin in 1/m.
    #[arg(
        long,
        value_name = "XI,ETA,PHI",
        default_value = "0,0,0",
        allow_hyphen_values = true
    )]
    creepage: String,
    /// A creep curve instead of one point: "xi|eta|phi=START:STOP:COUNT" sweeps that component
    /// (the others as in --creepage).
    #[arg(long, value_name = "C=START:STOP:N", allow_hyphen_values = true)]
    sweep: Option<String>,
    /// Creep-force law (default: creep.law of the config).
    #[arg(long, value_parser = ["linear", "shen-hedrick-elkins", "polach", "fastsim"])]
    law: Option<String>,
    /// FASTSIM grid "NXxNY": cells along the rolling direction × across (default from config).
    #[arg(long, value_name = "NXxNY")]
    grid: Option<String>,
    /// FASTSIM traction bound (default from config).
    #[arg(long, value_parser = ["parabolic", "elliptic"])]
    bound: Option<String>,
    /// FASTSIM grid layout: strips (Kalker's, converges to the continuum) or contact (CONTACT's
    /// rectangular grid over 1.1 × the ellipse, reproduces its FASTSIM runs).
    #[arg(long, value_parser = ["strips", "contact"])]
    grid_layout: Option<String>,
    /// Rolling speed, m/s (Polach's slip velocity V·s for falling friction).
    #[arg(
        long,
        default_value_t = 30.0,
        value_name = "M/S",
        allow_negative_numbers = true
    )]
    speed_m_s: f64,
    /// Output format: table, json or csv (SI units).
    #[arg(long, value_enum, default_value_t = Format::Table)]
    format: Format,
    /// Write to this file (atomically) instead of standard output.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

#[derive(Serialize)]
struct Ellipse {
    a_m: f64,
    b_m: f64,
    max_pressure_pa: f64,
    approach_m: f64,
}

#[derive(Serialize)]
struct Coefficients {
    c11: Option<f64>,
    c22: Option<f64>,
    c23: Option<f64>,
    c33: Option<f64>,
    /// C33 outside Kalker's table, extended from its edge.
    c33_extrapolated: bool,
    f11_n: f64,
    f22_n: f64,
    f23_n_m: f64,
    f33_n_m2: f64,
}

#[derive(Serialize)]
struct Point {
    xi: f64,
    eta: f64,
    phi_per_m: f64,
    fx_n: f64,
    fy_n: f64,
    mz_n_m: f64,
}

#[derive(Serialize)]
struct Report {
    law: &'static str,
    normal_load_n: f64,
    friction_coefficient: f64,
    ellipse: Ellipse,
    coefficients: Coefficients,
    #[serde(skip_serializing_if = "Option::is_none")]
    forces: Option<CreepForces>,
    #[serde(skip_serializing_if = "Option::is_none")]
    curve: Option<Vec<Point>>,
}

fn usage(e: CreepError) -> anyhow::Error {
    UsageError(e.to_string()).into()
}

fn parse_triple(text: &str) -> anyhow::Result<[f64; 3]> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let bad = || UsageError(format!("--creepage {text}: expected three numbers ξ,η,φ"));
    if parts.len() != 3 {
        return Err(bad().into());
    }
    let mut out = [0.0; 3];
    for (o, p) in out.iter_mut().zip(&parts) {
        *o = p.parse::<f64>().map_err(|_| bad())?;
        if !o.is_finite() {
            return Err(bad().into());
        }
    }
    Ok(out)
}

/// `(component index, values)` of `--sweep c=start:stop:n`.
fn parse_sweep(text: &str) -> anyhow::Result<(usize, Vec<f64>)> {
    let bad = |why: &str| UsageError(format!("--sweep {text}: {why}"));
    let (name, range) = text
        .split_once('=')
        .ok_or_else(|| bad("expected xi|eta|phi=START:STOP:COUNT"))?;
    let index = match name.trim() {
        "xi" => 0,
        "eta" => 1,
        "phi" => 2,
        _ => return Err(bad("the component must be xi, eta or phi").into()),
    };
    let p: Vec<&str> = range.split(':').collect();
    let [start, stop, count] = p.as_slice() else {
        return Err(bad("expected START:STOP:COUNT").into());
    };
    let start: f64 = start
        .trim()
        .parse()
        .map_err(|_| bad("START is not a number"))?;
    let stop: f64 = stop
        .trim()
        .parse()
        .map_err(|_| bad("STOP is not a number"))?;
    let count: usize = count
        .trim()
        .parse()
        .map_err(|_| bad("COUNT is not a whole number"))?;
    if !(start.is_finite() && stop.is_finite() && (2..=1_000_000).contains(&count)) {
        return Err(bad("START and STOP must be finite and COUNT between 2 and 1 000 000").into());
    }
    let values = (0..count)
        .map(|i| start + (stop - start) * i as f64 / (count - 1) as f64)
        .collect();
    Ok((index, values))
}

/// The config with the command-line choices of law and FASTSIM grid applied.
fn with_law_options(mut cfg: Config, args: &Args) -> anyhow::Result<Config> {
    if let Some(law) = &args.law {
        cfg.creep.law = Some(match law.as_str() {
            "shen-hedrick-elkins" => CreepLawName::ShenHedrickElkins,
            "polach" => CreepLawName::Polach,
            "fastsim" => CreepLawName::Fastsim,
            _ => CreepLawName::Linear,
        });
    }
    if let Some(grid) = &args.grid {
        let bad = || UsageError(format!("--grid {grid}: expected NXxNY, e.g. 48x44"));
        let (nx, ny) = grid.split_once(['x', 'X']).ok_or_else(bad)?;
        cfg.creep.fastsim_cells_x = nx.trim().parse().map_err(|_| bad())?;
        cfg.creep.fastsim_cells_y = ny.trim().parse().map_err(|_| bad())?;
    }
    if let Some(b) = &args.bound {
        cfg.creep.fastsim_bound = if b == "elliptic" {
            TractionBound::Elliptic
        } else {
            TractionBound::Parabolic
        };
    }
    if let Some(l) = &args.grid_layout {
        cfg.creep.fastsim_grid_layout = if l == "contact" {
            GridLayout::Contact
        } else {
            GridLayout::Strips
        };
    }
    Ok(cfg)
}

/// A, B and N: given, or from the configured centred contact.
fn contact_inputs(cfg: &Config, args: &Args) -> anyhow::Result<(f64, f64, f64)> {
    let (a, b) = match (args.a_per_m, args.b_per_m) {
        (Some(a), Some(b)) => (a, b),
        (None, None) => {
            let geometry = model::contact_geometry(cfg).map_err(|e| UsageError(e.to_string()))?;
            let c = geometry
                .evaluate(0.0, 0.0)
                .map_err(|e| UsageError(e.to_string()))?;
            let k = c.left.curvatures.ok_or_else(|| {
                UsageError(format!(
                    "contact model {} has no contact curvature: give --a-per-m and --b-per-m",
                    geometry.name()
                ))
            })?;
            (k.a_per_m(), k.b_per_m())
        }
        _ => {
            return Err(UsageError("give both --a-per-m and --b-per-m, or neither".into()).into());
        }
    };
    let n = match args.normal_load_n {
        Some(n) => n,
        None => {
            let w = cfg.wheelset.load_kg;
            if w <= 0.0 {
                return Err(
                    UsageError("wheelset.load_kg is 0: give --normal-load-n".to_string()).into(),
                );
            }
            w * GRAVITY_M_S2 / 2.0 / cfg.effective_contact_angle_rad().cos()
        }
    };
    Ok((a, b, n))
}

/// Runs the command.
pub fn run(given: &super::Given, args: &Args) -> anyhow::Result<()> {
    let cfg = load_config(given)?;
    super::check_speeds(&cfg, &[("--speed-m-s", Some(args.speed_m_s))])?;
    let cfg = with_law_options(cfg, args)?;
    let law = model::creep_law(&cfg).map_err(|e| {
        UsageError(match e {
            CreepError::Invalid(i) if i.name == "grid_nx" || i.name == "grid_ny" => {
                format!("--grid: {} cells: {}", i.value, i.rule)
            }
            other => other.to_string(),
        })
    })?;
    let base = parse_triple(&args.creepage)?;
    let sweep = args.sweep.as_deref().map(parse_sweep).transpose()?;
    let (a, b, n) = contact_inputs(&cfg, args)?;
    let cm = model::contact_mechanics(&cfg, a, b, n).map_err(usage)?;
    let input = |c: [f64; 3]| CreepInput {
        xi: c[0],
        eta: c[1],
        phi_per_m: c[2],
        normal_load_n: n,
        a_m: cm.ellipse.a_m,
        b_m: cm.ellipse.b_m,
        friction: cfg.creep.friction_coefficient,
        coefficients: cm.coefficients,
        speed_m_s: args.speed_m_s,
    };
    let checked = |c: [f64; 3], what: &str| {
        input(c).check().map_err(|e| match e {
            CreepError::Invalid(i) => {
                UsageError(format!("{what}: {} = {}: {}", i.name, i.value, i.rule))
            }
            other => UsageError(format!("{what}: {other}")),
        })
    };
    checked(base, &format!("--creepage {}", args.creepage))?;
    if let Some((k, values)) = &sweep {
        for &v in values {
            let mut c = base;
            c[*k] = v;
            checked(c, "--sweep")?;
        }
    }
    let (forces, curve) = match &sweep {
        None => (Some(law.forces(&input(base))), None),
        Some((k, values)) => {
            let pts = values
                .iter()
                .map(|&v| {
                    let mut c = base;
                    c[*k] = v;
                    let f = law.forces(&input(c));
                    Point {
                        xi: c[0],
                        eta: c[1],
                        phi_per_m: c[2],
                        fx_n: f.fx_n,
                        fy_n: f.fy_n,
                        mz_n_m: f.mz_n_m,
                    }
                })
                .collect();
            (None, Some(pts))
        }
    };
    let report = Report {
        law: law.name(),
        normal_load_n: n,
        friction_coefficient: cfg.creep.friction_coefficient,
        ellipse: Ellipse {
            a_m: cm.ellipse.a_m,
            b_m: cm.ellipse.b_m,
            max_pressure_pa: cm.ellipse.max_pressure_pa,
            approach_m: cm.ellipse.approach_m,
        },
        coefficients: coefficients(&cm),
        forces,
        curve,
    };
    let text = match args.format {
        Format::Json => serde_json::to_string_pretty(&report)? + "\n",
        Format::Csv => csv(&report, base),
        Format::Table => table(&report, &cfg, law.as_ref(), base),
    };
    emit(&text, args.out.as_deref())
}

fn coefficients(cm: &model::ContactMechanics) -> Coefficients {
    let k = cm.kalker;
    let c = &cm.coefficients;
    Coefficients {
        c11: k.map(|k| k.c11),
        c22: k.map(|k| k.c22),
        c23: k.map(|k| k.c23),
        c33: k.map(|k| k.c33),
        c33_extrapolated: k.is_some_and(|k| k.c33_extrapolated),
        f11_n: c.f11_n,
        f22_n: c.f22_n,
        f23_n_m: c.f23_n_m,
        f33_n_m2: c.f33_n_m2,
    }
}

fn points(r: &Report, base: [f64; 3]) -> Vec<Point> {
    match (&r.curve, &r.forces) {
        (Some(c), _) => c
            .iter()
            .map(|p| Point {
                xi: p.xi,
                eta: p.eta,
                phi_per_m: p.phi_per_m,
                fx_n: p.fx_n,
                fy_n: p.fy_n,
                mz_n_m: p.mz_n_m,
            })
            .collect(),
        (None, Some(f)) => vec![Point {
            xi: base[0],
            eta: base[1],
            phi_per_m: base[2],
            fx_n: f.fx_n,
            fy_n: f.fy_n,
            mz_n_m: f.mz_n_m,
        }],
        (None, None) => Vec::new(),
    }
}

fn csv(r: &Report, base: [f64; 3]) -> String {
    let mut s = String::from("xi,eta,phi_per_m,fx_n,fy_n,mz_n_m,tangential_over_mu_n\n");
    let limit = r.friction_coefficient * r.normal_load_n;
    for p in points(r, base) {
        s.push_str(&format!(
            "{},{},{},{},{},{},{}\n",
            Num(p.xi),
            Num(p.eta),
            Num(p.phi_per_m),
            Num(p.fx_n),
            Num(p.fy_n),
            Num(p.mz_n_m),
            Num(p.fx_n.hypot(p.fy_n) / limit)
        ));
    }
    s
}

fn table(r: &Report, cfg: &Config, law: &dyn CreepLaw, base: [f64; 3]) -> String {
    let e = &r.ellipse;
    let c = &r.coefficients;
    let mut s = format!(
        "Hertz ellipse: a = {:.4} mm (rolling), b = {:.4} mm, p0 = {:.1} MPa, approach {:.2} µm  (N = {:.1} N)\n",
        e.a_m * 1e3,
        e.b_m * 1e3,
        e.max_pressure_pa * 1e-6,
        e.approach_m * 1e6,
        r.normal_load_n
    );
    match (c.c11, c.c22, c.c23) {
        (Some(c11), Some(c22), Some(c23)) => s.push_str(&format!(
            "Kalker (a/b = {:.4}, ν = {}): C11 = {c11:.4}  C22 = {c22:.4}  C23 = {c23:.4}  C33 = {}\n",
            e.a_m / e.b_m,
            cfg.creep.poisson_ratio,
            match (c.c33, c.c33_extrapolated) {
                (Some(v), false) => format!("{v:.4}"),
                (Some(v), true) => format!("{v:.4} (beyond the table, extended from its edge)"),
                (None, _) => "—".to_string(),
            },
        )),
        _ => s.push_str("coefficients given in the config (creep.coefficients = \"given\")\n"),
    }
    s.push_str(&format!(
        "f11 = {:.4e} N  f22 = {:.4e} N  f23 = {:.4e} N·m  f33 = {:.4e} N·m²\n",
        c.f11_n, c.f22_n, c.f23_n_m, c.f33_n_m2
    ));
    let detail = if r.law == "fastsim" {
        format!(
            " ({}x{}, {:?}, {:?}, {:?})",
            cfg.creep.fastsim_cells_x,
            cfg.creep.fastsim_cells_y,
            cfg.creep.fastsim_bound,
            cfg.creep.fastsim_grid_layout,
            cfg.creep.fastsim_flexibility
        )
        .to_lowercase()
    } else {
        String::new()
    };
    s.push_str(&format!(
        "law {}{detail}, μ = {}\n\n",
        law.name(),
        r.friction_coefficient
    ));
    let limit = r.friction_coefficient * r.normal_load_n;
    let mut t = Table::new(&["ξ", "η", "φ[1/m]", "Fx[N]", "Fy[N]", "Mz[N·m]", "|F|/μN"]);
    for p in points(r, base) {
        t.row(vec![
            format!("{:.3e}", p.xi),
            format!("{:.3e}", p.eta),
            format!("{:.3e}", p.phi_per_m),
            format!("{:.1}", p.fx_n),
            format!("{:.1}", p.fy_n),
            format!("{:.3}", p.mz_n_m),
            format!("{:.4}", p.fx_n.hypot(p.fy_n) / limit),
        ]);
    }
    s.push_str(&t.render());
    s
}
