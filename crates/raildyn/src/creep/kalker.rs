//! Kalker's linear creep coefficients C11, C22, C23, C33 and the f-coefficients.
//!
//! Interpolation as CONTACT's `linrol` does it: linear in `g = min(a/b, b/a)` between the table
//! rows of the right branch (a ≤ b or a ≥ b), then over Poisson's ratio by the quadratic through
//! ν = 0, 0.25, 0.5 in `1/C`. Below g = 0.1 the slender-ellipse asymptotes of
//! `contact-mechanics.md` give C11, C22, C23. For C33 raildyn has no published asymptote at hand
//! and extends the table's own trend from its edge (docs/model.md §12.5): `g·C33` held at its
//! g = 0.1 value where a/b < 0.1 (the rows give g·C33 = 0.642, 0.692, 0.747 at g = 0.1, 0.2, 0.3,
//! ν = 0: C33 grows as 1/g), C33 held where b/a < 0.1 (0.795, 0.828, 0.868: nearly flat); such
//! values are flagged ([`KalkerCoefficients::c33_extrapolated`]).
//!
//! `f11 = G·a·b·C11`, `f22 = G·a·b·C22`, `f23 = G·(ab)^1.5·C23`, `f33 = G·(ab)²·C33`; the paper's
//! C11 … C33 are these f's.

use super::kalker_table::{A_OVER_B, B_OVER_A};
use super::{CreepError, positive};
use crate::invalid::InvalidInput;
use serde::Serialize;
use std::f64::consts::PI;

/// Below this `g = min(a/b, b/a)` the table ends and the asymptotes take over.
pub const TABLE_G_MIN: f64 = 0.1;

/// Kalker's dimensionless coefficients.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct KalkerCoefficients {
    /// C11 (longitudinal).
    pub c11: f64,
    /// C22 (lateral).
    pub c22: f64,
    /// C23 (lateral/spin).
    pub c23: f64,
    /// C33 (spin); outside the table (a/b < 0.1 or > 10) extended from its edge (module doc).
    pub c33: f64,
    /// Whether C33 lies outside Kalker's table, extended from its edge.
    pub c33_extrapolated: bool,
}

/// Kalker's f-coefficients of one contact (per wheel).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CreepCoefficients {
    /// f11, N.
    pub f11_n: f64,
    /// f22, N.
    pub f22_n: f64,
    /// f23, N·m.
    pub f23_n_m: f64,
    /// f33, N·m².
    pub f33_n_m2: f64,
}

impl CreepCoefficients {
    /// From the ellipse semi-axes (m), shear modulus `G` (Pa) and Kalker's C's.
    pub fn from_kalker(
        a_m: f64,
        b_m: f64,
        shear_modulus_pa: f64,
        c: &KalkerCoefficients,
    ) -> Result<Self, CreepError> {
        let ab = a_m * b_m;
        let c33 = c.c33;
        Ok(Self {
            f11_n: shear_modulus_pa * ab * c.c11,
            f22_n: shear_modulus_pa * ab * c.c22,
            // (ab)^{3/2} as ab·√(ab): a square root instead of `powf` (within an ulp).
            f23_n_m: shear_modulus_pa * (ab * ab.sqrt()) * c.c23,
            f33_n_m2: shear_modulus_pa * ab * ab * c33,
        })
    }

    /// The coefficients must be finite and non-negative.
    pub fn check(&self) -> Result<(), CreepError> {
        for (name, v) in [
            ("f11_n", self.f11_n),
            ("f22_n", self.f22_n),
            ("f23_n_m", self.f23_n_m),
            ("f33_n_m2", self.f33_n_m2),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(CreepError::Invalid(InvalidInput::new(
                    name,
                    v,
                    "must be finite and non-negative",
                )));
            }
        }
        Ok(())
    }
}

/// Shear modulus `G = E/(2(1 + ν))`, Pa.
pub fn shear_modulus(youngs_modulus_pa: f64, poisson_ratio: f64) -> f64 {
    youngs_modulus_pa / (2.0 * (1.0 + poisson_ratio))
}

