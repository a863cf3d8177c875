//! The report's section "curving on real profiles": the paper's bogie on S1002/60E1 at 1:20 and
//! 1:40 with the elastic multi-point contact, versus the curve radius from 100 to 3,000 m at the
//! config's speed and cant: the wheelsets' lateral displacement and angle of attack, the outer
//! wheels' Y/Q against Nadal's limit of S1002's 70° flank, the axles' ΣY against Prud'homme's
//! limit, and where the leading wheelset runs in flange contact.

use crate::analysis::curving::{self, CurveCase, CurvingResult};
use crate::config::{Config, CreepLawName, Param, ParamValue};
use crate::model::Model;
use crate::study::figure::{Colour, Figure, Line, Series};
use crate::study::paper::report::StudyError;
use serde::Serialize;

/// The radii of the section, m: 100 to 3,000 m by 25 m.
fn radii() -> Vec<f64> {
    (0..=116).map(|i| 100.0 + 25.0 * i as f64).collect()
}

/// S1002's flank angle for the Nadal limit drawn, rad: 70°.
const FLANK_RAD: f64 = 70.0 * std::f64::consts::PI / 180.0;

/// One inclination's curves.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ProfileCurvingRow {
    /// "1:20", "1:40".
    pub inclination: &'static str,
    /// The largest radius at which the leading wheelset is in flange contact, m (`None`: none).
    pub flange_below_m: Option<f64>,
    /// The largest Y/Q of the leading outer wheel, and its radius (m).
    pub max_y_over_q: (f64, f64),
    /// The largest ΣY of the leading axle, N, and its radius (m).
    pub max_sum_y_n: (f64, f64),
}

/// The section.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ProfileCurving {
    /// The creep law used.
    pub law: &'static str,
    /// Why it is not the config's, if it is not.
    pub law_note: Option<String>,
    /// Per inclination.
    pub rows: Vec<ProfileCurvingRow>,
    /// Nadal's limit of a 70° flank at the config's μ.
    pub nadal_limit: f64,
    /// Prud'homme's limit 10 kN + P/3, N.
    pub prudhomme_limit_n: f64,
    /// The figures (`curving_profiles_y`, `_attack`, `_yq`, `_sumy`).
    pub figures: Vec<Figure>,
}

fn bad(e: impl std::fmt::Display) -> StudyError {
    StudyError::Profiles(e.to_string())
}

/// One inclination: the results along the radii (warm-started from the largest down).
fn along(cfg: &Config, beta: f64) -> Result<Vec<(f64, CurvingResult)>, StudyError> {
    let c = cfg
        .with_all([
            (Param::ContactModel, "profiles".into()),
            (Param::TrackRailInclinationRad, ParamValue::Number(beta)),
        ])
        .map_err(|e| bad(e.report(None)))?;
    let model = Model::new(c).map_err(bad)?;
    let bogie = model.bogie().map_err(bad)?;
    let base = model.curve_case();
    let mut warm = None;
    let mut out = Vec::new();
    for &r in radii().iter().rev() {
        let case = CurveCase {
            radius_m: r,
            ..base
        };
        let res = curving::solve(&bogie, &case, warm.as_ref())
            .map_err(|e| bad(format!("Rc = {r} m: {e}")))?;
        warm = Some(res.state);
        out.push((r, res));
    }
    out.reverse();
    Ok(out)
}

/// One inclination's row and its series of the four figures (displacement, attack, Y/Q, ΣY),
/// in the palette's colour `colour` (one per inclination): the leading wheelset solid, the
/// trailing dashed, the leading wheelset's flange contact a band under its line.
fn inclination(
    results: &[(f64, CurvingResult)],
    name: &'static str,
    colour: usize,
) -> (ProfileCurvingRow, [Vec<Series>; 4]) {
    let series = |label: &str, f: &dyn Fn(&CurvingResult) -> [f64; 2]| -> Vec<Series> {
        ["leading", "trailing"]
            .iter()
            .enumerate()
            .map(|(i, w)| {
                Series::new(
                    format!("{w} {label} {name}"),
                    results.iter().map(|(r, res)| (*r, f(res)[i])).collect(),
                    Colour::Cycle(colour),
                    if i == 1 { Line::Dashed } else { Line::Solid },
                )
            })
            .collect()
    };
    // Outward: −y in a left-hand curve.
    let mut y = series("", &|r| r.wheelsets.each_ref().map(|w| -w.lateral_m * 1e3));
    y.push(Series::new(
        format!("leading in flange contact {name}"),
        results
            .iter()
            .map(|(r, res)| {
                let w = &res.wheelsets[0];
                let v = if w.flange_contact {
                    -w.lateral_m * 1e3
                } else {
                    f64::NAN
                };
                (*r, v)
            })
            .collect(),
        Colour::Cycle(colour),
        Line::Band,
    ));
    let attack = series("", &|r| {
        r.wheelsets.each_ref().map(|w| w.angle_of_attack_rad * 1e3)
    });
    // The outer (right) wheels in a left-hand curve.
    let yq = series("outer", &|r| {
        r.wheelsets.each_ref().map(|w| w.wheels[1].y_over_q)
    });
    let sumy = series("", &|r| {
        r.wheelsets.each_ref().map(|w| w.sum_y_outward_n * 1e-3)
    });
    let flange_below_m = results
        .iter()
        .filter(|(_, res)| res.wheelsets[0].flange_contact)
        .map(|(r, _)| *r)
        .fold(None, |m: Option<f64>, r| Some(m.map_or(r, |m| m.max(r))));
    let max_by = |f: &dyn Fn(&CurvingResult) -> f64| {
        results
            .iter()
            .map(|(r, res)| (f(res), *r))
            .fold(
                (f64::NEG_INFINITY, 0.0),
                |m, v| if v.0 > m.0 { v } else { m },
            )
    };
    let row = ProfileCurvingRow {
        inclination: name,
        flange_below_m,
        max_y_over_q: max_by(&|r| r.wheelsets[0].wheels[1].y_over_q),
        max_sum_y_n: max_by(&|r| r.wheelsets[0].sum_y_outward_n),
    };
    (row, [y, attack, yq, sumy])
}

