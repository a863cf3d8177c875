//! The Hertz contact ellipse (Johnson, *Contact Mechanics*, §4.2).
//!
//! The gap of the undeformed surfaces is `h = A·x² + B·y²` (x rolling, y lateral), `A`, `B` the
//! half sums of the principal relative curvatures. With `g = b/a ≤ 1` the ratio of the semi-axes
//! (short over long, the long one along the direction of the smaller curvature), `k² = 1 − g²`,
//!
//! `max(A, B)/min(A, B) = (E/g² − K)/(K − E) = (K − D)/(g²·D)`,  `D = (K − E)/k²`,
//!
//! `long = m·c`, `short = n·c`, `c = [3N(1 − ν²)/(2E(A + B))]^(1/3)`, `m = (2E(k)/(π·g²))^(1/3)`,
//! `n = m·g`; maximum pressure `p0 = 3N/(2π·a·b)`; normal approach `δ = p0·short·K/E*` with
//! `E* = E/(2(1 − ν²))` for two bodies of the same material, and contact stiffness
//! `dN/dδ = 3N/(2δ)`. The second form of the curvature ratio has no cancellation near `g = 1`.

use super::{CreepError, positive};
use crate::invalid::InvalidInput;
use crate::numerics::cube_root::cube_root;
use crate::numerics::elliptic::{Elliptic, complete_elliptic};
use serde::Serialize;
use std::f64::consts::PI;

/// A Hertz contact.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HertzContact {
    /// Semi-axis in the rolling direction, m.
    pub a_m: f64,
    /// Semi-axis across the rolling direction, m.
    pub b_m: f64,
    /// Maximum pressure `p0`, Pa.
    pub max_pressure_pa: f64,
    /// Normal approach of distant points `δ`, m.
    pub approach_m: f64,
    /// Contact stiffness `dN/dδ`, N/m.
    pub stiffness_n_m: f64,
    /// Hertz coefficients `m`, `n` of the long and short semi-axes.
    pub m: f64,
    /// See `m`.
    pub n: f64,
}

/// Nodes of the table of `ln g` against `x = ln(curvature ratio)`, uniform on `[0, X_MAX]`.
const TABLE_NODES: usize = 257;
/// Largest `ln(curvature ratio)` in the table (ratio 6.6e7); beyond it the direct solve is used.
const X_MAX: f64 = 18.0;

/// `(ln g, d ln g/dx)` at the table nodes, computed once by the direct solve.
fn table() -> &'static [(f64, f64)] {
    static TABLE: std::sync::OnceLock<Vec<(f64, f64)>> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        let h = X_MAX / (TABLE_NODES - 1) as f64;
        let ln_g = |x: f64| axis_ratio_direct(x.exp()).map_or(0.0, |(g, _)| g.ln());
        (0..TABLE_NODES)
            .map(|i| {
                let x = i as f64 * h;
                let d = 1e-4;
                let slope = if i == 0 {
                    (ln_g(d) - ln_g(0.0)) / d
                } else {
                    (ln_g(x + d) - ln_g(x - d)) / (2.0 * d)
                };
                (ln_g(x), slope)
            })
            .collect()
    })
}

