//! The contact mechanics of one wheel–rail contact with a cache: Hertz's ellipse and Kalker's
//! coefficients kept between calls at the same curvatures (finite-difference Jacobians, the
//! time domain's passes), rescaled by the load where only the load changed.

use crate::contact::ContactCurvatures;
use crate::creep::kalker::shear_modulus;
use crate::creep::{CreepCoefficients, CreepForces, CreepInput, hertz, kalker_coefficients};
use crate::vehicle::wheelset::{CoefficientSource, CreepModel, WheelResult, WheelsetCreepError};

/// The ellipse and coefficients of one contact, kept to skip Hertz and Kalker when the same
/// contact (curvatures and load) comes again, as in finite-difference Jacobians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactCache {
    key: [f64; 3],
    a_m: f64,
    b_m: f64,
    coefficients: CreepCoefficients,
}

impl ContactCache {
    /// The cache that gives back `r`'s Hertz ellipse and coefficients for a contact of `r`'s
    /// curvatures at the load `normal_n`, where that is `r`'s own load (at another load the
    /// cache would scale them, which is not the same to rounding); `None` where `r` has no
    /// ellipse or another load.
    pub(crate) fn of_result(r: &WheelResult, normal_n: f64) -> Option<Self> {
        let k = r.contact.curvatures?;
        let [a_m, b_m] = r.semi_axes_m?;
        (r.normal_force_n == normal_n).then_some(Self {
            key: [k.a_per_m(), k.b_per_m(), normal_n],
            a_m,
            b_m,
            coefficients: r.coefficients,
        })
    }
}

impl CreepModel {
    /// [`CreepModel::forces`] reusing `cache` when curvatures and load are the same; with the
    /// Hertz ellipse's semi-axes `[a, b]` (m) where one was computed.
    pub fn forces_cached(
        &self,
        curvatures: Option<ContactCurvatures>,
        normal_n: f64,
        creepage: [f64; 3],
        speed_m_s: f64,
        cache: &mut Option<ContactCache>,
    ) -> Result<(CreepForces, CreepCoefficients, Option<[f64; 2]>), WheelsetCreepError> {
        let needs_ellipse = matches!(self.law.name(), "polach" | "fastsim");
        let (e, nu, given) = match self.source {
            CoefficientSource::Hertz {
                youngs_modulus_pa,
                poisson_ratio,
            } => (youngs_modulus_pa, poisson_ratio, None),
            CoefficientSource::Given {
                coefficients,
                youngs_modulus_pa,
                poisson_ratio,
            } => (youngs_modulus_pa, poisson_ratio, Some(coefficients)),
        };
        let key = curvatures.map_or([f64::NAN; 3], |k| [k.a_per_m(), k.b_per_m(), normal_n]);
        let hit = cache.filter(|c| c.key == key);
        // The same curvatures at another load: Hertz's ellipse keeps its shape and its
        // semi-axes scale with N^(1/3), so Kalker's coefficients with (ab), (ab)^(3/2), (ab)²
        // (the cache keeps the ellipse it computed, not the scaled ones).
        let scaled = cache
            .filter(|c| hit.is_none() && c.key[..2] == key[..2] && key[2] > 0.0 && c.key[2] > 0.0)
            .map(|c| {
                let s = crate::numerics::cube_root::cube_root(key[2] / c.key[2]);
                let s2 = s * s;
                let k = c.coefficients;
                let coefficients = if given.is_some() {
                    k
                } else {
                    CreepCoefficients {
                        f11_n: k.f11_n * s2,
                        f22_n: k.f22_n * s2,
                        f23_n_m: k.f23_n_m * s2 * s,
                        f33_n_m2: k.f33_n_m2 * s2 * s2,
                    }
                };
                (c.a_m * s, c.b_m * s, coefficients)
            });
        let (a, b, coefficients) = match (given.filter(|_| !needs_ellipse), hit, scaled) {
            (Some(c), _, _) => (f64::NAN, f64::NAN, c),
            (None, Some(c), _) => (c.a_m, c.b_m, c.coefficients),
            (None, None, Some(s)) => s,
            (None, None, None) => {
                let k = curvatures.ok_or(WheelsetCreepError::NoEllipse {
                    law: self.law.name(),
                })?;
                let h = hertz(k.a_per_m(), k.b_per_m(), normal_n, e, nu)?;
                let c = match given {
                    Some(c) => c,
                    None => {
                        let kal = kalker_coefficients(h.a_m / h.b_m, nu)?;
                        CreepCoefficients::from_kalker(h.a_m, h.b_m, shear_modulus(e, nu), &kal)?
                    }
                };
                *cache = Some(ContactCache {
                    key,
                    a_m: h.a_m,
                    b_m: h.b_m,
                    coefficients: c,
                });
                (h.a_m, h.b_m, c)
            }
        };
        let input = CreepInput {
            xi: creepage[0],
            eta: creepage[1],
            phi_per_m: creepage[2],
            normal_load_n: normal_n.max(f64::MIN_POSITIVE),
            // A law without an ellipse takes none (its semi-axes are a placeholder).
            a_m: if a.is_finite() { a } else { 1.0 },
            b_m: if b.is_finite() { b } else { 1.0 },
            friction: self.friction,
            coefficients,
            speed_m_s,
        };
        let axes = (a.is_finite() && b.is_finite()).then_some([a, b]);
        Ok((self.law.forces(&input), coefficients, axes))
    }
}
