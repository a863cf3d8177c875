//! The cube root, for the Hertz ellipse's semi-axes (`creep::hertz`), whose two cube roots per
//! contact patch and creep evaluation were 7 % of a wheelset's time-domain run: `f64::cbrt`
//! links the correctly rounded cube root of `compiler_builtins` (about 150 instructions a
//! call). Written here because no crate offers a faster one: within 1 ulp of `f64::cbrt`
//! (tested), in about a fifth of the instructions.
//!
//! For normal positive `x`: a first estimate from the exponent's third (the bits of `x`
//! divided by three, plus the bias's two thirds: within 3.2 %), two of Halley's steps on
//! `y³ − x` (`y ← y·(y³ + 2x)/(2y³ + x)`, each cubing the error: 3e-2 → 1e-5 → 1e-15), and a
//! last step from the estimate cut to 22 bits of mantissa, so that `t²` carries no rounding,
//! `t ← t + t·(x/t² − t)/(2t + x/t²)`, which rounds within 1 ulp. Zero, negative, subnormal,
//! infinite and NaN arguments go to `f64::cbrt`.

/// `∛x`, within 1 ulp of `f64::cbrt` (module documentation).
#[inline]
pub fn cube_root(x: f64) -> f64 {
    if !(f64::MIN_POSITIVE..=f64::MAX).contains(&x) {
        return x.cbrt();
    }
    // 0x2A9F_7893_0000_0000 ≈ (2/3)·(1023 << 52), the bias's two thirds, less a shift that
    // centres the estimate's error.
    let mut y = f64::from_bits(x.to_bits() / 3 + 0x2A9F_7893_0000_0000);
    for _ in 0..2 {
        let y3 = y * y * y;
        y *= (y3 + 2.0 * x) / (2.0 * y3 + x);
    }
    let t = f64::from_bits((y.to_bits() + 0x8000_0000) & 0xFFFF_FFFF_C000_0000);
    let r = x / (t * t);
    t + t * ((r - t) / (t + t + r))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Within 1 ulp of the correctly rounded `f64::cbrt` over 1e-300 … 1e300 and near 1,
    /// exact on perfect cubes, and `f64::cbrt`'s answer for the special values.
    #[test]
    fn within_one_ulp_of_the_correctly_rounded_root() {
        let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
        for i in 0..200_000 {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            let u = (state >> 11) as f64 / (1u64 << 53) as f64;
            let x = if i % 2 == 0 {
                10f64.powf(600.0 * u - 300.0)
            } else {
                1.0 + 1e-3 * u
            };
            let ulps = (cube_root(x).to_bits() as i64 - x.cbrt().to_bits() as i64).abs();
            assert!(ulps <= 1, "{x}: {} against {}", cube_root(x), x.cbrt());
        }
        for k in 1..=1000 {
            let c = k as f64;
            assert_eq!(cube_root(c * c * c), c);
        }
        assert_eq!(cube_root(0.0), 0.0);
        assert_eq!(cube_root(-8.0), -2.0);
        assert_eq!(cube_root(f64::INFINITY), f64::INFINITY);
        assert!(cube_root(f64::NAN).is_nan());
        assert_eq!(cube_root(1e-310), 1e-310f64.cbrt());
    }
}
