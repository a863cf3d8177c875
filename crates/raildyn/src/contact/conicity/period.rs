//! EN 15302 Annex B without time marching: the period of the kinematic (Klingel) oscillation
//! `y'' = −Δr(y)/2` (the product `e0·r0` set to 1; it cancels from tan γe) as the exact
//! quadrature of its first integral over a piecewise-linear Δr.
//!
//! With the potential `S(y) = ∫ Δr/2 dy`, the motion keeps `y'²/2 + S(y) = C`; it swings
//! between the turning points `y_lo < y_hi` where `S = C`, and EN 15302's amplitude is half the
//! peak-to-peak excursion, `ŷ = (y_hi − y_lo)/2`, about the centre where Δr = 0 — not about the
//! track centre, which is where an asymmetric Δr (wheels of different diameter or profile)
//! differs. The turning points solve `S(y_lo + 2ŷ) = S(y_lo)`; the wavelength is
//! `λ = 2·∫ dy/√(2(C − S))` over `[y_lo, y_hi]` (both half-waves take the same path), and on
//! each linear piece `2(C − S)` is a quadratic `Q(u) = q0 + q1·u + q2·u²` whose `∫ du/√Q` has a
//! closed form (an arcsine for a rising piece, a logarithm for a falling one, a square root for
//! a flat one), written here in forms that lose no digits as the piece's slope goes to zero.

/// `∫ du/√Q` over `[ua, ub]` of `Q = q0 + q1·u + q2·u²`, given `Q(ua) = qa ≥ 0` and
/// `Q(ub) = qb ≥ 0` (computed by the caller from the potential, clamped at 0 at the turning
/// points) with `Q > 0` between; `whole` if `[ua, ub]` is the whole swing, both ends turning
/// points. `None` if it diverges (a separatrix: an infinite period).
pub(super) fn piece(
    q1: f64,
    q2: f64,
    ua: f64,
    ub: f64,
    qa: f64,
    qb: f64,
    whole: bool,
) -> Option<f64> {
    let du = ub - ua;
    if du <= 0.0 {
        return Some(0.0);
    }
    let (ra, rb) = (qa.max(0.0).sqrt(), qb.max(0.0).sqrt());
    if ra + rb == 0.0 {
        if whole {
            // The whole swing on one rising piece is half a harmonic period, π/√(−q2); on a
            // falling or flat one there is no swing.
            return (q2 < 0.0).then(|| std::f64::consts::PI / (-q2).sqrt());
        }
        // A sliver beside a turning point, Q zero at both ends to round-off: Q ≈ |Q'|·x there,
        // and ∫₀^Δu dx/√(|Q'|·x) = 2√(Δu/|Q'|).
        let slope = (q1 + q2 * (ua + ub)).abs();
        return (slope > 0.0).then(|| 2.0 * (du / slope).sqrt());
    }
    // Q' at the ends' mean: (Q(ub) − Q(ua))/Δu without the subtraction.
    let mean_slope = q1 + q2 * (ua + ub);
    // √Q(ub) − √Q(ua), without cancellation.
    let dr = du * mean_slope / (ra + rb);
    let (ya, yb) = (2.0 * q2 * ua + q1, 2.0 * q2 * ub + q1);
    let value = if q2 < 0.0 {
        // Rising Δr: θ(u) = atan2(Q'(u), 2√(−q2·Q)), ∫ = −Δθ/√(−q2).
        let s = (-q2).sqrt();
        let (xa, xb) = (2.0 * s * ra, 2.0 * s * rb);
        // Δθ = atan2(cross, dot), cross = xa·yb − ya·xb written in differences (no digits lost
        // as q2 → 0); past a right angle (dot < 0) the two angles' difference.
        let cross = xa * (2.0 * q2 * du) - ya * 2.0 * s * dr;
        let dot = xa * xb + ya * yb;
        if dot > 0.0 {
            -cross.atan2(dot) / s
        } else {
            -(yb.atan2(xb) - ya.atan2(xa)) / s
        }
    } else if q2 > 0.0 {
        // Falling Δr: ∫ = ln|z(ub)/z(ua)|/√q2, z = 2√(q2·Q) + Q'; the form with w = 2√(q2·Q) − Q'
        // (z·w = −D) where Q' < 0.
        let s = q2.sqrt();
        let ratio_m1 = if ya >= 0.0 && yb >= 0.0 {
            let za = 2.0 * s * ra + ya;
            (2.0 * s * dr + 2.0 * q2 * du) / za
        } else if ya <= 0.0 && yb <= 0.0 {
            // z_b/z_a = w_a/w_b.
            let wb = 2.0 * s * rb - yb;
            (-2.0 * s * dr + 2.0 * q2 * du) / wb
        } else {
            let z = |r: f64, y: f64| (2.0 * s * r + y).abs();
            let lr = (z(rb, yb) / z(ra, ya)).ln();
            return lr.is_finite().then_some(lr / s);
        };
        // ln(1 + x) with x ∝ s computed without cancellation: the digits survive q2 → 0.
        ratio_m1.ln_1p() / s
    } else if q1 != 0.0 {
        // Flat Δr: Q linear, ∫ = 2(√Qb − √Qa)/q1.
        2.0 * dr / q1
    } else {
        du / ra
    };
    (value.is_finite() && value >= 0.0).then_some(value)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Simpson's rule, for a piece with Q bounded away from 0.
    fn simpson(q0: f64, q1: f64, q2: f64, ua: f64, ub: f64) -> f64 {
        let n = 2000;
        let h = (ub - ua) / n as f64;
        let f = |u: f64| 1.0 / (q0 + q1 * u + q2 * u * u).sqrt();
        let mut s = f(ua) + f(ub);
        for i in 1..n {
            s += f(ua + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
        }
        s * h / 3.0
    }

    #[test]
    fn closed_forms_match_quadrature_for_rising_falling_and_flat_pieces() {
        for (q0, q1, q2) in [
            (1.0, 0.3, -0.2),
            (1.0, -0.3, -0.2),
            (1.0, 0.3, 0.2),
            (1.0, -0.3, 0.2),
            (1.0, 0.3, 1e-14),
            (1.0, -0.3, -1e-14),
            (2.0, 0.5, 0.0),
            (2.0, 0.0, 0.0),
        ] {
            let (ua, ub) = (0.1, 0.9);
            let q = |u: f64| q0 + q1 * u + q2 * u * u;
            let got = piece(q1, q2, ua, ub, q(ua), q(ub), false).unwrap();
            let want = simpson(q0, q1, q2, ua, ub);
            assert!(
                ((got - want) / want).abs() < 1e-10,
                "{q0} {q1} {q2}: {got} vs {want}"
            );
        }
    }

    #[test]
    fn a_whole_harmonic_swing_in_one_piece_is_half_its_period() {
        // Q = 1 − u² (q2 = −1): ∫_{−1}^{1} du/√(1 − u²) = π.
        let got = piece(0.0, -1.0, -1.0, 1.0, 0.0, 0.0, true).unwrap();
        assert!((got - std::f64::consts::PI).abs() < 1e-15, "{got}");
    }
}
