//! Hertz's strip stiffness for the semi-Hertzian strip method of the elastic contact
//! (docs/model.md §12.1): the normal load per unit width and unit interpenetration of a strip of
//! a contact whose relative curvatures are A (rolling) and B (lateral).
//!
//! Hertz's `N = K(A, B)·δ^{3/2}` over the interpenetration `h(S) = δ − B·S²` of constant
//! curvatures, `∫h dS = (4/3)·δ^{3/2}/√B`, is reproduced by `dN = c·h·dS` with
//! `c = (3/4)·K(A, B)·√B`. Scaling both curvatures by λ scales K by `λ^{−1/2}`, so that c depends
//! on the ratio `r = B/A` alone: `c(r) = (3/4)·K(1, r)·√r`.

use crate::contact::ContactError;

/// The lateral relative curvature of a strip is taken no smaller than this times its rolling
/// one (conformal contact): the strip stiffness `c(r)` falls only logarithmically as `r → 0`
/// (the line contact), 2.5e10 at r = 1e-4 against 4.0e10 N/m² at r = 1e-2 for steel.
pub const MIN_CURVATURE_RATIO: f64 = 1e-2;

/// The table's octaves of r: from 2^OCTAVE_MIN (below [`MIN_CURVATURE_RATIO`]) to 2^OCTAVE_MAX.
const OCTAVE_MIN: i64 = -7;
const OCTAVE_MAX: i64 = 14;
/// Nodes per octave, as a power of two (the leading mantissa bits index them).
const SUB_BITS: u32 = 5;
const SUB: usize = 1 << SUB_BITS;
const NODES: usize = (OCTAVE_MAX - OCTAVE_MIN) as usize * SUB + 1;

/// `c(r)` (N/m²) for one material, tabulated at `r = 2^e·(1 + j/32)` and interpolated linearly
/// in r between nodes (relative spacing ≤ 3 %, interpolation error ≈ 1e-4). The node is found
/// from the bits of r (exponent and leading mantissa bits): no logarithm per strip.
#[derive(Debug, Clone, PartialEq)]
pub struct StripStiffness {
    c: Vec<f64>,
}

/// The node of r at or below it and the fraction to the next (r within the table's range).
#[inline(always)]
fn node(r: f64) -> (usize, f64) {
    let bits = r.to_bits();
    let exponent = ((bits >> 52) & 0x7ff) as i64 - 1023;
    let mantissa = bits & ((1u64 << 52) - 1);
    let sub = (mantissa >> (52 - SUB_BITS)) as usize;
    let rest = mantissa & ((1u64 << (52 - SUB_BITS)) - 1);
    let frac = rest as f64 * (1.0 / (1u64 << (52 - SUB_BITS)) as f64);
    ((exponent - OCTAVE_MIN) as usize * SUB + sub, frac)
}

/// The r of node i.
fn node_r(i: usize) -> f64 {
    let (octave, sub) = (i / SUB, i % SUB);
    2f64.powi((octave as i64 + OCTAVE_MIN) as i32) * (1.0 + sub as f64 / SUB as f64)
}

impl StripStiffness {
    /// The table from `k(r)`, Hertz's K for the curvatures (1, r) of the material
    /// (`creep::hertz` gives it: `k(r) = 1/δ1^{3/2}` with δ1 the approach under 1 N).
    pub fn new(mut k: impl FnMut(f64) -> Result<f64, String>) -> Result<Self, ContactError> {
        let c = (0..NODES)
            .map(|i| {
                let r = node_r(i);
                let kk = k(r).map_err(|message| ContactError::Profile {
                    key: "creep",
                    message,
                })?;
                let c = 0.75 * kk * r.sqrt();
                if c.is_finite() && c > 0.0 {
                    Ok(c)
                } else {
                    Err(ContactError::Profile {
                        key: "creep",
                        message: format!("Hertz's strip stiffness at B/A = {r} is {c}"),
                    })
                }
            })
            .collect::<Result<Vec<_>, ContactError>>()?;
        Ok(Self { c })
    }

    /// `c` for the relative curvatures `a` (rolling, positive) and `b` (lateral), 1/m, N/m²; b
    /// is taken no smaller than [`MIN_CURVATURE_RATIO`]·a, r no larger than the table's end.
    #[inline]
    pub fn at(&self, a: f64, b: f64) -> f64 {
        let r_max = 2f64.powi(OCTAVE_MAX as i32) * (1.0 - 1e-12);
        let r = (b / a).max(MIN_CURVATURE_RATIO).min(r_max);
        let (i, f) = node(r);
        let i = i.min(NODES - 2);
        self.c[i] + f * (self.c[i + 1] - self.c[i])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nodes_are_found_from_the_bits() {
        for i in [0, 1, 31, 32, 33, 400, NODES - 2] {
            let r = node_r(i);
            assert_eq!(node(r), (i, 0.0), "{i}");
            let (j, f) = node(r * (1.0 + 0.5 / (SUB as f64 + i as f64 % SUB as f64)));
            assert_eq!(j, i);
            assert!(f > 0.0 && f < 1.0);
        }
        assert!(node_r(0) < MIN_CURVATURE_RATIO && node_r(NODES - 1) > 1e4);
    }

    /// Between nodes the interpolation is within 2e-4 of c itself (steel).
    #[test]
    fn interpolation_follows_hertz() {
        let k = |r: f64| {
            crate::creep::hertz(1.0, r, 1.0, 2.1e11, 0.28)
                .map(|h| h.approach_m.powf(-1.5))
                .map_err(|e| e.to_string())
        };
        let s = StripStiffness::new(k).unwrap();
        for r in [0.0123, 0.1, 0.77, 1.0, 3.3, 47.0, 900.0] {
            let exact = 0.75 * k(r).unwrap() * f64::sqrt(r);
            let got = s.at(1.0, r);
            assert!((got - exact).abs() < 2e-4 * exact, "{r}: {got} vs {exact}");
            // Only the ratio matters.
            assert!((s.at(7.0, 7.0 * r) - got).abs() < 1e-9 * got);
        }
        // Below the floor, the floor.
        assert_eq!(s.at(1.0, 1e-5), s.at(1.0, MIN_CURVATURE_RATIO));
        assert_eq!(s.at(1.0, -3.0), s.at(1.0, MIN_CURVATURE_RATIO));
    }
}
