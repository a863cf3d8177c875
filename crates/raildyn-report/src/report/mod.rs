//! The paper's whole study (`raildyn::study::paper::report::paper_study`) rendered as a
//! self-contained HTML page, Markdown, SVG and PNG figures and CSV data, with the summary that
//! `raildyn report` prints.

mod html;
mod markdown;

use crate::UsageError;
use crate::output::Num;
use crate::plot::{png, svg};
use raildyn::study::figure::{Figure, grouped};
use raildyn::study::paper::report::{PaperStudy, StudyError, paper_study};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The paper's loaded wheelset, kg (Table 1's W): labels say when the study ran at another load.
const PAPER_LOAD_KG: f64 = 17_000.0;

fn write_file(dir: &Path, name: &str, text: &str) -> anyhow::Result<()> {
    crate::output::emit(text, Some(&dir.join(name)))
}

/// A figure's data as CSV: one row per point, the series' label first.
fn long_csv(f: &Figure) -> String {
    let mut s = format!("series,{}\n", f.columns);
    for ser in &f.series {
        for (x, y) in &ser.points {
            let _ = writeln!(s, "{},{},{}", ser.label, Num(*x), Num(*y));
        }
    }
    s
}

/// The SVG element without an XML declaration, for inlining in HTML.
fn strip_xml_header(svg: &str) -> &str {
    svg.find("<svg").map_or(svg, |i| &svg[i..])
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The header of Table 1's raildyn column at the study's load.
fn raildyn_column(study: &PaperStudy) -> String {
    let w = study.config.wheelset.load_kg;
    if w == PAPER_LOAD_KG {
        "raildyn".into()
    } else {
        format!("raildyn (W = {} kg)", grouped(w))
    }
}

/// `W = …, β = …, γe = …` of the configuration the study ran on.
fn free_wheelset_label(study: &PaperStudy) -> String {
    let c = &study.config;
    let beta = c.track.rail_inclination_rad.rad();
    let beta = if beta == 0.0 {
        "0".to_string()
    } else {
        format!("{beta:.5} rad")
    };
    let gamma = match c.contact.equivalent_conicity {
        Some(g) if c.contact.model != raildyn::config::ContactModel::Profiles => format!("{g}"),
        _ => format!("{:.4}", study.equivalent_conicity),
    };
    format!(
        "W = {} kg, β = {beta}, γe = {gamma}",
        grouped(c.wheelset.load_kg)
    )
}

fn critical(study: &PaperStudy) -> String {
    study
        .free_wheelset
        .critical_speed_m_s
        .map_or("none".into(), |v| format!("{v:.2} m/s"))
}

/// Writes every figure as SVG, PNG and CSV; returns the SVGs for inlining.
fn write_figures(dir: &Path, figures: &[Figure]) -> anyhow::Result<Vec<String>> {
    let mut svgs = Vec::with_capacity(figures.len());
    for f in figures {
        let text = svg(f).map_err(|e| anyhow::anyhow!("figure {}: {e}", f.id))?;
        write_file(dir, &format!("{}.svg", f.id), &text)?;
        write_file(dir, &format!("{}.csv", f.id), &long_csv(f))?;
        let name = format!("{}.png", f.id);
        let pending = crate::cleanup::Pending::new(
            &dir.join(format!(".{name}.{}.tmp.png", std::process::id())),
        );
        let tmp = pending.path();
        png(f, tmp)
            .and_then(|()| std::fs::rename(tmp, dir.join(&name)).map_err(|e| e.to_string()))
            .map_err(|e| crate::output::write_failure(&dir.join(&name), &e))?;
        svgs.push(text);
    }
    Ok(svgs)
}

/// contact.csv and table1.csv.
fn write_tables(dir: &Path, study: &PaperStudy) -> anyhow::Result<()> {
    let mut rows = String::from(
        "beta_deg,beta_rad,effective_contact_angle_rad,wheel_transverse_radius_m,roll_coefficient,equivalent_conicity,tread_shape,note,used_by\n",
    );
    for r in &study.contact {
        let k = &r.constants;
        let _ = writeln!(
            rows,
            "{},{},{},{},{},{},{},{},{}",
            r.beta_deg,
            r.beta_rad,
            k.effective_contact_angle_rad,
            k.wheel_transverse_radius_m,
            k.roll_coefficient,
            k.equivalent_conicity,
            r.tread,
            r.note,
            r.used_by
        );
    }
    write_file(dir, "contact.csv", &rows)?;
    let mut t1 = String::from(
        "equivalent_conicity,beta_rad,paper_vc_loaded_m_s,paper_vc_unloaded_m_s,raildyn_loaded,raildyn_unloaded\n",
    );
    for t in &study.table1 {
        let _ = writeln!(
            t1,
            "{},{},{},{},{},{}",
            t.equivalent_conicity,
            t.beta_rad,
            t.paper_vc_m_s.0,
            t.paper_vc_m_s.1,
            t.loaded,
            t.unloaded
        );
    }
    write_file(dir, "table1.csv", &t1)
}

fn study_error(e: StudyError) -> anyhow::Error {
    match e {
        StudyError::Profiles(_) | StudyError::Hunting(_) => anyhow::Error::new(e),
        other => UsageError(other.to_string()).into(),
    }
}

/// What [`write_report`] wrote.
#[derive(Debug, Clone)]
pub struct WrittenReport {
    /// The page, `DIR/index.html`.
    pub index_html: PathBuf,
    /// The summary `raildyn report` prints: the verdicts, the free wheelset's critical speed,
    /// where the files are, the stamp.
    pub summary: String,
}

/// Computes the paper's study on `cfg` and writes it to `dir` (created if missing; every file
/// replaced atomically): index.html, report.md, each figure as SVG, PNG and CSV, contact.csv
/// and table1.csv.
pub fn write_report(cfg: &raildyn::config::Config, dir: &Path) -> anyhow::Result<WrittenReport> {
    let start = Instant::now();
    std::fs::create_dir_all(dir)
        .map_err(|e| anyhow::anyhow!("{}: cannot create: {e}", dir.display()))?;
    let study = paper_study(cfg).map_err(study_error)?;
    // Every file into a staging folder first, then renamed into place (index.html last): a
    // report that fails on the way (a full disk) or is interrupted leaves the one before as it
    // was, not new figures beside an old page.
    let staging = crate::cleanup::Pending::new(
        &dir.join(format!(".raildyn-report.{}.tmp", std::process::id())),
    );
    let stage = staging.path();
    std::fs::create_dir(stage).map_err(|e| crate::output::write_failure(stage, &e))?;
    let svgs = write_figures(stage, &study.figures)?;
    write_tables(stage, &study)?;
    let params = toml::to_string(cfg)?;
    let elapsed = start.elapsed().as_secs_f64();
    let stamp = crate::stamp::line(&params);
    write_file(stage, "report.md", &markdown::page(&study, &stamp))?;
    write_file(
        stage,
        "index.html",
        &html::page(&study, &svgs, &params, &stamp),
    )?;
    move_into_place(stage, dir)?;

    let mut out = String::new();
    let _ = writeln!(
        out,
        "raildyn report: the paper's study on {} ({} figures, Table 1)",
        if study.on_defaults {
            "its defaults"
        } else {
            "the given configuration"
        },
        study.figures.len()
    );
    for v in &study.verdicts {
        let _ = writeln!(out, "  Fig. {:<7} {:<26} {}", v.figure, v.verdict, v.claim);
    }
    let _ = writeln!(
        out,
        "  free wheelset ({}): Vc = {}",
        free_wheelset_label(&study),
        critical(&study)
    );
    let _ = writeln!(
        out,
        "written to {}/index.html (and report.md, *.svg, *.png, *.csv) in {:.2} s",
        dir.display(),
        elapsed
    );
    let _ = writeln!(out, "  {stamp}");
    Ok(WrittenReport {
        index_html: dir.join("index.html"),
        summary: out,
    })
}

/// Renames every file of `stage` into `dir` (replacing what is there), `index.html` last.
fn move_into_place(stage: &Path, dir: &Path) -> anyhow::Result<()> {
    let mut names: Vec<std::ffi::OsString> = std::fs::read_dir(stage)
        .map_err(|e| crate::output::write_failure(stage, &e))?
        .filter_map(|e| e.ok().map(|e| e.file_name()))
        .collect();
    names.sort_by_key(|n| (n == "index.html", n.clone()));
    for n in names {
        std::fs::rename(stage.join(&n), dir.join(&n))
            .map_err(|e| crate::output::write_failure(&dir.join(&n), &e))?;
    }
    Ok(())
}

/// The cells of a profile-section row.
fn profile_cells(r: &raildyn::study::paper::profiles::ProfileRow) -> [String; 5] {
    [
        r.inclination.to_string(),
        r.conicity_3mm.map_or("–".into(), |g| format!("{g:.4}")),
        r.flange_from_m
            .map_or("beyond 8 mm".into(), |f| format!("{:.1} mm", f * 1e3)),
        format!("{:.4}", r.harmonic_conicity),
        r.bogie_critical_speed_m_s
            .map_or("above 300 m/s".into(), |v| format!("{v:.1} m/s")),
    ]
}

/// The curving-on-profiles paragraph: the law, and per inclination where the leading wheelset
/// runs in flange contact and its outer wheel's largest Y/Q and axle's ΣY against the limits.
fn profile_curving_text(study: &PaperStudy) -> String {
    let c = &study.profile_curving;
    let rows: Vec<String> = c
        .rows
        .iter()
        .map(|r| {
            format!(
                "at {} the leading wheelset runs in flange contact {}, its outer wheel's Y/Q reaches {:.2} (at {:.0} m) and its ΣY {:.1} kN (at {:.0} m)",
                r.inclination,
                r.flange_below_m
                    .map_or("nowhere in 100–3,000 m".to_string(), |f| format!("up to Rc = {f:.0} m")),
                r.max_y_over_q.0,
                r.max_y_over_q.1,
                r.max_sum_y_n.0 * 1e-3,
                r.max_sum_y_n.1,
            )
        })
        .collect();
    format!(
        "The paper's bogie on S1002/60E1 with the elastic multi-point contact (contact.normal = \"auto\"), at the configuration's speed and cant, Rc from 100 to 3,000 m, creep law {}{}: {}. Limits drawn: Nadal's {:.3} for a 70° flank at μ = {}, Prud'homme's {:.1} kN. Validated against CONTACT on the Manchester benchmark case A-2.2 (docs/VALIDATION.md).",
        c.law,
        c.law_note
            .as_ref()
            .map_or(String::new(), |n| format!(" ({n})")),
        rows.join("; "),
        c.nadal_limit,
        study.config.creep.friction_coefficient,
        c.prudhomme_limit_n * 1e-3,
    )
}

/// The nonlinear-hunting paragraph, or why there is none.
fn hunting_text(study: &PaperStudy) -> String {
    let Some(h) = &study.hunting else {
        return "The bogie has no linear critical speed in 1–300 m/s on this configuration: no hunting to look for.".into();
    };
    let decaying = h.runs.iter().filter(|p| p.decays).count();
    format!(
        "The paper's bogie on this configuration's geometry and creep law, by its nonlinear equations of motion (raildyn simulate, docs/model.md §13): from a 5 mm disturbance of the leading wheelset, {} runs of 8 s at 0.8–1.2 × the linear critical speed {:.2} m/s{}; {decaying} decay. {} Figure hunting_bifurcation draws the limit cycle's amplitude (the largest |y| of each run's last quarter) with the linear Vc marked; hunting_history the motion at {:.2} m/s from 0.5 mm, growing to {:.2} mm{}. raildyn critical-speed gives the ramp and initial-disturbance methods.",
        h.runs.len(),
        h.linear_critical_speed_m_s,
        match h.elastic_linear_critical_speed_m_s {
            Some(v) => format!(
                " (the contact geometry's linearisation; the runs are in elastic contact, whose own linearisation, contact.linearisation = \"elastic\", puts it at {v:.2} m/s, drawn too)"
            ),
            None => String::new(),
        },
        match h.nonlinear_critical_speed_m_s {
            Some(v) => format!(
                "From {v:.2} m/s on no run decays (the nonlinear critical speed to the diagram's resolution of 0.05 × Vc)."
            ),
            None => "Every run decays.".into(),
        },
        h.history_speed_m_s,
        h.history_max_abs_lateral_m * 1e3,
        match h.history_left_geometry_at_s {
            Some(t) => format!(
                " until it left the contact geometry at {t:.2} s (a wheel climbed its flange or lifted: the run stops there)"
            ),
            None => String::new(),
        }
    )
}

/// The curve-entry paragraph.
fn curve_entry_text(study: &PaperStudy) -> String {
    use raildyn::study::paper::curve_entry_section::{
        DISTANCE_M, RADIUS_M, TANGENT_M, TRANSITION_M,
    };
    let c = &study.curve_entry;
    let steady = match (c.steady_lateral_m, c.steady_y_over_q, c.steady_sum_y_n) {
        (Some(y), Some(q), Some(f)) => format!(
            "Steady curving (raildyn curve) puts them at {:.3} and {:.3} mm, with Y/Q {q:.3} and ΣY {:.2} kN on the leading axle: the dashed targets.",
            y[0] * 1e3,
            y[1] * 1e3,
            f * 1e-3
        ),
        _ => "Steady curving found no equilibrium for this curve: no target is drawn.".into(),
    };
    format!(
        "The paper's bogie by its nonlinear equations of motion (raildyn simulate --model bogie --scenario curve, docs/model.md §13.3) at {} m/s from straight track: {TANGENT_M:.0} m of tangent, a {TRANSITION_M:.0} m clothoid with the cant ramp ({:.0} mm), then the {RADIUS_M:.0} m curve, {DISTANCE_M:.0} m in all, with {} creep{}. The wheelsets end at {:.3} mm (leading) and {:.3} mm (trailing). {steady} Over the run the leading outer wheel's Y/Q reaches {:.3} and the largest ΣY {:.2} kN against Prud'homme's {:.1} kN. Figures curve_entry_lateral, curve_entry_y_over_q and curve_entry_sum_y draw them against time. With the body laterally free of the bogie, as steady curving takes it, the run settles on steady curving to within 0.4 % (tests/curve_entry.rs); with the secondary lateral spring to the body on the chord the wheelsets' y still agree within 0.05 mm, their yaws by a few per cent.",
        c.speed_m_s,
        c.cant_m * 1e3,
        c.creep_law,
        c.law_note
            .as_deref()
            .map_or(String::new(), |n| format!(" ({n})")),
        c.final_lateral_m[0] * 1e3,
        c.final_lateral_m[1] * 1e3,
        c.max_y_over_q,
        c.max_sum_y_n * 1e-3,
        c.prudhomme_limit_n * 1e-3,
    )
}

/// The 1:40 contact jumps, as a list.
fn jumps(study: &PaperStudy) -> String {
    study
        .profiles
        .jumps
        .iter()
        .map(|j| {
            format!(
                "y {:.3} mm ({:.1} → {:.1} mm)",
                j.y_m * 1e3,
                j.position_from_m * 1e3,
                j.position_to_m * 1e3
            )
        })
        .collect::<Vec<_>>()
        .join("; ")
}
