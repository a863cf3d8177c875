//! Polach's creep-force law (Polach 1999, *A fast wheel–rail forces calculation computer code*;
//! Polach 2005 for the reduction factors `kA`, `kS` and the slip-velocity-dependent friction).
//!
//! With the resultant creepage including spin `s_C = √(ξ² + s_yC²)`, `s_yC = η + φ·a` when that
//! is larger in magnitude than η and `s_yC = η` otherwise, and the Kalker-weighted stiffness
//! `c = √((f11·ξ/s)² + (f22·η/s)²)` (N, `s = √(ξ² + η²)`; `c = (8/3)·C·a²·b` of Polach's `C`):
//!
//! - gradient of tangential stress `ε = π·c·s_C/(4·Q·μ)` (Polach's `ε = (2/3)·C·π·a²·b·s/(Qμ)`);
//! - `F = (2Qμ/π)·(kA·ε/(1 + (kA·ε)²) + atan(kS·ε))`, `Fx = −F·ξ/s_C`, `Fy = −F·η/s_C + F_yS`;
//! - spin: `ε_M = 8·f23·|s_yC|/(3·K_S·Q·μ·a)`, `K_S = 1 + 6.3·(1 − e^(−a/b))`,
//!   `δ = (ε_M² − 1)/(ε_M² + 1)`, `M = (1 − δ²)^(3/2)/3 − ε_M·(δ³/3 − δ²/2 + 1/6)`,
//!   `F_yS = −(9/16)·a·Q·μ·K_S·M·φ/s_C`;
//! - friction falling with slip velocity `w = V·s_C`: `μ = μ0·((1 − A)·e^(−B·w) + A)`.
//!
//! Signs are chosen so that the law reduces to Kalker's `Fx = −f11·ξ`, `Fy = −f22·η − f23·φ` at
//! small pure creepages (the spin term then tends to `−f23·φ·|s_yC|/s_C`). Polach gives no spin
//! moment; raildyn returns Kalker's linear `Mz` scaled by the saturation ratio `|F|/|F_lin|` of the
//! tangential force. With `kA = kS = 1` (the original law) the initial slope is Kalker's; with
//! reduction factors it is `(kA + kS)/2` of it, by design. The spin term is Polach's approximation:
//! where the resultant would exceed `μN` it is scaled down to `μN` (docs/VALIDATION.md says how
//! often and by how much).

use super::linear::linear_forces;
use super::{CreepError, CreepForces, CreepInput, CreepLaw};
use crate::invalid::InvalidInput;
use std::f64::consts::PI;

/// Polach's law with its parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Polach {
    /// `kA`, reduction factor in the area of adhesion (0 < kS ≤ kA ≤ 1).
    pub ka: f64,
    /// `kS`, reduction factor in the area of slip.
    pub ks: f64,
    /// `A = μ∞/μ0`, ratio of the friction at infinite slip velocity to the static one (1: constant).
    pub friction_ratio: f64,
    /// `B`, exponential decrease of friction with slip velocity, s/m.
    pub friction_decay_s_m: f64,
}

impl Default for Polach {
    /// The original law: `kA = kS = 1`, constant friction.
    fn default() -> Self {
        Self {
            ka: 1.0,
            ks: 1.0,
            friction_ratio: 1.0,
            friction_decay_s_m: 0.0,
        }
    }
}

impl Polach {
    /// Validated parameters.
    pub fn new(
        ka: f64,
        ks: f64,
        friction_ratio: f64,
        friction_decay_s_m: f64,
    ) -> Result<Self, CreepError> {
        let bad =
            |name, value, rule| Err(CreepError::Invalid(InvalidInput::new(name, value, rule)));
        if !(ka.is_finite() && ka > 0.0 && ka <= 1.0) {
            return bad("polach_ka", ka, "must lie in (0, 1]");
        }
        if !(ks.is_finite() && ks > 0.0 && ks <= ka) {
            return bad(
                "polach_ks",
                ks,
                "must lie in (0, kA]: with kS > kA the force can exceed μN",
            );
        }
        if !(friction_ratio.is_finite() && friction_ratio > 0.0 && friction_ratio <= 1.0) {
            return bad(
                "polach_friction_ratio",
                friction_ratio,
                "must lie in (0, 1]",
            );
        }
        if !(friction_decay_s_m.is_finite() && friction_decay_s_m >= 0.0) {
            return bad(
                "polach_friction_decay_s_m",
                friction_decay_s_m,
                "must be finite and non-negative",
            );
        }
        Ok(Self {
            ka,
            ks,
            friction_ratio,
            friction_decay_s_m,
        })
    }
}

impl CreepLaw for Polach {
    fn forces(&self, i: &CreepInput) -> CreepForces {
        let c = &i.coefficients;
        let (q, a, b) = (i.normal_load_n, i.a_m, i.b_m);
        let (xi, eta, phi) = (i.xi, i.eta, i.phi_per_m);
        let with_spin = eta + phi * a;
        let s_yc = if with_spin.abs() > eta.abs() {
            with_spin
        } else {
            eta
        };
        // sqrt of the sum of squares: f64::hypot costs ~20 ns here and the creepages cannot
        // overflow.
        let s_c = (xi * xi + s_yc * s_yc).sqrt();
        if s_c == 0.0 {
            return CreepForces::default();
        }
        let mu = i.friction
            * ((1.0 - self.friction_ratio)
                * (-self.friction_decay_s_m * i.speed_m_s.abs() * s_c).exp()
                + self.friction_ratio);
        let s = xi.hypot(eta);
        let stiffness = if s > 0.0 {
            (c.f11_n * xi / s).hypot(c.f22_n * eta / s)
        } else {
            c.f22_n
        };
        let eps = PI * stiffness * s_c / (4.0 * q * mu);
        let (ea, es) = (self.ka * eps, self.ks * eps);
        let f = 2.0 * q * mu / PI * (ea / (1.0 + ea * ea) + es.atan());
        let k_s = 1.0 + 6.3 * (1.0 - (-a / b).exp());
        let eps_m = 8.0 * c.f23_n_m * s_yc.abs() / (3.0 * k_s * q * mu * a);
        let delta = (eps_m * eps_m - 1.0) / (eps_m * eps_m + 1.0);
        let w = (1.0 - delta * delta).max(0.0);
        let m = w * w.sqrt() / 3.0
            - eps_m * (delta * delta * delta / 3.0 - delta * delta / 2.0 + 1.0 / 6.0);
        let fy_spin = -(9.0 / 16.0) * a * q * mu * k_s * m * phi / s_c;
        let mut fx = -f * xi / s_c;
        let mut fy = -f * eta / s_c + fy_spin;
        let limit = mu * q;
        let mut total = (fx * fx + fy * fy).sqrt();
        if total > limit {
            fx *= limit / total;
            fy *= limit / total;
            total = limit;
        }
        let lin = linear_forces(i);
        let lin_t = (lin.fx_n * lin.fx_n + lin.fy_n * lin.fy_n).sqrt();
        let mz = if lin_t > 0.0 {
            lin.mz_n_m * total / lin_t
        } else {
            lin.mz_n_m
        };
        CreepForces {
            fx_n: fx,
            fy_n: fy,
            mz_n_m: mz,
        }
    }

    fn name(&self) -> &'static str {
        "polach"
    }
}
