//! The paper's whole study as data — the main job behind `raildyn report`: the contact geometry
//! per rail inclination, the data of Figures 5–11 and Table 1, the free wheelset's root locus, the
//! measured-profile section, and each of the paper's claims checked. A renderer (the CLI's HTML,
//! Markdown, SVG/PNG and CSV, or a notebook) only lays it out; every label that names a
//! parameter (W, β, γe) is taken from the configuration the study ran on.

use crate::analysis::stability::{CriticalSpeed, StabilityError};
use crate::config::{Config, ConfigError, Param};
use crate::contact::{ContactError, TreadShape, TwoArcConstants};
use crate::model::{self, Model, ModelError};
use crate::study::figure::{Figure, grouped};
use crate::study::paper::curving::{PAPER_BETAS_DEG, paper_figures};
use crate::study::paper::figures::{curving_figures, figure, locus_figures, vc_series};
use crate::study::paper::profile_curving::{ProfileCurving, profile_curving};
use crate::study::paper::profiles::{ProfileSection, profile_section};
use crate::study::paper::stability::{
    PAPER_CONICITIES, StabilityPoint, TABLE1_BETA_RAD, TABLE1_VC_M_S, critical_speed_vs_inclination,
};
use crate::study::paper::verdicts::verdicts;
use crate::vehicle::StabilityModel;
use serde::Serialize;

/// Why the study could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum StudyError {
    /// A configuration of the study is refused (`report(None)` text).
    #[error("{0}")]
    Config(String),
    /// A model could not be built.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The contact geometry refused.
    #[error(transparent)]
    Contact(#[from] ContactError),
    /// The stability analysis failed.
    #[error(transparent)]
    Stability(#[from] StabilityError),
    /// The time-domain runs of the hunting section stopped.
    #[error("the hunting section: {0}")]
    Hunting(#[from] crate::analysis::simulation::SimulationError),
    /// The curve-entry run stopped.
    #[error("the curve-entry run: {0}")]
    CurveEntry(crate::analysis::simulation::SimulationError),
    /// The measured-profile section failed (an internal failure: its inputs are built in).
    #[error("measured profiles: {0}")]
    Profiles(String),
}

impl From<ConfigError> for StudyError {
    fn from(e: ConfigError) -> Self {
        Self::Config(e.report(None))
    }
}

/// A checked claim of the paper.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Verdict {
    /// The figure (or table) the claim is read from.
    pub figure: &'static str,
    /// The claim.
    pub claim: &'static str,
    /// `holds`, `holds for α12 only`, `contradicted`.
    pub verdict: &'static str,
    /// What raildyn computed.
    pub detail: String,
}

impl Verdict {
    /// True for a verdict that (at least partly) confirms the claim.
    pub fn holds(&self) -> bool {
        self.verdict.starts_with("holds")
    }
}

/// The two-arc constants at one rail inclination (γe of the config held, R from eq. 4).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ContactAtInclination {
    /// β, degrees.
    pub beta_deg: f64,
    /// β, rad.
    pub beta_rad: f64,
    /// The constants.
    pub constants: TwoArcConstants,
    /// `concave`, `straight`, `convex`.
    pub tread: String,
    /// Why the row is unusual, if it is.
    pub note: String,
    /// Which part of the study the inclination is from: `Figures 5–9` (the paper's β in
    /// degrees) or `Table 1` (its β in rad).
    pub used_by: &'static str,
}

/// What the critical-speed search gave for one Table 1 cell.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// Unstable already at the lowest speed searched, m/s.
    UnstableFrom(f64),
    /// Stable up to the highest speed searched, m/s.
    StableTo(f64),
    /// The critical speed, m/s.
    CriticalSpeed(f64),
    /// The point failed: why.
    Failed(String),
}

impl std::fmt::Display for Outcome {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::UnstableFrom(v) => write!(f, "unstable from {v} m/s"),
            Self::StableTo(v) => write!(f, "stable to {v} m/s"),
            Self::CriticalSpeed(v) => write!(f, "{v:.2} m/s"),
            Self::Failed(e) => f.write_str(e),
        }
    }
}