/// Semi-axis ratio `g = short/long` for a curvature ratio `max/min ≥ 1`, with the integrals at it.
///
/// A cubic Hermite table of `ln g` against `ln ratio` gives `g` to about 1e-7; one Newton step
/// with the table's slope takes it to rounding, and the integrals there follow from those of
/// the table's `g` to first order.
pub fn axis_ratio(curvature_ratio: f64) -> Result<(f64, Elliptic), CreepError> {
    let x = curvature_ratio.ln();
    if !(curvature_ratio.is_finite() && curvature_ratio >= 1.0) || x >= X_MAX {
        return axis_ratio_direct(curvature_ratio);
    }
    let t = table();
    let h = X_MAX / (TABLE_NODES - 1) as f64;
    let i = ((x / h) as usize).min(TABLE_NODES - 2);
    let s = x / h - i as f64;
    let (y0, d0) = t[i];
    let (y1, d1) = t[i + 1];
    let (s2, s3) = (s * s, s * s * s);
    let ln_g = (2.0 * s3 - 3.0 * s2 + 1.0) * y0
        + (s3 - 2.0 * s2 + s) * h * d0
        + (-2.0 * s3 + 3.0 * s2) * y1
        + (s3 - s2) * h * d1;
    let slope = ((6.0 * s2 - 6.0 * s) * (y0 - y1) / h
        + (3.0 * s2 - 4.0 * s + 1.0) * d0
        + (3.0 * s2 - 2.0 * s) * d1)
        .min(-1e-12);
    let g0 = ln_g.exp().min(1.0);
    let fail = || {
        CreepError::Invalid(InvalidInput::new(
            "curvature_ratio",
            curvature_ratio,
            "internal: elliptic integrals failed",
        ))
    };
    let el0 = complete_elliptic(g0).ok_or_else(fail)?;
    if g0 >= 1.0 {
        return Ok((1.0, el0));
    }
    let residual = ((el0.k - el0.d) / (g0 * g0 * el0.d)).ln() - x;
    let g = (ln_g - residual * slope).exp().min(1.0);
    // The integrals at g from those at g0, to first order in Δg (about 1e-7 of g, the
    // table's error: the second order is below 1e-13 of them), with
    // dK/dg = −(K − D)/g, dE/dg = g·D and dD/dg = (g·D − (K − D)/g)/k² (from
    // dK/dk = k(K − D)/k'², dE/dk = −k·D, dk/dg = −g/k, k' = g). The last one cancels as
    // k → 0, losing about ε/k² of the derivative term: below k² = 1e-4 (g above 0.99995; a
    // conservative choice of raildyn's — there the loss is 2e-12 of a term that is itself
    // about Δg/g = 1e-7 of D), the integrals are evaluated again.
    let k2 = (1.0 - g0) * (1.0 + g0);
    if k2 < 1e-4 {
        let el = complete_elliptic(g).ok_or_else(fail)?;
        return Ok((g, el));
    }
    let dg = g - g0;
    let dk = -(el0.k - el0.d) / g0;
    let el = Elliptic {
        k: el0.k + dk * dg,
        e: el0.e + g0 * el0.d * dg,
        d: el0.d + (g0 * el0.d + dk) / k2 * dg,
    };
    Ok((g, el))
}

/// The direct solve of [`axis_ratio`] (a secant in ln g, bracketed fallback).
fn axis_ratio_direct(curvature_ratio: f64) -> Result<(f64, Elliptic), CreepError> {
    if !(curvature_ratio.is_finite() && curvature_ratio >= 1.0) {
        return Err(CreepError::Invalid(InvalidInput::new(
            "curvature_ratio",
            curvature_ratio,
            "must be finite and at least 1",
        )));
    }
    let ratio_at = |g: f64| -> Option<(f64, Elliptic)> {
        let el = complete_elliptic(g)?;
        Some(((el.k - el.d) / (g * g * el.d), el))
    };
    if curvature_ratio == 1.0 {
        return complete_elliptic(1.0).map(|el| (1.0, el)).ok_or_else(|| {
            CreepError::Invalid(InvalidInput::new(
                "curvature_ratio",
                curvature_ratio,
                "internal: elliptic integrals failed",
            ))
        });
    }
    // Secant in x = ln g on ln(ratio(g)) − ln(target), started at g ≈ ratio^(−2/3) (within a few
    // per cent over the whole range); it converges in a handful of steps. ratio(g) falls
    // monotonically from ∞ at g → 0 to 1 at g = 1, so a bracketed Illinois iteration is the
    // fallback should the secant leave (−700, 0].
    let target = curvature_ratio.ln();
    // ln of the ratio carries rounding of a few ulp of its magnitude.
    let tol = 4.0 * f64::EPSILON * target.max(1.0);
    let f = |x: f64| ratio_at(x.exp()).map(|(r, el)| (r.ln() - target, el));
    let mut x0 = -(2.0 / 3.0) * target;
    let mut x1 = x0 - 0.01;
    if let (Some((mut f0, _)), Some((mut f1, mut el1))) = (f(x0), f(x1)) {
        for _ in 0..30 {
            if f1.abs() < tol {
                return Ok((x1.exp(), el1));
            }
            let denom = f1 - f0;
            if denom == 0.0 || !denom.is_finite() {
                break;
            }
            let x2 = x1 - f1 * (x1 - x0) / denom;
            if !(x2 > -700.0 && x2 <= 0.0) {
                break;
            }
            let Some((f2, el2)) = f(x2) else { break };
            if (x2 - x1).abs() < tol {
                return Ok((x2.exp(), el2));
            }
            (x0, f0, x1, f1, el1) = (x1, f1, x2, f2, el2);
        }
    }
    illinois(&f, target, tol, curvature_ratio)
}

