//! The data of the paper's Table 1 and Figures 10–11: the free wheelset's critical speed versus
//! rail inclination β for γe ∈ {0.03, 0.06, 0.12, 0.2, 0.3}, loaded (W = 17 000 kg) and
//! unloaded (W = 0), with R from eq. (4) at each β.
//!
//! The creep coefficients are Hertz's at the loaded wheel for both columns: with W = 0 a Hertz
//! contact has no creep forces at all, so the paper's unloaded column can only mean that W drops
//! out of the gravitational stiffness alone (docs/model.md §6).

use crate::analysis::stability::CriticalSpeed;
use crate::config::{Config, Param};
use crate::contact::TreadShape;
use crate::model::{self, Model};
use crate::vehicle::StabilityModel;
use serde::Serialize;

/// The paper's conicities (Table 1).
pub const PAPER_CONICITIES: [f64; 5] = [0.03, 0.06, 0.12, 0.2, 0.3];
/// The paper's loads, kg (Table 1).
pub const PAPER_LOADS_KG: [f64; 2] = [0.0, 17_000.0];
/// Table 1's β per conicity, rad.
pub const TABLE1_BETA_RAD: [f64; 5] = [0.005, 0.032, 0.084, 0.144, 0.259];
/// Table 1's critical speeds, m/s: (W = 17 000 kg, W = 0).
pub const TABLE1_VC_M_S: [(f64, f64); 5] =
    [(7.5, 3.0), (7.5, 3.0), (9.0, 4.0), (12.5, 4.0), (15.0, 4.0)];

/// One point of a critical-speed curve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StabilityPoint {
    /// β, rad.
    pub beta_rad: f64,
    /// The critical-speed search.
    pub critical: Option<CriticalSpeed>,
    /// Tread shape of the (β, γe) pair.
    pub tread_shape: Option<TreadShape>,
    /// R of eq. (4), m (`None` for a straight tread or a failed point).
    pub wheel_transverse_radius_m: Option<f64>,
    /// Why the point failed, if it did.
    pub error: Option<String>,
}

/// One (γe, W) curve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StabilityCurve {
    /// γe.
    pub equivalent_conicity: f64,
    /// W, kg.
    pub load_kg: f64,
    /// Points over β.
    pub points: Vec<StabilityPoint>,
}

/// Critical speed of the free wheelset versus β for each (γe, W), on top of `base`.
pub fn critical_speed_vs_inclination(
    base: &Config,
    conicities: &[f64],
    loads_kg: &[f64],
    betas_rad: &[f64],
    speed_range_m_s: (f64, f64),
) -> Vec<StabilityCurve> {
    let mut out = Vec::new();
    for &gamma in conicities {
        for &w in loads_kg {
            let points = betas_rad
                .iter()
                .map(|&beta| point(base, gamma, w, beta, speed_range_m_s))
                .collect();
            out.push(StabilityCurve {
                equivalent_conicity: gamma,
                load_kg: w,
                points,
            });
        }
    }
    out
}

fn point(base: &Config, gamma: f64, w: f64, beta: f64, range: (f64, f64)) -> StabilityPoint {
    let failed = |e: String, shape: Option<(TreadShape, f64)>| StabilityPoint {
        beta_rad: beta,
        critical: None,
        tread_shape: shape.map(|s| s.0),
        wheel_transverse_radius_m: shape.and_then(|s| s.1.is_finite().then_some(s.1)),
        error: Some(e),
    };
    let loaded = match base.with_all([
        (Param::ContactEquivalentConicity, gamma),
        (Param::TrackRailInclinationRad, beta),
    ]) {
        Ok(c) => c,
        Err(e) => return failed(e.to_string(), None),
    };
    let shape = model::two_arc(&loaded)
        .ok()
        .map(|a| (a.tread_shape(), a.wheel_radius()));
    let loaded = match Model::new(loaded) {
        Ok(m) => m,
        Err(e) => return failed(e.to_string(), shape),
    };
    // The loaded wheel's creep coefficients for every W (module documentation).
    let f = match loaded.centred_creep_coefficients() {
        Ok(f) => f,
        Err(e) => return failed(e.to_string(), shape),
    };
    let mut cfg = loaded.config().clone();
    cfg.wheelset.load_kg = w;
    let model = Model::sharing(cfg, &loaded);
    match model
        .centred_contact()
        .map_err(|e| e.to_string())
        .and_then(|centre| {
            model
                .stability_system_of(StabilityModel::FreeWheelset, &centre, &f)
                .map_err(|e| e.to_string())
        })
        .and_then(|s| {
            s.critical_speed(range.0, range.1, 80)
                .map_err(|e| e.to_string())
        }) {
        Ok(c) => StabilityPoint {
            beta_rad: beta,
            critical: Some(c),
            tread_shape: shape.map(|s| s.0),
            wheel_transverse_radius_m: shape.and_then(|s| s.1.is_finite().then_some(s.1)),
            error: None,
        },
        Err(e) => failed(e, shape),
    }
}