impl Outcome {
    fn of(p: &StabilityPoint) -> Self {
        match p.critical {
            Some(c) if c.unstable_from_start => Self::UnstableFrom(c.speed_min_m_s),
            Some(c) if c.stable_throughout => Self::StableTo(c.speed_max_m_s),
            Some(c) => Self::CriticalSpeed(c.critical_speed_m_s.unwrap_or(f64::NAN)),
            None => Self::Failed(p.error.clone().unwrap_or_default()),
        }
    }
}

/// One row of Table 1: the paper's critical speeds and raildyn's.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Table1Row {
    /// γe.
    pub equivalent_conicity: f64,
    /// β, rad.
    pub beta_rad: f64,
    /// The paper's values, m/s: (loaded, unloaded).
    pub paper_vc_m_s: (f64, f64),
    /// raildyn at the config's load.
    pub loaded: Outcome,
    /// raildyn at W = 0.
    pub unloaded: Outcome,
}

/// The whole study.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PaperStudy {
    /// The configuration it ran on.
    pub config: Config,
    /// Whether that is the embedded default.
    pub on_defaults: bool,
    /// The paper's claims, checked.
    pub verdicts: Vec<Verdict>,
    /// The two-arc constants per rail inclination (the paper's β and Table 1's).
    pub contact: Vec<ContactAtInclination>,
    /// Figures 5–11, the root locus and the profile section's contact angle.
    pub figures: Vec<Figure>,
    /// Table 1.
    pub table1: Vec<Table1Row>,
    /// The free wheelset at the config's parameters.
    pub free_wheelset: CriticalSpeed,
    /// γe of the config's geometry (the summary's label).
    pub equivalent_conicity: f64,
    /// The measured-profile section.
    pub profiles: ProfileSection,
    /// Curving on real profiles (its figures are among `figures`).
    pub profile_curving: ProfileCurving,
    /// Nonlinear hunting of the bogie (its figures are among `figures`); `None` when the bogie
    /// has no linear critical speed in 1–300 m/s.
    pub hunting: Option<crate::study::paper::hunting_section::HuntingSection>,
    /// The bogie's curve entry in the time domain (its figures are among `figures`).
    pub curve_entry: crate::study::paper::curve_entry_section::CurveEntrySection,
}

/// The search range of the free wheelset's critical speed in Figures 10–11 and Table 1, m/s.
const VC_RANGE_M_S: (f64, f64) = (0.1, 300.0);