/// [`axis_ratio_direct`]'s fallback: a bracketed Illinois iteration in x = ln g on
/// `f(x) = ln ratio(eˣ) − target` (`target` = ln `curvature_ratio`), to `tol`.
fn illinois(
    f: &dyn Fn(f64) -> Option<(f64, Elliptic)>,
    target: f64,
    tol: f64,
    curvature_ratio: f64,
) -> Result<(f64, Elliptic), CreepError> {
    let (mut x_hi, mut f_hi) = (0.0f64, -target); // g = 1: ln ratio = 0
    let mut x_lo = -(2.0 / 3.0) * target - 0.5;
    let mut f_lo = f(x_lo).map(|v| v.0).unwrap_or(f64::NAN);
    let mut guard = 0;
    while f_lo.is_nan() || f_lo <= 0.0 {
        x_lo -= 2.0;
        f_lo = f(x_lo).map(|v| v.0).unwrap_or(f64::NAN);
        guard += 1;
        if guard > 30 || x_lo < -700.0 {
            return Err(CreepError::Invalid(InvalidInput::new(
                "curvature_ratio",
                curvature_ratio,
                "too large: the contact ellipse degenerates",
            )));
        }
    }
    let mut side = 0i8;
    for _ in 0..100 {
        let x = (x_lo * f_hi - x_hi * f_lo) / (f_hi - f_lo);
        let (fx, el) = f(x).ok_or_else(|| {
            CreepError::Invalid(InvalidInput::new(
                "curvature_ratio",
                curvature_ratio,
                "internal: elliptic integrals failed",
            ))
        })?;
        if fx.abs() < tol || (x_hi - x_lo).abs() < tol {
            return Ok((x.exp(), el));
        }
        if fx > 0.0 {
            x_lo = x;
            f_lo = fx;
            if side == 1 {
                f_hi *= 0.5;
            }
            side = 1;
        } else {
            x_hi = x;
            f_hi = fx;
            if side == -1 {
                f_lo *= 0.5;
            }
            side = -1;
        }
    }
    Err(CreepError::Invalid(InvalidInput::new(
        "curvature_ratio",
        curvature_ratio,
        "internal: the semi-axis ratio did not converge",
    )))
}

/// Hertz solution for curvature half-sums `A` (rolling) and `B` (lateral) in 1/m, normal load
/// `N` in N, Young's modulus `E` in Pa and Poisson's ratio `ν` (both bodies alike).
pub fn hertz(
    a_per_m: f64,
    b_per_m: f64,
    normal_load_n: f64,
    youngs_modulus_pa: f64,
    poisson_ratio: f64,
) -> Result<HertzContact, CreepError> {
    for (name, v) in [("A", a_per_m), ("B", b_per_m)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(CreepError::Invalid(InvalidInput::new(
                name,
                v,
                "the relative curvature must be positive (convex): no Hertz contact otherwise",
            )));
        }
    }
    positive("normal_load_n", normal_load_n)?;
    positive("youngs_modulus_pa", youngs_modulus_pa)?;
    if !(0.0..0.5).contains(&poisson_ratio) {
        return Err(CreepError::Invalid(InvalidInput::new(
            "poisson_ratio",
            poisson_ratio,
            "must lie in [0, 0.5)",
        )));
    }
    let (small, large) = if a_per_m <= b_per_m {
        (a_per_m, b_per_m)
    } else {
        (b_per_m, a_per_m)
    };
    let (g, el) = axis_ratio(large / small)?;
    let m = cube_root(2.0 * el.e / (PI * g * g));
    let n = m * g;
    let nu2 = 1.0 - poisson_ratio * poisson_ratio;
    let c = cube_root(3.0 * normal_load_n * nu2 / (2.0 * youngs_modulus_pa * (a_per_m + b_per_m)));
    let (long, short) = (m * c, n * c);
    // The long semi-axis lies along the direction of the smaller curvature.
    let (a, b) = if a_per_m <= b_per_m {
        (long, short)
    } else {
        (short, long)
    };
    // Hertz's half-space holds for a contact small against the bodies' radii: a semi-axis as
    // long as the radius across it (a·A or b·B of 1: at 83 kN on the paper's wheel a·A is
    // 0.007, 1 needs about 2e11 N) is no contact this theory describes, and its creep
    // coefficients would overflow.
    if !(a * a_per_m < 1.0 && b * b_per_m < 1.0) {
        return Err(CreepError::Invalid(InvalidInput::new(
            "normal_load_n",
            normal_load_n,
            "gives a contact ellipse as large as the bodies' radii of curvature: Hertz's theory needs it small against them",
        )));
    }
    let p0 = 3.0 * normal_load_n / (2.0 * PI * a * b);
    let e_star = youngs_modulus_pa / (2.0 * nu2);
    let approach = p0 * short * el.k / e_star;
    Ok(HertzContact {
        a_m: a,
        b_m: b,
        max_pressure_pa: p0,
        approach_m: approach,
        stiffness_n_m: 1.5 * normal_load_n / approach,
        m,
        n,
    })
}

