//! Track irregularities generated from a published spectrum with a seed: the lateral
//! alignment of ORE B176's "high level" density (ERRI/ORE committee B176, the spectrum of the
//! European benchmarks of vehicle dynamics),
//!
//! `S(Ω) = A·Ω_c² / ((Ω² + Ω_r²)·(Ω² + Ω_c²))` in m²/(rad/m), one-sided in the spatial angular
//! frequency Ω (rad/m), with `A = 6.125e-7 m·rad`, `Ω_c = 0.8246 rad/m`, `Ω_r = 0.0206 rad/m`.
//!
//! Source of the figures: the form and constants as the literature quotes them, checked against
//! the GENSYS manual's ORE B176 high-level table (program TRC_IPSD, gensys.se/doc_html/
//! trc_ipsd.html: `PSD_LAT` in m²/(1/m) against cycles per metre), which equals 2π·S(2π·f) at its
//! 50 m, 10 m and 5 m waves to four digits (the test `the_density_is_the_gensys_table`). The
//! low-level constants were not found in a source to check them against and are not offered.
//!
//! A realisation is a sum of cosines, `η(s) = Σ_k √(2·S(Ω_k)·ΔΩ)·cos(Ω_k·s + φ_k)` over `N`
//! equally spaced Ω_k (the midpoints of the band between the longest and the shortest
//! wavelength), the phases φ_k uniform from the seed: its mean square over a long track is
//! `Σ_k S(Ω_k)·ΔΩ`, the band's integral of `S` to the midpoint rule. The phases come from
//! SplitMix64 (Steele, Lea & Flood, "Fast splittable pseudorandom number generators", OOPSLA
//! 2014), written here in four lines so that a seed gives the same track in every version and
//! on every platform, which a crate's generator does not promise across its releases.

use crate::invalid::InvalidInput;
use crate::track::irregularity::LateralAlignment;
use std::f64::consts::PI;

/// A spectral density of the ORE B176 form.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OreSpectrum {
    /// `A`, m·rad.
    pub a_m_rad: f64,
    /// `Ω_c`, rad/m.
    pub omega_c_rad_m: f64,
    /// `Ω_r`, rad/m.
    pub omega_r_rad_m: f64,
}

/// ORE B176's high-level lateral alignment (module documentation).
pub const ORE_B176_HIGH_ALIGNMENT: OreSpectrum = OreSpectrum {
    a_m_rad: 6.125e-7,
    omega_c_rad_m: 0.8246,
    omega_r_rad_m: 0.0206,
};

impl OreSpectrum {
    /// `S(Ω)`, m²/(rad/m), at `omega` rad/m.
    pub fn density(&self, omega: f64) -> f64 {
        let (c2, r2, w2) = (
            self.omega_c_rad_m * self.omega_c_rad_m,
            self.omega_r_rad_m * self.omega_r_rad_m,
            omega * omega,
        );
        self.a_m_rad * c2 / ((w2 + r2) * (w2 + c2))
    }

    /// `∫ S dΩ` from `a` to `b` rad/m in closed form (partial fractions), m².
    pub fn integral(&self, a: f64, b: f64) -> f64 {
        let (c, r) = (self.omega_c_rad_m, self.omega_r_rad_m);
        let f = |w: f64| (w / r).atan() / r - (w / c).atan() / c;
        self.a_m_rad * c * c / (c * c - r * r) * (f(b) - f(a))
    }
}

/// SplitMix64: the next 64 bits of the stream `state`.
fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// What to generate: the band, the number of cosines, the track's length and its sampling.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Realisation {
    /// The shortest and the longest wavelength, m.
    pub wavelengths_m: (f64, f64),
    /// Cosines in the band.
    pub components: usize,
    /// Track length from s = 0, m.
    pub length_m: f64,
    /// Distance between the points the spline passes through, m.
    pub step_m: f64,
    /// The seed of the phases.
    pub seed: u64,
}

impl Realisation {
    /// 3 to 150 m (EN 13848's D1 to D3 bands), 2 000 cosines (ΔΩ ≈ 1.0e-3 rad/m: the sum
    /// repeats only after 2π/ΔΩ ≈ 6.1 km), every 0.25 m (12 points on the shortest wave).
    pub fn new(length_m: f64, seed: u64) -> Self {
        Self {
            wavelengths_m: (3.0, 150.0),
            components: 2000,
            length_m,
            step_m: 0.25,
            seed,
        }
    }

    fn check(&self) -> Result<(), InvalidInput> {
        let (lo, hi) = self.wavelengths_m;
        if !(lo.is_finite() && lo > 0.0 && hi.is_finite() && hi > lo) {
            return Err(InvalidInput::new(
                "wavelengths_m",
                format!("{lo}:{hi}"),
                "must be positive, the shortest first",
            ));
        }
        if !(self.step_m.is_finite() && self.step_m > 0.0 && self.step_m <= lo / 4.0) {
            return Err(InvalidInput::new(
                "step_m",
                self.step_m,
                "must be positive and at most a quarter of the shortest wavelength",
            ));
        }
        if !(self.length_m.is_finite() && self.length_m > 0.0) || self.length_m / self.step_m > 1e7
        {
            return Err(InvalidInput::new(
                "length_m",
                self.length_m,
                "must be positive and at most 10^7 steps",
            ));
        }
        if self.components == 0 || self.components > 100_000 {
            return Err(InvalidInput::new(
                "components",
                self.components,
                "must lie in 1..=100000",
            ));
        }
        Ok(())
    }

