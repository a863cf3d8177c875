//! Equivalent conicity from a rolling-radius-difference function Δr(y), after EN 15302.
//!
//! Δr(y) = r(wheel toward which the wheelset moves) − r(other wheel), y positive toward the left
//! wheel (`WheelsetContact::delta_r_m`). Three methods:
//!
//! - **Annex B** (default): integrate the kinematic (Klingel) equation of a wheelset rolling
//!   without slip, `y'' = −Δr(y)/(2·e0·r0)` over the distance x, from `y = ŷ`, `y' = 0`, through
//!   one full period λ, and take `tan γe = e0·r0·(2π/λ)²` (Klingel's formula inverted). The
//!   product `e0·r0` cancels, so the result needs neither. An asymmetric Δr gives unequal
//!   half-waves; the period of the whole cycle is used.
//! - **Harmonic linearisation** (Annex C): `tan γe = (1/(π·ŷ))·∫₀^{2π} Δr(ŷ sin φ)/2 · sin φ dφ`.
//! - **Linear regression** (Annex C): least-squares slope of Δr/2 against y over `|y| ≤ ŷ`.
//!
//! Δr between the tabulated points is interpolated linearly; an amplitude whose motion leaves the
//! table is not extrapolated (`None`).

use std::f64::consts::PI;

/// Which method.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ConicityMethod {
    /// EN 15302 Annex B: integration of the kinematic equation and Klingel's formula.
    Integration,
    /// Annex C: harmonic linearisation.
    Harmonic,
    /// Annex C: linear regression.
    Regression,
}

/// A tabulated Δr(y), y ascending (m).
#[derive(Debug, Clone, PartialEq)]
pub struct DeltaR {
    y: Vec<f64>,
    dr: Vec<f64>,
}

/// Why a Δr table was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum DeltaRError {
    /// Too few points.
    #[error("a Δr table needs at least 3 points spanning y = 0, got {0}")]
    TooFew(usize),
    /// A value that is not finite.
    #[error("point {index}: y = {y}, Δr = {dr}: not finite")]
    NotFinite {
        /// Index of the point.
        index: usize,
        /// y, m.
        y: f64,
        /// Δr, m.
        dr: f64,
    },
    /// y not strictly ascending.
    #[error("point {index}: y = {y} m does not increase on the previous point")]
    NotAscending {
        /// Index of the point.
        index: usize,
        /// y, m.
        y: f64,
    },
    /// The table does not span y = 0.
    #[error("the table must span y = 0 (it runs from {from} to {to} m)")]
    NoCentre {
        /// First y, m.
        from: f64,
        /// Last y, m.
        to: f64,
    },
}

/// The range over which [`DeltaR::of_geometry`] samples a geometry by default, m: ±10 mm at
/// 0.05 mm, the range and step of the profile contact table (EN 15302 amplitudes go to 7.5 mm).
pub const GEOMETRY_RANGE_M: (f64, f64) = (0.010, 0.00005);

impl DeltaR {
    /// Δr of a contact geometry without yaw at `−y_max, …, y_max` by `step` (m); shifts the
    /// geometry refuses (beyond a tread's domain) are left out.
    pub fn of_geometry(
        geometry: &dyn super::ContactGeometry,
        y_max_m: f64,
        step_m: f64,
    ) -> Result<Self, String> {
        let ys = super::symmetric_grid(y_max_m, step_m).map_err(|e| e.to_string())?;
        let pts: Vec<(f64, f64)> = ys
            .iter()
            .filter_map(|&y| geometry.evaluate(y, 0.0).ok().map(|c| (y, c.delta_r_m())))
            .collect();
        Self::new(&pts).map_err(|e| e.to_string())
    }

