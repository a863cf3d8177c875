//! The wheelset's linear matrices in elastic multi-point contact: the Jacobian of its nonlinear
//! equations of motion (`vehicle::wheelset::dynamics`, elastic contact on real profiles) at the centred
//! state, in the form of the linear models (`vehicle::linear`, paper §3):
//! `M·q̈ + (C_c/V + V·C_g)·q̇ + K·q = 0`.
//!
//! The rigid linearisation takes the slopes of the rigid contact geometry (γe, Γ, k_δ) at the
//! centre or over a harmonic motion (`CentredContact`); on real profiles the rigid contact point
//! jumps, and the time domain runs in the elastic contact instead, whose patches spread the load
//! over the tread. Its linearisation is therefore taken from the equations the time domain
//! integrates, by central differences at `q = q̇ = 0` (docs/model.md §13.6):
//!
//! - `K = −∂Q/∂q` at `q̇ = 0`, the same at every speed (the creepages of a displacement do not
//!   depend on V): taken at `V₁` and `V₂` and averaged;
//! - `D(V) = −∂Q/∂q̇ = C_c/V + V·C_g`: from `D(V₁)` and `D(V₂)`,
//!   `C_g = (V₂·D(V₂) − V₁·D(V₁))/(V₂² − V₁²)` and `C_c = V₁·D(V₁) − V₁²·C_g`;
//! - `M = diag(M_yy, M_αα)` of the equations at the centre.
//!
//! Each evaluation starts its balance cold (a fresh cache), so the matrices do not depend on the
//! order of the evaluations.

use crate::vehicle::linear::WheelsetMatrices;
use crate::vehicle::wheelset::dynamics::{
    DynamicsError, WheelsetCache, WheelsetModel, WheelsetMotion,
};

/// The speeds `V₁`, `V₂` at which `D(V)` is taken, m/s (any two distinct positive speeds give
/// the same `C_c` and `C_g` for a law linear at small creepage; 20 and 60 m/s span the speeds
/// of the paper's studies).
pub const SPEEDS_M_S: [f64; 2] = [20.0, 60.0];
/// Difference steps: 5 µm in y, 5 µrad in yaw (a twentieth of the elastic table's 0.1 mm node
/// spacing; ΔQ ≈ 10 N, far above the balance's round-off), 0.1 mm/s and 0.1 mrad/s in the rates.
const STEP_Q: f64 = 5e-6;
const STEP_V: f64 = 1e-4;

/// `Q` at `m`, speed `v`, from a cold balance.
fn force(w: &WheelsetModel<'_>, m: &WheelsetMotion, v: f64) -> Result<[f64; 2], DynamicsError> {
    Ok(w.equations(m, v, &mut WheelsetCache::default())?.force)
}

/// `−∂Q/∂x` by central differences along each of the four coordinates, at speed `v`: columns
/// `(y, α, ẏ, α̇)`.
fn jacobian(w: &WheelsetModel<'_>, v: f64) -> Result<[[f64; 4]; 2], DynamicsError> {
    let mut out = [[0.0; 4]; 2];
    for k in 0..4 {
        let h = if k < 2 { STEP_Q } else { STEP_V };
        let at = |sign: f64| {
            let d = sign * h;
            let m = WheelsetMotion {
                y_m: if k == 0 { d } else { 0.0 },
                yaw_rad: if k == 1 { d } else { 0.0 },
                y_velocity_m_s: if k == 2 { d } else { 0.0 },
                yaw_rate_rad_s: if k == 3 { d } else { 0.0 },
            };
            force(w, &m, v)
        };
        let (p, n) = (at(1.0)?, at(-1.0)?);
        for (row, (p, n)) in out.iter_mut().zip(p.iter().zip(&n)) {
            row[k] = -(p - n) / (2.0 * h);
        }
    }
    Ok(out)
}

/// The wheelset's linear matrices from its nonlinear equations `w` (module documentation). `w`
/// should carry the elastic contact; for the rigid contact it gives the Jacobian of the rigid
/// equations, whose closed form is `vehicle::linear` (`tests/dynamics.rs` holds the two
/// against each other by its own differences).
pub fn elastic_wheelset_matrices(w: &WheelsetModel<'_>) -> Result<WheelsetMatrices, DynamicsError> {
    let [v1, v2] = SPEEDS_M_S;
    let (j1, j2) = (jacobian(w, v1)?, jacobian(w, v2)?);
    let mut out = WheelsetMatrices {
        mass: [[0.0; 2]; 2],
        creep_damping: [[0.0; 2]; 2],
        gyroscopic: [[0.0; 2]; 2],
        stiffness: [[0.0; 2]; 2],
    };
    for r in 0..2 {
        for c in 0..2 {
            out.stiffness[r][c] = 0.5 * (j1[r][c] + j2[r][c]);
            let (d1, d2) = (j1[r][c + 2], j2[r][c + 2]);
            let g = (v2 * d2 - v1 * d1) / (v2 * v2 - v1 * v1);
            out.gyroscopic[r][c] = g;
            out.creep_damping[r][c] = v1 * d1 - v1 * v1 * g;
        }
    }
    let centre = w.equations(
        &WheelsetMotion::default(),
        v1,
        &mut WheelsetCache::default(),
    )?;
    out.mass = [[centre.mass[0], 0.0], [0.0, centre.mass[1]]];
    if out
        .stiffness
        .iter()
        .chain(&out.creep_damping)
        .chain(&out.gyroscopic)
        .flatten()
        .any(|x| !x.is_finite())
    {
        return Err(DynamicsError::Balance(
            "the linearisation at the centred state is not finite",
        ));
    }
    Ok(out)
}