/// The constants at the paper's β and Table 1's.
fn contact_rows(cfg: &Config) -> Result<Vec<ContactAtInclination>, StudyError> {
    // Each set ascending in β, the figures' first.
    let mut figures: Vec<f64> = PAPER_BETAS_DEG.to_vec();
    figures.sort_by(f64::total_cmp);
    let mut table: Vec<f64> = TABLE1_BETA_RAD.to_vec();
    table.sort_by(f64::total_cmp);
    let betas: Vec<(f64, f64, &'static str)> = figures
        .iter()
        .map(|d| (*d, d.to_radians(), "Figures 5–9"))
        .chain(table.iter().map(|r| (r.to_degrees(), *r, "Table 1")))
        .collect();
    let mut rows = Vec::with_capacity(betas.len());
    for (deg, rad, used_by) in betas {
        let c = cfg.with(Param::TrackRailInclinationRad, rad)?;
        let k = model::two_arc(&c)?.constants();
        let mut note = Vec::new();
        if k.tread_shape != TreadShape::Concave {
            note.push("convex or straight tread: not a worn-wheel shape");
        }
        if k.effective_contact_angle_rad > 0.35 {
            note.push("δ'0 above 20°: a flange-root contact angle, not a tread");
        }
        rows.push(ContactAtInclination {
            beta_deg: deg,
            beta_rad: rad,
            tread: format!("{:?}", k.tread_shape).to_lowercase(),
            constants: k,
            note: note.join("; "),
            used_by,
        });
    }
    Ok(rows)
}

/// Table 1 at the config's load and at W = 0.
fn table1(cfg: &Config, loads: &[f64; 2]) -> Vec<Table1Row> {
    PAPER_CONICITIES
        .iter()
        .enumerate()
        .map(|(k, &g)| {
            let c = critical_speed_vs_inclination(
                cfg,
                &[g],
                loads,
                &[TABLE1_BETA_RAD[k]],
                VC_RANGE_M_S,
            );
            Table1Row {
                equivalent_conicity: g,
                beta_rad: TABLE1_BETA_RAD[k],
                paper_vc_m_s: TABLE1_VC_M_S[k],
                loaded: Outcome::of(&c[1].points[0]),
                unloaded: Outcome::of(&c[0].points[0]),
            }
        })
        .collect()
}

/// The paper's study on `cfg`: Figures 5–9 (curving), 10–11 and Table 1 (the free wheelset's
/// critical speed versus β, unloaded and at the config's load), the root locus, the profile
/// section, and the verdicts.
pub fn paper_study(cfg: &Config) -> Result<PaperStudy, StudyError> {
    // The paper's study is of the paper's vehicles: another's would be computed on them.
    if !cfg.vehicle.is_paper() {
        return Err(StudyError::Config(
            "the report is the paper's study, of the paper's vehicles (the config's [wheelset], [bogie], [car_body], [primary], [secondary]); a preset or a description of another vehicle does not apply to it: use curve, stability, simulate, critical-speed or sweep on that vehicle".into(),
        ));
    }
    let contact = contact_rows(cfg)?;
    let curving = paper_figures(cfg);
    let load = cfg.wheelset.load_kg;
    let loads = [0.0, load];
    let stab_betas: Vec<f64> = (0..=60).map(|i| i as f64 * 0.005).collect();
    let curves =
        critical_speed_vs_inclination(cfg, &PAPER_CONICITIES, &loads, &stab_betas, VC_RANGE_M_S);
    let table1 = table1(cfg, &loads);
    let free_model = Model::new(cfg.clone())?;
    let free = free_model.stability_system(StabilityModel::FreeWheelset)?;
    let free_vc = free.critical_speed(1.0, 300.0, 40)?;
    let equivalent_conicity = free_model.centred_contact()?.conicity;
    let profiles = profile_section(cfg)?;
    let profile_curving = profile_curving(cfg)?;

    let mut figures = curving_figures(&curving, cfg.contact.flangeway_clearance_m);
    figures.push(figure(
        "fig10",
        "Figure 10: free wheelset Vc versus β (W = 0; × below 0: unstable at any speed)".into(),
        "β [rad]",
        "Vc [m/s]",
        false,
        vc_series(&curves, 0.0),
        "beta_rad,critical_speed_m_s",
    ));
    figures.push(figure(
        "fig11",
        format!(
            "Figure 11: free wheelset Vc versus β (W = {} kg)",
            grouped(load)
        ),
        "β [rad]",
        "Vc [m/s]",
        false,
        vc_series(&curves, load),
        "beta_rad,critical_speed_m_s",
    ));
    figures.extend(locus_figures(&free, free_vc.critical_speed_m_s)?);
    figures.push(figure(
        "profiles",
        "S1002 on 60E1 at 1:40 with roll: contact angle versus y".into(),
        "y [mm]",
        "δ [rad]",
        false,
        profiles.contact_angle.clone(),
        "y_mm,contact_angle_rad",
    ));
    figures.extend(profile_curving.figures.iter().cloned());
    // The two time-domain sections side by side (the curve entry is one run; the hunting
    // section's own runs share the cores between them): independent, so the same numbers.
    let (hunting, entry) = std::thread::scope(|scope| {
        let entry =
            scope.spawn(|| crate::study::paper::curve_entry_section::curve_entry_section(cfg));
        let hunting = crate::study::paper::hunting_section::hunting_section(&free_model);
        let entry = entry
            .join()
            .unwrap_or_else(|panic| std::panic::resume_unwind(panic));
        (hunting, entry)
    });
    let hunting = match hunting? {
        Some((section, figs)) => {
            figures.extend(figs);
            Some(section)
        }
        None => None,
    };
    let (curve_entry, entry_figures) = entry?;
    figures.extend(entry_figures);
    let verdicts = verdicts(&curving, &curves, &table1);
    Ok(PaperStudy {
        on_defaults: *cfg == Config::default(),
        config: cfg.clone(),
        verdicts,
        contact,
        figures,
        table1,
        free_wheelset: free_vc,
        equivalent_conicity,
        profiles,
        profile_curving,
        hunting,
        curve_entry,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::figure::{Line, Series};

    /// The labels come from the configuration the study ran on: at W = 10 000 kg Figure 11 and
    /// the loaded column of Table 1 are at that load (the paper's 17 000 kg is its default).
    #[test]
    fn the_study_is_labelled_by_its_configuration() {
        let cfg = Config::default()
            .with(Param::WheelsetLoadKg, 10_000.0)
            .unwrap();
        let s = paper_study(&cfg).unwrap();
        assert!(!s.on_defaults);
        let fig11 = s.figures.iter().find(|f| f.id == "fig11").unwrap();
        assert_eq!(
            fig11.title,
            "Figure 11: free wheelset Vc versus β (W = 10 000 kg)"
        );
        // Figures 5–11 (7 also as displacements), the root locus (real part, frequency), the
        // profiles' contact angle, curving on profiles (4), nonlinear hunting (2), the curve
        // entry (3).
        assert_eq!(s.figures.len(), 20);
        assert!(s.hunting.is_some());
        // Where the wheelset is unstable at any speed Figure 10 has a gap, marked below 0.
        let fig10 = s.figures.iter().find(|f| f.id == "fig10").unwrap();
        assert!(
            fig10
                .series
                .iter()
                .any(|f| f.line == Line::Markers && !f.points.is_empty())
        );
        assert!(
            fig10
                .series
                .iter()
                .filter(|f| f.line != Line::Markers)
                .all(|f| f.points.iter().all(|p| p.1 != 0.0))
        );
        assert_eq!(s.profile_curving.law, "polach");
        assert!(
            s.profile_curving
                .rows
                .iter()
                .all(|r| r.flange_below_m.is_some())
        );
        assert_eq!(s.verdicts.len(), 8);
        assert_eq!(s.table1.len(), 5);
        assert_eq!(s.config.wheelset.load_kg, 10_000.0);
        // The free wheelset at W = 10 000 kg (14.47 m/s, `raildyn --set wheelset.load_kg=10000
        // report`; 18.89 m/s at 17 000 kg): raildyn's own earlier output.
        let vc = s.free_wheelset.critical_speed_m_s.unwrap();
        assert!((vc - 14.47).abs() < 0.005, "{vc}");
    }

    /// Figures an engineer reads: within a figure no two curves are drawn alike (the trailing
    /// wheelsets of 1:20 and 1:40 were both red dashed, steady curving and the Nadal limit both
    /// blue dashed); Fig. 9 is drawn over the tread's range with the flange's points named; the
    /// contact table's rows are grouped by the part of the study they serve, each group sorted.
    #[test]
    fn issue_40_item_13_figures_and_the_contact_table_read_apart() {
        let s = paper_study(&Config::default()).unwrap();
        for f in &s.figures {
            let drawn: Vec<&Series> = f
                .series
                .iter()
                .filter(|c| c.line != Line::Markers && !c.points.is_empty())
                .collect();
            for (i, a) in drawn.iter().enumerate() {
                for b in &drawn[i + 1..] {
                    assert!(
                        (a.colour, a.line) != (b.colour, b.line),
                        "{}: {} and {} drawn alike",
                        f.id,
                        a.label,
                        b.label
                    );
                }
            }
        }
        let fig9 = s.figures.iter().find(|f| f.id == "fig9").unwrap();
        let (lo, hi) = fig9.y_range.unwrap();
        // The tread's yaw angles are tenths of a mrad; α11 at 200 m, at the flange, −9.5 mrad
        // (raildyn's own output, fig9.csv).
        assert!(lo > -1.0 && hi < 1.5, "{lo} … {hi}");
        assert!(
            fig9.note
                .as_deref()
                .unwrap()
                .starts_with("off scale: at the flange, Rc ≤")
        );
        let sets: Vec<&str> = s.contact.iter().map(|r| r.used_by).collect();
        assert_eq!(
            sets.iter().filter(|u| **u == "Figures 5–9").count(),
            PAPER_BETAS_DEG.len()
        );
        let groups = sets.windows(2).filter(|w| w[0] != w[1]).count();
        assert_eq!(groups, 1, "{sets:?}");
        for w in s
            .contact
            .windows(2)
            .filter(|w| w[0].used_by == w[1].used_by)
        {
            assert!(
                w[0].beta_rad < w[1].beta_rad,
                "{} after {}",
                w[1].beta_rad,
                w[0].beta_rad
            );
        }
    }
}
