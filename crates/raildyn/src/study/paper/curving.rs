//! The data of the paper's curving Figures 5–9: the equilibrium of §2.3 swept over curve radius,
//! primary longitudinal stiffness and conicity, one series per rail inclination β.
//!
//! Each series is solved with warm starts along its x values. Every point records the tread
//! shape that eq. (4) gives for its (β, γe) — the paper does not say that most of its β turn the
//! wheel into a convex (R < 0) tread — and a point that does not solve keeps its error text.

use crate::analysis::curving::{self, CurvingResult, CurvingState};
use crate::config::{Config, Param};
use crate::contact::TreadShape;
use crate::model::{self, Model};
use serde::Serialize;

/// The paper's rail inclinations, degrees (Figures 5–9).
pub const PAPER_BETAS_DEG: [f64; 6] = [0.0, 10.0, 20.0, 25.0, 30.0, 35.0];

/// What a figure plots against.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SweepParameter {
    /// `track.curve_radius_m`.
    CurveRadius,
    /// `primary.longitudinal_stiffness_n_m`.
    PrimaryLongitudinalStiffness,
    /// `contact.equivalent_conicity`.
    EquivalentConicity,
}

impl SweepParameter {
    /// The parameter it sets.
    pub fn param(self) -> Param {
        match self {
            Self::CurveRadius => Param::TrackCurveRadiusM,
            Self::PrimaryLongitudinalStiffness => Param::PrimaryLongitudinalStiffnessNM,
            Self::EquivalentConicity => Param::ContactEquivalentConicity,
        }
    }

    /// The config key it sets.
    pub fn key(self) -> &'static str {
        self.param().key()
    }
}

/// One point of a series.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CurvingPoint {
    /// The swept value.
    pub x: f64,
    /// Leading wheelset `y*11`, outward, m.
    pub y_star_leading_outward_m: f64,
    /// Trailing wheelset `y*12`, outward, m.
    pub y_star_trailing_outward_m: f64,
    /// Leading wheelset `y11`, the displacement itself (not from the pure-rolling offset),
    /// outward, m.
    pub y_leading_outward_m: f64,
    /// Leading wheelset yaw `α11`, rad.
    pub yaw_leading_rad: f64,
    /// Trailing wheelset yaw `α12`, rad.
    pub yaw_trailing_rad: f64,
    /// Either wheelset beyond the flangeway clearance.
    pub flange_contact: bool,
    /// Tread shape of the (β, γe) pair.
    pub tread_shape: Option<TreadShape>,
    /// Wheel radius R of eq. (4), m (`null` for a straight tread).
    pub wheel_transverse_radius_m: Option<f64>,
    /// Why the point has no solution, if it has none.
    pub error: Option<String>,
}

/// One β.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CurvingSeries {
    /// β, rad.
    pub beta_rad: f64,
    /// β, degrees.
    pub beta_deg: f64,
    /// The points.
    pub points: Vec<CurvingPoint>,
}

/// A figure's data.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CurvingFigure {
    /// "5" … "9".
    pub figure: &'static str,
    /// What is plotted.
    pub title: &'static str,
    /// The swept parameter.
    pub parameter: SweepParameter,
    /// One series per β.
    pub series: Vec<CurvingSeries>,
}

/// Sweeps `parameter` over `values` for each β (rad), on top of `base` with `fixed` changes.
/// A β whose config is refused gives a series of failed points carrying the reason.
pub fn sweep(
    base: &Config,
    fixed: &[(Param, f64)],
    parameter: SweepParameter,
    values: &[f64],
    betas_rad: &[f64],
) -> Vec<CurvingSeries> {
    betas_rad
        .iter()
        .map(|&beta| {
            let changes = fixed
                .iter()
                .copied()
                .chain([(Param::TrackRailInclinationRad, beta)]);
            let points = match base.with_all(changes) {
                Err(e) => values
                    .iter()
                    .map(|&x| failed(x, e.to_string(), None))
                    .collect(),
                Ok(cfg) => series_points(cfg, parameter, values),
            };
            CurvingSeries {
                beta_rad: beta,
                beta_deg: beta.to_degrees(),
                points,
            }
        })
        .collect()
}

/// The tread shape and wheel radius eq. (4) gives for a config's (β, γe).
fn tread(cfg: &Config) -> Option<(TreadShape, f64)> {
    model::two_arc(cfg)
        .ok()
        .map(|a| (a.tread_shape(), a.wheel_radius()))
}

/// One point: the config for `x` (the geometry reused unless x changes it), solved from `warm`.
fn point(
    base: &Model,
    parameter: SweepParameter,
    x: f64,
    warm: Option<&CurvingState>,
) -> Result<(CurvingResult, Option<(TreadShape, f64)>), String> {
    let cfg = base
        .config()
        .with(parameter.param(), x)
        .map_err(|e| e.to_string())?;
    let shape = tread(&cfg);
    let model = if parameter.param().shapes_contact_geometry() {
        Model::new(cfg).map_err(|e| e.to_string())?
    } else {
        Model::sharing(cfg, base)
    };
    let bogie = model.bogie().map_err(|e| e.to_string())?;
    curving::solve(&bogie, &model.curve_case(), warm)
        .map(|r| (r, shape))
        .map_err(|e| e.to_string())
}