/// The Hertz contact whose normal approach is `approach_m` (m): the load that gives it and the
/// ellipse under that load. The approach grows as `N^{2/3}` (`δ = p0·b·K(e)/E*` with `p0 ∝ N/c²`,
/// `c ∝ N^{1/3}`), so `N = (δ/δ1)^{3/2}` N with `δ1` the approach under 1 N, and the semi-axes
/// scale as `N^{1/3}`. This is the elastic law of a contact patch whose interpenetration is
/// known (`contact::elastic`).
pub fn hertz_at_approach(
    a_per_m: f64,
    b_per_m: f64,
    approach_m: f64,
    youngs_modulus_pa: f64,
    poisson_ratio: f64,
) -> Result<HertzContact, CreepError> {
    positive("approach_m", approach_m)?;
    let unit = hertz(a_per_m, b_per_m, 1.0, youngs_modulus_pa, poisson_ratio)?;
    let n = (approach_m / unit.approach_m).powf(1.5);
    let s = cube_root(n);
    Ok(HertzContact {
        a_m: unit.a_m * s,
        b_m: unit.b_m * s,
        max_pressure_pa: unit.max_pressure_pa * s,
        approach_m,
        stiffness_n_m: 1.5 * n / approach_m,
        m: unit.m,
        n: unit.n,
    })
}

/// The normal load of a [`HertzContact`], N: `N = 2π·a·b·p0/3`.
impl HertzContact {
    /// The normal load that makes this ellipse and pressure, N.
    pub fn normal_load_n(&self) -> f64 {
        2.0 * PI * self.a_m * self.b_m * self.max_pressure_pa / 3.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_approach_gives_back_its_load() {
        // Hertz: δ ∝ N^{2/3}. The paper's centred contact (A = 1.081, B = 0.2125 1/m) under
        // 83 kN, and back from its approach.
        let h = hertz(1.081, 0.2125, 83_000.0, 2.1e11, 0.28).unwrap();
        let back = hertz_at_approach(1.081, 0.2125, h.approach_m, 2.1e11, 0.28).unwrap();
        assert!((back.normal_load_n() - 83_000.0).abs() < 1e-6 * 83_000.0);
        assert!((back.a_m - h.a_m).abs() < 1e-12 && (back.b_m - h.b_m).abs() < 1e-12);
        assert!((h.normal_load_n() - 83_000.0).abs() < 1e-6 * 83_000.0);
        // Twice the approach: 2^{3/2} times the load.
        let twice = hertz_at_approach(1.081, 0.2125, 2.0 * h.approach_m, 2.1e11, 0.28).unwrap();
        assert!((twice.normal_load_n() / 83_000.0 - 2f64.powf(1.5)).abs() < 1e-9);
    }

    #[test]
    fn table_matches_the_direct_solve() {
        // The Hermite table with one Newton step agrees with the direct secant solve to 1e-12
        // over curvature ratios 1 … 6e7 (and falls back to it beyond), and so do the
        // integrals carried to its g to first order (K, E, D: 1e-12).
        for i in 0..4000 {
            let ratio = (i as f64 * 18.5 / 4000.0).exp();
            let (g, el) = axis_ratio(ratio).unwrap();
            let (gd, eld) = axis_ratio_direct(ratio).unwrap();
            assert!((g - gd).abs() < 1e-12 * gd, "ratio {ratio}: {g} vs {gd}");
            for (a, b) in [(el.k, eld.k), (el.e, eld.e), (el.d, eld.d)] {
                assert!((a - b).abs() < 1e-12 * b, "ratio {ratio}: {a} vs {b}");
            }
        }
    }
}
