//! The two-circular-arc wheel/rail pair of the paper (§2.1, Appendix A) on inclined rails.
//!
//! Near the contact the wheel tread is an arc of transverse radius `R` and the rail crown an arc of
//! radius `R'`; in the centred position they touch at the contact angle `δ'0 = δ0 + β` (eq. 5),
//! `δ0` the central contact angle on the rail and `β` the rail inclination. Because a rotated
//! circle is still a circle, the rail inclination enters the rigid contact of two arcs only through
//! `δ'0` (see `docs/model.md`).
//!
//! The wheel arc is held by its curvature `κ = 1/R` so that the straight cone (`R → ∞`, `κ = 0`)
//! and the convex tread (`R < 0`, `κ < 0`) need no special cases: with
//! `K = sin δ'0·(e0 + R'·sin δ'0)/(e0·cos δ'0 − r0·sin δ'0)` the paper's eq. (4)/(A.31) reads
//! `γe = K/(1 − R'·κ)`, and its inverse (the nomenclature's `R = f(β, δ0, γe, e0, r0)`) is
//! `κ = (1 − K/γe)/R'`, which has no pole. In terms of `R` the pole sits at `γe = K`.

pub mod exact;
pub mod linear;

use crate::contact::{ContactError, ContactGeometry};
use crate::invalid::InvalidInput;
use serde::Serialize;

/// Shape of the wheel tread arc.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum TreadShape {
    /// `R > R'`: the wheel arc encloses the rail crown (worn, conformal tread).
    Concave,
    /// `R = ∞`: a straight cone.
    Straight,
    /// `R < 0`: a convex tread (geometrically valid, unusual).
    Convex,
}

/// The paper's central-position constants of a two-arc pair.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TwoArcConstants {
    /// `γe`, equivalent conicity, eq. (4)/(A.31).
    pub equivalent_conicity: f64,
    /// `Γ = sin δ'0/(e0·cos δ'0 − r0·sin δ'0)`, roll per lateral displacement, rad/m, eq. (3).
    pub roll_coefficient: f64,
    /// `R`, wheel transverse radius, m; `null` in JSON (infinite) for a straight tread.
    pub wheel_transverse_radius_m: f64,
    /// `δ'0 = δ0 + β`, rad, eq. (5).
    pub effective_contact_angle_rad: f64,
    /// Concave, straight or convex tread.
    pub tread_shape: TreadShape,
}

/// How the wheel tread of a two-arc pair is given: by the equivalent conicity `γe` it makes
/// (the paper's way, R from eq. 4) or by its transverse radius `R`, m (negative: convex).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Tread {
    /// `γe`.
    Conicity(f64),
    /// `R`, m.
    WheelRadius(f64),
}

impl TwoArcConstants {
    /// The constants of any geometry, read off it at the centre: γe and Γ as the slopes
    /// `dΔr/dy / 2` and `dψ/dy` by central differences at ±0.1 mm (a table's step), R from the
    /// left wheel's lateral curvature at the centred contact (`R = −1/κ`, straight below
    /// |κ| = 1e-9 1/m), δ'0 the centred contact angle. For a table of real profiles, whose
    /// contact may jump near the centre, these slopes span ±0.1 mm.
    pub fn of_geometry(geometry: &dyn ContactGeometry) -> Result<Self, ContactError> {
        let h = 1e-4;
        let (p, m, c) = (
            geometry.evaluate(h, 0.0)?,
            geometry.evaluate(-h, 0.0)?,
            geometry.evaluate(0.0, 0.0)?,
        );
        let kappa = c.left.curvatures.map_or(0.0, |k| k.wheel_lateral_per_m);
        let (radius, shape) = if kappa.abs() < 1e-9 {
            (f64::INFINITY, TreadShape::Straight)
        } else if kappa < 0.0 {
            (-1.0 / kappa, TreadShape::Concave)
        } else {
            (-1.0 / kappa, TreadShape::Convex)
        };
        Ok(Self {
            equivalent_conicity: (p.delta_r_m() - m.delta_r_m()) / (4.0 * h),
            roll_coefficient: (p.roll_rad - m.roll_rad) / (2.0 * h),
            wheel_transverse_radius_m: radius,
            effective_contact_angle_rad: c.left.contact_angle_rad,
            tread_shape: shape,
        })
    }
}

/// Geometry of a two-arc wheel/rail pair (both wheels alike, mirrored).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoArc {
    /// `r0`, rolling radius in the centred position, m.
    pub r0: f64,
    /// `e0`, half distance between the contact points in the centred position, m.
    pub e0: f64,
    /// `R'`, rail crown transverse radius, m.
    pub rail_radius: f64,
    /// `κ = 1/R`, wheel tread curvature, 1/m (positive concave, zero straight, negative convex).
    pub wheel_curvature: f64,
    /// `δ'0`, contact angle in the centred position, rad.
    pub delta0: f64,
}

fn invalid(name: &'static str, value: f64, rule: &'static str) -> ContactError {
    ContactError::InvalidParameter(InvalidInput::new(name, value, rule))
}

impl TwoArc {
    /// Builds the pair from its tread given either way ([`Tread`]).
    pub fn from_tread(
        r0: f64,
        e0: f64,
        rail_radius: f64,
        delta0: f64,
        tread: Tread,
    ) -> Result<Self, ContactError> {
        match tread {
            Tread::Conicity(g) => Self::from_conicity(r0, e0, rail_radius, delta0, g),
            Tread::WheelRadius(r) => Self::from_wheel_radius(r0, e0, rail_radius, delta0, r),
        }
    }