/// Kalker's coefficients for the semi-axis ratio `a/b` (a rolling) and Poisson's ratio `ν`.
pub fn kalker_coefficients(a_over_b: f64, nu: f64) -> Result<KalkerCoefficients, CreepError> {
    positive("a_over_b", a_over_b)?;
    if !(0.0..0.5).contains(&nu) {
        return Err(CreepError::Invalid(InvalidInput::new(
            "poisson_ratio",
            nu,
            "must lie in [0, 0.5)",
        )));
    }
    let (g, table) = if a_over_b <= 1.0 {
        (a_over_b, &A_OVER_B)
    } else {
        (1.0 / a_over_b, &B_OVER_A)
    };
    if g < TABLE_G_MIN {
        let (c11, c22, c23) = if a_over_b <= 1.0 {
            asymptote_a_short(g, nu)
        } else {
            asymptote_a_long(g, nu)
        };
        let edge = table_at(table, TABLE_G_MIN, nu)[3];
        let c33 = if a_over_b <= 1.0 {
            edge * TABLE_G_MIN / g
        } else {
            edge
        };
        return Ok(KalkerCoefficients {
            c11,
            c22,
            c23,
            c33,
            c33_extrapolated: true,
        });
    }
    let c = table_at(table, g, nu);
    Ok(KalkerCoefficients {
        c11: c[0],
        c22: c[1],
        c23: c[2],
        c33: c[3],
        c33_extrapolated: false,
    })
}

/// The table's [C11, C22, C23, C33] at `g` (0.1 ≤ g ≤ 1) and ν.
fn table_at(table: &[[[f64; 3]; 4]; 10], g: f64, nu: f64) -> [f64; 4] {
    // Rows at g = 0.1·(i + 1); interpolate linearly between rows i and i + 1.
    // g > 0: the cast is the floor.
    let i = (((10.0 * g) as usize).clamp(1, 9)) - 1;
    let fac = 10.0 * g - (i + 1) as f64;
    let mut c = [0.0; 4];
    for (k, ck) in c.iter_mut().enumerate() {
        let at_nu = |j: usize| (1.0 - fac) * table[i][k][j] + fac * table[i + 1][k][j];
        // Quadratic in 1/C through ν = 0, 0.25, 0.5 (Lagrange).
        let inv = 8.0 * (nu - 0.25) * (nu - 0.5) / at_nu(0) - 16.0 * nu * (nu - 0.5) / at_nu(1)
            + 8.0 * nu * (nu - 0.25) / at_nu(2);
        *ck = 1.0 / inv;
    }
    c
}

/// Slender ellipse with the rolling semi-axis short, `g = a/b → 0`.
fn asymptote_a_short(g: f64, nu: f64) -> (f64, f64, f64) {
    let c11 = PI * PI / (4.0 * (1.0 - nu));
    let c22 = PI * PI / 4.0;
    let c23 = PI * g.sqrt() / (3.0 * (1.0 - nu)) * (1.0 + nu * ((16.0 / g).ln() - 5.0));
    (c11, c22, c23)
}

/// Slender ellipse with the rolling semi-axis long, `g = b/a → 0`, `Λ = ln(16/g²)`.
fn asymptote_a_long(g: f64, nu: f64) -> (f64, f64, f64) {
    let lam = (16.0 / (g * g)).ln();
    let k = 3.0 - 4.0f64.ln();
    let c11 = 2.0 * PI / ((lam - 2.0 * nu) * g) * (1.0 + k / (lam - 2.0 * nu));
    let den = (1.0 - nu) * lam + 2.0 * nu;
    let c22 = 2.0 * PI / g * (1.0 + (1.0 - nu) * k / den) / den;
    let c23 = 2.0 * PI / (3.0 * g.powf(1.5) * ((1.0 - nu) * lam - 2.0 + 4.0 * nu));
    (c11, c22, c23)
}