/// One series, warm-started along its x values (cold again after a failed point).
fn series_points(cfg: Config, parameter: SweepParameter, values: &[f64]) -> Vec<CurvingPoint> {
    let shape = tread(&cfg);
    let base = match Model::new(cfg) {
        Ok(m) => m,
        Err(e) => {
            return values
                .iter()
                .map(|&x| failed(x, e.to_string(), shape))
                .collect();
        }
    };
    let mut warm = None;
    let mut points = Vec::with_capacity(values.len());
    for &x in values {
        points.push(match point(&base, parameter, x, warm.as_ref()) {
            Ok((r, shape)) => {
                warm = Some(r.state);
                solved(x, &r, shape)
            }
            Err(e) => {
                warm = None;
                failed(x, e, shape)
            }
        });
    }
    points
}

fn shape_fields(shape: Option<(TreadShape, f64)>) -> (Option<TreadShape>, Option<f64>) {
    match shape {
        Some((s, r)) => (Some(s), r.is_finite().then_some(r)),
        None => (None, None),
    }
}

fn solved(x: f64, r: &CurvingResult, shape: Option<(TreadShape, f64)>) -> CurvingPoint {
    let (tread_shape, radius) = shape_fields(shape);
    let [l, t] = &r.wheelsets;
    CurvingPoint {
        x,
        // The paper's geometries always have a pure-rolling offset (NaN: a gap in the plot,
        // as for a failed point).
        y_star_leading_outward_m: l.lateral_rel_pure_rolling_outward_m.unwrap_or(f64::NAN),
        y_star_trailing_outward_m: t.lateral_rel_pure_rolling_outward_m.unwrap_or(f64::NAN),
        // Δr of pure rolling has the sign of y0: outward.
        y_leading_outward_m: l.lateral_m * r.pure_rolling_delta_r_m.signum(),
        yaw_leading_rad: l.yaw_rad,
        yaw_trailing_rad: t.yaw_rad,
        flange_contact: l.flange_contact || t.flange_contact,
        tread_shape,
        wheel_transverse_radius_m: radius,
        error: None,
    }
}

fn failed(x: f64, error: String, shape: Option<(TreadShape, f64)>) -> CurvingPoint {
    let (tread_shape, radius) = shape_fields(shape);
    CurvingPoint {
        x,
        y_star_leading_outward_m: f64::NAN,
        y_star_trailing_outward_m: f64::NAN,
        y_leading_outward_m: f64::NAN,
        yaw_leading_rad: f64::NAN,
        yaw_trailing_rad: f64::NAN,
        flange_contact: false,
        tread_shape,
        wheel_transverse_radius_m: radius,
        error: Some(error),
    }
}

/// `n` values from `a` to `b`, evenly spaced in log10.
pub fn logspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    let (la, lb) = (a.log10(), b.log10());
    (0..n)
        .map(|i| 10f64.powf(la + (lb - la) * i as f64 / (n.max(2) - 1) as f64))
        .collect()
}

/// `n` values from `a` to `b`, evenly spaced.
pub fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| a + (b - a) * i as f64 / (n.max(2) - 1) as f64)
        .collect()
}

fn paper_betas() -> Vec<f64> {
    PAPER_BETAS_DEG.iter().map(|d| d.to_radians()).collect()
}

/// All five curving figures on `base` (the paper's defaults unless changed).
pub fn paper_figures(base: &Config) -> Vec<CurvingFigure> {
    let betas = paper_betas();
    let radii = linspace(200.0, 3000.0, 29);
    let kx = logspace(1e5, 1e8, 31);
    let gammas = linspace(0.025, 0.4, 31);
    let r500 = [(Param::TrackCurveRadiusM, 500.0)];
    let fig5 = sweep(base, &[], SweepParameter::CurveRadius, &radii, &betas);
    let fig6 = sweep(
        base,
        &r500,
        SweepParameter::PrimaryLongitudinalStiffness,
        &kx,
        &betas,
    );
    let fig7 = sweep(
        base,
        &r500,
        SweepParameter::EquivalentConicity,
        &gammas,
        &betas,
    );
    vec![
        CurvingFigure {
            figure: "5",
            title: "Wheelset transverse displacement y*11, y*12 versus curve radius Rc",
            parameter: SweepParameter::CurveRadius,
            series: fig5.clone(),
        },
        CurvingFigure {
            figure: "6",
            title: "Leading wheelset displacement y*11 versus primary longitudinal stiffness Kx (Rc = 500 m)",
            parameter: SweepParameter::PrimaryLongitudinalStiffness,
            series: fig6.clone(),
        },
        CurvingFigure {
            figure: "7",
            title: "Leading wheelset displacement y*11 versus equivalent conicity γe (Rc = 500 m)",
            parameter: SweepParameter::EquivalentConicity,
            series: fig7,
        },
        CurvingFigure {
            figure: "8",
            title: "Leading wheelset yaw α11 versus primary longitudinal stiffness Kx (Rc = 500 m)",
            parameter: SweepParameter::PrimaryLongitudinalStiffness,
            series: fig6,
        },
        CurvingFigure {
            figure: "9",
            title: "Wheelset yaw α11, α12 versus curve radius Rc",
            parameter: SweepParameter::CurveRadius,
            series: fig5,
        },
    ]
}
