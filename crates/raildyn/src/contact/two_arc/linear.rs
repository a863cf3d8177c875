//! The paper's linearised two-arc contact: eq. (1)–(5) and (A.25)–(A.31) in `y`, and the
//! second-order effect of the yaw `α` (A.42)–(A.50), with `δ'0 = δ0 + β`.
//!
//! Where the printed equations differ from the derivation the derivation is used; each place is
//! listed in `docs/model.md` ("Paper errata") and checked against [`crate::contact::TwoArcExact`]:
//! - (A.26) omits the roll term of the centre height; the full second-order coefficient is
//!   `z = y²·[R·s·(e0 + R'·s + c·D) + e0² + R'·s²·(e0·s + r0·c)] / (2·c·D²·(R − R'))`.
//! - (A.43), (A.45)–(A.49) print `2·r0·sin δ'0` where the derivation gives `2·r0·tan δ'0`
//!   (and (A.43) `r0(2 sin δ'0 + tan δ'0) − e0` where it gives `r0·tan δ'0 − e0`).
//!
//! Symbols: `s = sin δ'0`, `c = cos δ'0`, `t = tan δ'0`, `D = e0·c − r0·s`, `κ = 1/R`.

use crate::contact::{
    ContactCurvatures, ContactError, ContactGeometry, TwoArc, WheelContact, WheelsetContact,
    check_input,
};

/// Linearised two-arc contact geometry (the paper's closed forms, corrected where noted).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoArcLinear {
    arc: TwoArc,
    c: Coefficients,
}

/// Coefficients of the expansion, precomputed.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Coefficients {
    /// `γe`.
    gamma: f64,
    /// `Γ`, rad/m.
    roll: f64,
    /// `cot δ'0`.
    cot: f64,
    /// `d(sin δ'_1)/dy = c·(e0 + R·s)/((R − R')·D)`, 1/m (A.50).
    dsin_dy: f64,
    /// `z = zyy·y² + zaa·α²`.
    zyy: f64,
    zaa: f64,
    /// `r_j = r0 + raa·α²`, `e_j = e0 + eaa·α²`, `sin δ'_j = s + saa·α²`.
    raa: f64,
    eaa: f64,
    saa: f64,
    /// Longitudinal contact position `X_1 = −xa·α`, `X_2 = +xa·α`, with `xa = e0 − r0·t`.
    xa: f64,
}

impl TwoArcLinear {
    /// Wraps a two-arc pair.
    pub fn new(arc: TwoArc) -> Self {
        let TwoArc {
            r0,
            e0,
            rail_radius: rp,
            wheel_curvature: k,
            delta0,
        } = arc;
        let (s, c) = delta0.sin_cos();
        let t = s / c;
        let d = arc.d();
        let conf = arc.conformity(); // R/(R − R')
        let zyy = (s * (e0 + rp * s + c * d) + k * (e0 * e0 + rp * s * s * (e0 * s + r0 * c)))
            * conf
            / (2.0 * c * d * d);
        let coefficients = Coefficients {
            gamma: arc.equivalent_conicity(),
            roll: arc.roll_coefficient(),
            cot: c / s,
            // (e0 + R s)/(R − R') = (κ e0 + s)·R/(R − R')
            dsin_dy: c * (k * e0 + s) * conf / d,
            zyy,
            zaa: 0.5 * t * (r0 * t - e0),
            raa: 0.5 * t * (2.0 * r0 * t - e0 + rp * s) * conf,
            eaa: 0.5 * (e0 - 2.0 * r0 * t - rp * s) * conf,
            saa: 0.5 * (k * (2.0 * r0 * t - e0) + s) * conf,
            xa: e0 - r0 * t,
        };
        Self {
            arc,
            c: coefficients,
        }
    }

    /// The underlying pair.
    pub fn arc(&self) -> &TwoArc {
        &self.arc
    }

    /// `(z, ψ)` of the expansion, for starting the exact solver.
    pub(crate) fn first_guess(&self, y: f64, yaw: f64) -> (f64, f64) {
        let c = &self.c;
        (c.zyy * y * y + c.zaa * yaw * yaw, c.roll * y)
    }

    #[allow(clippy::too_many_arguments)]
    fn wheel(
        &self,
        r: f64,
        e: f64,
        sin_delta: f64,
        x: f64,
        roll_into_wheel: f64,
        y: f64,
        yaw: f64,
    ) -> Result<WheelContact, ContactError> {
        if sin_delta.is_nan() || sin_delta.abs() >= 1.0 {
            return Err(ContactError::OutsideDomain {
                y_m: y,
                yaw_rad: yaw,
                reason: "the linearised contact angle leaves (−π/2, π/2)",
            });
        }
        if r <= 0.0 {
            return Err(ContactError::OutsideDomain {
                y_m: y,
                yaw_rad: yaw,
                reason: "the linearised rolling radius is not positive",
            });
        }
        let delta = sin_delta.asin();
        let delta_wheel = delta - roll_into_wheel;
        Ok(WheelContact {
            rolling_radius_m: r,
            lateral_position_m: e,
            contact_angle_rad: delta,
            longitudinal_position_m: x,
            curvatures: Some(ContactCurvatures {
                wheel_rolling_per_m: delta_wheel.cos() / r,
                wheel_lateral_per_m: -self.arc.wheel_curvature,
                rail_rolling_per_m: 0.0,
                rail_lateral_per_m: 1.0 / self.arc.rail_radius,
            }),
        })
    }
}

impl ContactGeometry for TwoArcLinear {
    fn evaluate(&self, y: f64, yaw: f64) -> Result<WheelsetContact, ContactError> {
        check_input(y, yaw)?;
        let c = &self.c;
        let a2 = yaw * yaw;
        let s0 = self.arc.delta0.sin();
        let (r0, e0) = (self.arc.r0, self.arc.e0);
        let psi = c.roll * y;
        let dr = c.gamma * y; // eq. (2)
        let de = c.gamma * y * c.cot; // eq. (1)
        let ds = c.dsin_dy * y; // (A.50)
        let left = self.wheel(
            r0 + dr + c.raa * a2,
            e0 - de + c.eaa * a2,
            s0 + ds + c.saa * a2,
            -c.xa * yaw,
            psi,
            y,
            yaw,
        )?;
        let right = self.wheel(
            r0 - dr + c.raa * a2,
            e0 + de + c.eaa * a2,
            s0 - ds + c.saa * a2,
            c.xa * yaw,
            -psi,
            y,
            yaw,
        )?;
        Ok(WheelsetContact {
            roll_rad: psi,
            centre_height_m: c.zyy * y * y + c.zaa * a2,
            left,
            right,
        })
    }

    fn name(&self) -> &'static str {
        "two-arc-linear"
    }
}
