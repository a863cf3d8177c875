//! The textbook conical wheelset on knife-edge rails: `r_j = r0 ± γe·y`, `e_j = e0`, contact angle
//! `atan γe` on both wheels (γe is the tangent of the cone angle; the textbook writes `γe` for
//! both), no roll, no change of centre height. Yaw changes none of these; it only moves the
//! contact point along the rail to `X_j = ∓α·(e0 − r0·γe)` (first order: the lowest point of a
//! yawed cone over a knife edge), which keeps the slip of a yawed wheel in the contact plane.
//!
//! This is the model the closed-form checks of `shared/reference/wheelset-dynamics.md` assume
//! (Wickens; Knothe & Stichel). On real knife-edge rails the wheelset would roll by
//! `ψ = γe·y/e0`; the textbook model neglects it, and so does this one, so that no roll inertia
//! enters the lateral mass. Knife-edge rails have no finite curvature: `curvatures` is `None`, and
//! Hertz-based creep coefficients cannot be used with this model.

use super::{ContactError, ContactGeometry, WheelContact, WheelsetContact, check_input};
use crate::invalid::InvalidInput;

/// Conical wheels of conicity `γe` on knife-edge rails.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Conical {
    /// `r0`, m.
    pub r0: f64,
    /// `e0`, m.
    pub e0: f64,
    /// `γe`, the tangent of the cone angle.
    pub conicity: f64,
}

impl Conical {
    /// Validated constructor.
    pub fn new(r0: f64, e0: f64, conicity: f64) -> Result<Self, ContactError> {
        for (name, v) in [
            ("rolling_radius_m", r0),
            ("contact_half_distance_m", e0),
            ("equivalent_conicity", conicity),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(ContactError::InvalidParameter(InvalidInput::new(
                    name,
                    v,
                    "must be positive and finite",
                )));
            }
        }
        Ok(Self { r0, e0, conicity })
    }
}

impl ContactGeometry for Conical {
    fn evaluate(&self, y: f64, yaw: f64) -> Result<WheelsetContact, ContactError> {
        check_input(y, yaw)?;
        let dr = self.conicity * y;
        if self.r0 - dr.abs() <= 0.0 {
            return Err(ContactError::OutsideDomain {
                y_m: y,
                yaw_rad: yaw,
                reason: "the rolling radius r0 − γe·|y| is not positive",
            });
        }
        let x = yaw * (self.e0 - self.r0 * self.conicity);
        let wheel = |r, x| WheelContact {
            rolling_radius_m: r,
            lateral_position_m: self.e0,
            contact_angle_rad: self.conicity.atan(),
            longitudinal_position_m: x,
            curvatures: None,
        };
        Ok(WheelsetContact {
            roll_rad: 0.0,
            centre_height_m: 0.0,
            left: wheel(self.r0 + dr, -x),
            right: wheel(self.r0 - dr, x),
        })
    }

    fn name(&self) -> &'static str {
        "conical"
    }
}