    /// The band's frequencies Ω_k (rad/m), their amplitudes √(2·S·ΔΩ) (m) and phases (rad).
    pub fn cosines(&self, spectrum: &OreSpectrum) -> Result<Vec<(f64, f64, f64)>, InvalidInput> {
        self.check()?;
        let (lo, hi) = self.wavelengths_m;
        let (w0, w1) = (2.0 * PI / hi, 2.0 * PI / lo);
        let dw = (w1 - w0) / self.components as f64;
        let mut state = self.seed;
        Ok((0..self.components)
            .map(|k| {
                let w = w0 + (k as f64 + 0.5) * dw;
                // 53 random bits as a fraction of a turn.
                let u = (splitmix64(&mut state) >> 11) as f64 / (1u64 << 53) as f64;
                (w, (2.0 * spectrum.density(w) * dw).sqrt(), 2.0 * PI * u)
            })
            .collect())
    }

    /// The lateral alignment: `η` at every `step_m` from 0 to `length_m`, through a spline
    /// ([`LateralAlignment`]).
    pub fn alignment(&self, spectrum: &OreSpectrum) -> Result<LateralAlignment, InvalidInput> {
        let cosines = self.cosines(spectrum)?;
        let n = (self.length_m / self.step_m).ceil() as usize;
        let s: Vec<f64> = (0..=n).map(|i| i as f64 * self.step_m).collect();
        let mut eta = vec![0.0; n + 1];
        // Each cosine along the track by rotation through Ω·Δs (two products a point instead of
        // a cosine; the rounding grows by about one ulp a step, 1e-11 over 10^5 points).
        for &(w, a, p) in &cosines {
            let (sd, cd) = (w * self.step_m).sin_cos();
            let (mut sn, mut cn) = p.sin_cos();
            for e in eta.iter_mut() {
                *e += a * cn;
                (cn, sn) = (cn * cd - sn * sd, sn * cd + cn * sd);
            }
        }
        LateralAlignment::new(&s, &eta)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// GENSYS's ORE B176 high-level `PSD_LAT` (m²/(1/m) at f cycles/m): 2.3194e-4 at 0.02
    /// (50 m waves), 6.1608e-6 at 0.1 (10 m), 7.3333e-7 at 0.2 (5 m); = 2π·S(2π·f).
    #[test]
    fn the_density_is_the_gensys_table() {
        let s = |f: f64| 2.0 * PI * ORE_B176_HIGH_ALIGNMENT.density(2.0 * PI * f);
        for (f, table) in [(0.02, 2.3194e-4), (0.1, 6.1608e-6), (0.2, 7.3333e-7)] {
            assert!(
                (s(f) / table - 1.0).abs() < 5e-4,
                "f = {f}: {} against {table}",
                s(f)
            );
        }
    }

    /// The closed-form integral against a fine midpoint rule, and a 20 km realisation's mean
    /// square against the cosines' `Σ S·ΔΩ` (the statistics of one seed: within 5 %).
    #[test]
    fn a_realisation_carries_the_spectrum_s_variance() {
        let sp = ORE_B176_HIGH_ALIGNMENT;
        let (a, b) = (2.0 * PI / 150.0, 2.0 * PI / 3.0);
        let n = 200_000;
        let h = (b - a) / n as f64;
        let midpoint: f64 = (0..n)
            .map(|k| sp.density(a + (k as f64 + 0.5) * h) * h)
            .sum();
        assert!(
            (midpoint / sp.integral(a, b) - 1.0).abs() < 1e-7,
            "{midpoint} against {}",
            sp.integral(a, b)
        );
        let r = Realisation::new(20_000.0, 7);
        let cosines = r.cosines(&sp).unwrap();
        let expected: f64 = cosines.iter().map(|c| 0.5 * c.1 * c.1).sum();
        assert!((expected / sp.integral(a, b) - 1.0).abs() < 1e-4);
        let track = r.alignment(&sp).unwrap();
        let samples: Vec<f64> = (0..80_000).map(|i| track.at(i as f64 * 0.25).0).collect();
        let mean_square = samples.iter().map(|v| v * v).sum::<f64>() / samples.len() as f64;
        assert!(
            (mean_square / expected - 1.0).abs() < 0.05,
            "{mean_square} against {expected}"
        );
        // The same seed gives the same phases whatever the length; another seed others.
        assert_eq!(Realisation::new(50.0, 7).cosines(&sp).unwrap(), cosines);
        assert_ne!(Realisation::new(50.0, 8).cosines(&sp).unwrap(), cosines);
    }

    #[test]
    fn bad_bands_are_refused() {
        let sp = ORE_B176_HIGH_ALIGNMENT;
        let mut r = Realisation::new(100.0, 1);
        r.wavelengths_m = (10.0, 5.0);
        assert!(r.alignment(&sp).is_err());
        let mut r = Realisation::new(100.0, 1);
        r.step_m = 2.0;
        assert!(r.alignment(&sp).is_err());
        assert!(Realisation::new(f64::NAN, 1).alignment(&sp).is_err());
    }
}