    /// Validated table from `(y, Δr)` pairs in metres, y strictly ascending.
    pub fn new(points: &[(f64, f64)]) -> Result<Self, DeltaRError> {
        if points.len() < 3 {
            return Err(DeltaRError::TooFew(points.len()));
        }
        for (index, &(y, dr)) in points.iter().enumerate() {
            if !(y.is_finite() && dr.is_finite()) {
                return Err(DeltaRError::NotFinite { index, y, dr });
            }
            if index > 0 && y <= points[index - 1].0 {
                return Err(DeltaRError::NotAscending { index, y });
            }
        }
        let (from, to) = (points[0].0, points[points.len() - 1].0);
        if !(from < 0.0 && to > 0.0) {
            return Err(DeltaRError::NoCentre { from, to });
        }
        Ok(Self {
            y: points.iter().map(|p| p.0).collect(),
            dr: points.iter().map(|p| p.1).collect(),
        })
    }

    /// Range of y covered, m.
    pub fn range(&self) -> (f64, f64) {
        (self.y[0], self.y[self.y.len() - 1])
    }

    /// Δr at y by linear interpolation; `None` outside the table.
    pub fn at(&self, y: f64) -> Option<f64> {
        let (a, b) = self.range();
        if !(y >= a && y <= b) {
            return None;
        }
        let i = self
            .y
            .partition_point(|&v| v <= y)
            .clamp(1, self.y.len() - 1);
        let (y0, y1) = (self.y[i - 1], self.y[i]);
        let t = (y - y0) / (y1 - y0);
        Some(self.dr[i - 1] + t * (self.dr[i] - self.dr[i - 1]))
    }

    /// `tan γe` at amplitude `ŷ` (m) by `method`; `None` where the table does not cover the motion.
    pub fn equivalent_conicity(&self, amplitude_m: f64, method: ConicityMethod) -> Option<f64> {
        if !(amplitude_m.is_finite() && amplitude_m > 0.0) {
            return None;
        }
        match method {
            ConicityMethod::Integration => self.integration(amplitude_m),
            ConicityMethod::Harmonic => {
                let n = 2000;
                let mut sum = 0.0;
                for k in 0..n {
                    let phi = (k as f64 + 0.5) * 2.0 * PI / n as f64;
                    sum += 0.5 * self.at(amplitude_m * phi.sin())? * phi.sin();
                }
                Some(sum * (2.0 * PI / n as f64) / (PI * amplitude_m))
            }
            ConicityMethod::Regression => {
                let pts: Vec<(f64, f64)> = self
                    .y
                    .iter()
                    .zip(&self.dr)
                    .filter(|(y, _)| y.abs() <= amplitude_m * (1.0 + 1e-12))
                    .map(|(y, d)| (*y, 0.5 * d))
                    .collect();
                let (a, b) = self.range();
                if pts.len() < 2 || -amplitude_m < a || amplitude_m > b {
                    return None;
                }
                let n = pts.len() as f64;
                let (mx, my) = (
                    pts.iter().map(|p| p.0).sum::<f64>() / n,
                    pts.iter().map(|p| p.1).sum::<f64>() / n,
                );
                let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
                let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
                (sxx > 0.0).then(|| sxy / sxx)
            }
        }
    }