/// The creep law of the section: the config's unless it is the linear one (module doc).
pub(in crate::study) fn section_law(
    cfg: &Config,
) -> Result<(Config, &'static str, Option<String>), StudyError> {
    let law = cfg.creep_law();
    if law != CreepLawName::Linear {
        return Ok((cfg.clone(), law.as_str(), None));
    }
    let c = cfg
        .with(Param::CreepLaw, "polach")
        .map_err(|e| bad(e.report(None)))?;
    Ok((
        c,
        "polach",
        Some(
            "the configuration's linear law does not saturate, and in flange contact it asks several times μN of the wheels: Polach's law with the configuration's friction instead".to_string(),
        ),
    ))
}

/// The section on `cfg` (its speed, cant, gauge, back-to-back, vehicle); the config's creep law
/// unless it is the linear one, which does not saturate (Polach's law then, with the config's
/// friction).
pub fn profile_curving(cfg: &Config) -> Result<ProfileCurving, StudyError> {
    let (cfg, law, law_note) = section_law(cfg)?;
    let mu = cfg.creep.friction_coefficient;
    let t = FLANK_RAD.tan();
    let nadal_limit = (t - mu) / (1.0 + mu * t);
    let mut sets: [Vec<Series>; 4] = Default::default();
    let mut rows = Vec::new();
    let mut prudhomme = 0.0;
    for (colour, (name, beta)) in [
        ("1:20", (1.0f64 / 20.0).atan()),
        ("1:40", (1.0f64 / 40.0).atan()),
    ]
    .into_iter()
    .enumerate()
    {
        let results = along(&cfg, beta)?;
        prudhomme = results[0].1.wheelsets[0].prudhomme_limit_n;
        let (row, series) = inclination(&results, name, colour);
        rows.push(row);
        for (k, s) in series.into_iter().enumerate() {
            sets[k].extend(s);
        }
    }
    let line = |label: &str, v: f64| {
        let points = radii().iter().map(|&r| (r, v)).collect();
        Series::new(label, points, Colour::Limit, Line::Dotted)
    };
    let [y, attack, mut yq, mut sumy] = sets;
    yq.push(line("Nadal limit, 70° flank", nadal_limit));
    sumy.push(line("Prud'homme limit 10 kN + P/3", prudhomme * 1e-3));
    let fig = |id: &str, title: &str, y_label: &str, series: Vec<Series>, column: &str| Figure {
        id: id.into(),
        title: format!("Curving on S1002/60E1 ({law}): {title}"),
        x_label: "Rc [m]".into(),
        y_label: y_label.into(),
        log_x: true,
        series,
        columns: format!("curve_radius_m,{column}"),
        y_range: None,
        note: None,
    };
    Ok(ProfileCurving {
        law,
        law_note,
        rows,
        nadal_limit,
        prudhomme_limit_n: prudhomme,
        figures: vec![
            fig(
                "curving_profiles_y",
                "lateral displacement outward",
                "y outward [mm]",
                y,
                "lateral_outward_mm",
            ),
            fig(
                "curving_profiles_attack",
                "angle of attack",
                "angle of attack [mrad]",
                attack,
                "angle_of_attack_mrad",
            ),
            fig(
                "curving_profiles_yq",
                "Y/Q of the outer wheels",
                "Y/Q",
                yq,
                "y_over_q",
            ),
            fig(
                "curving_profiles_sumy",
                "ΣY of the axles",
                "ΣY [kN]",
                sumy,
                "sum_y_kn",
            ),
        ],
    })
}