    /// Builds the pair from the wheel transverse radius `R` (m; negative for a convex tread).
    pub fn from_wheel_radius(
        r0: f64,
        e0: f64,
        rail_radius: f64,
        delta0: f64,
        wheel_radius: f64,
    ) -> Result<Self, ContactError> {
        if !wheel_radius.is_finite() || wheel_radius == 0.0 {
            return Err(invalid(
                "wheel_transverse_radius_m",
                wheel_radius,
                "must be finite and non-zero (negative for a convex tread)",
            ));
        }
        Self::new(r0, e0, rail_radius, delta0, 1.0 / wheel_radius)
    }

    /// Builds the pair from the equivalent conicity `γe` by inverting eq. (4)/(A.31).
    pub fn from_conicity(
        r0: f64,
        e0: f64,
        rail_radius: f64,
        delta0: f64,
        conicity: f64,
    ) -> Result<Self, ContactError> {
        if !(conicity.is_finite() && conicity > 0.0) {
            return Err(invalid(
                "equivalent_conicity",
                conicity,
                "must be positive and finite",
            ));
        }
        check_common(r0, e0, rail_radius, delta0)?;
        let k = straight_cone_conicity(r0, e0, rail_radius, delta0);
        let ratio = 1.0 - k / conicity;
        // Within rounding of the pole the tread is a straight cone.
        let kappa = if ratio.abs() < 1e-12 {
            0.0
        } else {
            ratio / rail_radius
        };
        Self::new(r0, e0, rail_radius, delta0, kappa)
    }

    fn new(
        r0: f64,
        e0: f64,
        rail_radius: f64,
        delta0: f64,
        kappa: f64,
    ) -> Result<Self, ContactError> {
        check_common(r0, e0, rail_radius, delta0)?;
        if kappa * rail_radius >= 1.0 {
            return Err(invalid(
                "wheel_transverse_radius_m",
                1.0 / kappa,
                "a concave wheel arc must be wider than the rail crown (R > R'): with 0 < R <= R' there is no single contact point",
            ));
        }
        Ok(Self {
            r0,
            e0,
            rail_radius,
            wheel_curvature: kappa,
            delta0,
        })
    }

    /// `D = e0·cos δ'0 − r0·sin δ'0`, the denominator of Γ and γe, m.
    pub fn d(&self) -> f64 {
        self.e0 * self.delta0.cos() - self.r0 * self.delta0.sin()
    }

    /// `R`, m (infinite for a straight tread).
    pub fn wheel_radius(&self) -> f64 {
        if self.wheel_curvature == 0.0 {
            f64::INFINITY
        } else {
            1.0 / self.wheel_curvature
        }
    }

    /// `R/(R − R') = 1/(1 − R'·κ)`.
    pub fn conformity(&self) -> f64 {
        1.0 / (1.0 - self.rail_radius * self.wheel_curvature)
    }

    /// `γe`, eq. (4)/(A.31).
    pub fn equivalent_conicity(&self) -> f64 {
        straight_cone_conicity(self.r0, self.e0, self.rail_radius, self.delta0) * self.conformity()
    }

    /// `Γ`, eq. (3)/(A.25), rad/m.
    pub fn roll_coefficient(&self) -> f64 {
        self.delta0.sin() / self.d()
    }

    /// Tread shape from the sign of `κ`.
    pub fn tread_shape(&self) -> TreadShape {
        if self.wheel_curvature > 0.0 {
            TreadShape::Concave
        } else if self.wheel_curvature < 0.0 {
            TreadShape::Convex
        } else {
            TreadShape::Straight
        }
    }

    /// The central-position constants.
    pub fn constants(&self) -> TwoArcConstants {
        TwoArcConstants {
            equivalent_conicity: self.equivalent_conicity(),
            roll_coefficient: self.roll_coefficient(),
            wheel_transverse_radius_m: self.wheel_radius(),
            effective_contact_angle_rad: self.delta0,
            tread_shape: self.tread_shape(),
        }
    }
}

/// `K`: the conicity eq. (4) gives for a straight cone (`R → ∞`) at `δ'0` — the pole of `R(γe)`.
pub fn straight_cone_conicity(r0: f64, e0: f64, rail_radius: f64, delta0: f64) -> f64 {
    let (s, c) = delta0.sin_cos();
    s * (e0 + rail_radius * s) / (e0 * c - r0 * s)
}

fn check_common(r0: f64, e0: f64, rail_radius: f64, delta0: f64) -> Result<(), ContactError> {
    let positive = |name, v: f64| {
        if v.is_finite() && v > 0.0 {
            Ok(())
        } else {
            Err(invalid(name, v, "must be positive and finite"))
        }
    };
    positive("rolling_radius_m", r0)?;
    positive("contact_half_distance_m", e0)?;
    positive("rail_transverse_radius_m", rail_radius)?;
    if !(delta0.is_finite() && delta0 > 0.0 && delta0 < std::f64::consts::FRAC_PI_2) {
        return Err(invalid(
            "effective_contact_angle",
            delta0,
            "δ'0 = δ0 + β must lie in (0, π/2)",
        ));
    }
    let d = e0 * delta0.cos() - r0 * delta0.sin();
    if d <= 0.0 {
        return Err(invalid(
            "effective_contact_angle",
            delta0,
            "e0·cos δ'0 − r0·sin δ'0 must be positive (Γ and γe have a pole there)",
        ));
    }
    Ok(())
}