    /// Annex B with `e0·r0 = 1`: RK4 on `y'' = −Δr(y)/2` from (ŷ, 0) until y' has changed sign
    /// twice (one period), the crossings placed by cubic Hermite interpolation.
    fn integration(&self, amplitude: f64) -> Option<f64> {
        let f = |y: f64| self.at(y).map(|d| -0.5 * d);
        // Step from the small-amplitude wavelength estimate 2π/√γ, γ the slope at the centre.
        let g0 = (self.at(1e-4 * amplitude.max(1e-3))? - self.at(-1e-4 * amplitude.max(1e-3))?)
            .abs()
            / (4e-4 * amplitude.max(1e-3));
        let g_amp =
            ((self.at(amplitude)? - self.at(-amplitude).unwrap_or(0.0)) / (4.0 * amplitude)).abs();
        let g = g0.max(g_amp).max(1e-6);
        let h = 2.0 * PI / g.sqrt() / 800.0;
        let (mut x, mut y, mut v) = (0.0f64, amplitude, 0.0f64);
        let mut crossings = 0;
        let mut prev_acc = f(y)?;
        if prev_acc == 0.0 {
            // Δr vanishes at the amplitude: no restoring force, an infinite wavelength.
            return Some(0.0);
        }
        // The step is a 1/800 of the wavelength at the stiffest slope, so a period takes at most
        // a few thousand steps unless Δr is far softer away from the centre; cap at 200 periods.
        for _ in 0..160_000 {
            let k1y = v;
            let k1v = prev_acc;
            let k2y = v + 0.5 * h * k1v;
            let k2v = f(y + 0.5 * h * k1y)?;
            let k3y = v + 0.5 * h * k2v;
            let k3v = f(y + 0.5 * h * k2y)?;
            let k4y = v + h * k3v;
            let k4v = f(y + h * k3y)?;
            let yn = y + h / 6.0 * (k1y + 2.0 * k2y + 2.0 * k3y + k4y);
            let vn = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            let an = f(yn)?;
            if (v > 0.0 && vn <= 0.0) || (v < 0.0 && vn >= 0.0) {
                crossings += 1;
                if crossings == 2 {
                    // v' = acceleration: cubic Hermite root of v on [x, x + h].
                    let s = root_hermite(v, vn, prev_acc * h, an * h);
                    return Some((2.0 * PI / (x + s * h)).powi(2));
                }
            }
            x += h;
            y = yn;
            v = vn;
            prev_acc = an;
        }
        None
    }
}

/// Root in [0, 1] of the cubic Hermite interpolant with values p0, p1 and slopes m0, m1.
fn root_hermite(p0: f64, p1: f64, m0: f64, m1: f64) -> f64 {
    let h = |s: f64| {
        let (s2, s3) = (s * s, s * s * s);
        (2.0 * s3 - 3.0 * s2 + 1.0) * p0
            + (s3 - 2.0 * s2 + s) * m0
            + (-2.0 * s3 + 3.0 * s2) * p1
            + (s3 - s2) * m1
    };
    let (mut a, mut b) = (0.0, 1.0);
    let fa = h(a);
    for _ in 0..60 {
        let m = 0.5 * (a + b);
        if (h(m) > 0.0) == (fa > 0.0) {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_delta_r_gives_its_slope_by_every_method() {
        // Δr = 2·γ·y (a cone): tan γe = γ at every amplitude (Klingel).
        let pts: Vec<(f64, f64)> = (-100..=100)
            .map(|i| (i as f64 * 1e-4, 2.0 * 0.15 * i as f64 * 1e-4))
            .collect();
        let d = DeltaR::new(&pts).unwrap();
        for a in [1e-3, 4e-3, 7e-3] {
            for m in [
                ConicityMethod::Integration,
                ConicityMethod::Harmonic,
                ConicityMethod::Regression,
            ] {
                let g = d.equivalent_conicity(a, m).unwrap();
                assert!((g - 0.15).abs() < 1e-6, "{m:?} at {a}: {g}");
            }
        }
        assert!(
            d.equivalent_conicity(0.02, ConicityMethod::Integration)
                .is_none()
        );
    }

    #[test]
    fn table_rules() {
        assert_eq!(
            DeltaR::new(&[(0.0, 0.0)]).unwrap_err(),
            DeltaRError::TooFew(1)
        );
        assert!(matches!(
            DeltaR::new(&[(-1e-3, 0.0), (1e-3, 0.0), (0.5e-3, 0.0)]),
            Err(DeltaRError::NotAscending { index: 2, .. })
        ));
        assert!(matches!(
            DeltaR::new(&[(1e-3, 0.0), (2e-3, 0.0), (3e-3, 0.0)]),
            Err(DeltaRError::NoCentre { .. })
        ));
    }
}
