//! Flange contact: when a wheel is said to run on its flange.
//!
//! The analytic models (two arcs, cone) have no flange: their tread goes on for ever, so the
//! flange is flagged where the wheelset's shift reaches the flangeway clearance. Real profiles
//! have one, and their contact reaches it by a steep rise of the contact angle; it is flagged by
//! the angle. Without wheelset roll (EN 15302) the flange is told by where the contact lies on
//! the wheel. (Elastic multi-point contact, which carries the flange's load, is issue 12.)

use super::WheelsetContact;

/// A contact angle above this is on the flange, rad: 0.5 (29°), a convention. On S1002/60E1
/// (1435/1360) the contact angles up to |y| = 4 mm stay at or below 0.26 rad (0.10 at 1:40, 0.01
/// at 1:20, 0.26 at 1:∞ past its 3.7 mm jump); the angle passes 0.5 rad on the flange root
/// radius at y = 6.1–6.3 mm (from 0.47–0.49 to 0.51–0.54 rad within one 0.05 mm step at 1:40,
/// 1:20 and 1:∞, `raildyn contact`), before the jump onto the 70° flank (1.22 rad).
pub const FLANGE_CONTACT_ANGLE_RAD: f64 = 0.5;

/// A contact at a wheel coordinate S below this lies on the flange, m (UIC 519 frame, S from the
/// tape circle toward the field side): −30 mm, in S1002's flange root (its polynomial tread,
/// section B, ends at S = −26 mm; section C, the root, runs to −35 mm and the flange tip is at
/// S = −55 mm; `shared/reference/profiles.md`).
pub const FLANGE_WHEEL_POSITION_M: f64 = -0.030;

/// When a wheelset is in flange contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlangeCriterion {
    /// Lateral shift at which the flange touches, m (`contact.flangeway_clearance_m`): flange
    /// contact at `|y| ≥` this. For the analytic models, which have no flange.
    pub clearance_m: f64,
    /// A contact angle above this is flange contact, rad ([`FLANGE_CONTACT_ANGLE_RAD`]).
    pub contact_angle_rad: f64,
}

impl FlangeCriterion {
    /// The criterion at a flangeway clearance, with the contact-angle convention.
    pub fn with_clearance(clearance_m: f64) -> Self {
        Self {
            clearance_m,
            contact_angle_rad: FLANGE_CONTACT_ANGLE_RAD,
        }
    }

    /// True when the wheelset at shift `y_m` with the wheels' contact angles (left, right, rad)
    /// runs on a flange: the shift at or beyond the clearance, or a contact angle above the
    /// flange angle.
    pub fn touches(&self, y_m: f64, contact_angles_rad: [f64; 2]) -> bool {
        y_m.abs() >= self.clearance_m
            || contact_angles_rad
                .iter()
                .any(|&a| a > self.contact_angle_rad)
    }

    /// [`FlangeCriterion::touches`] for a wheelset contact.
    pub fn touches_contact(&self, y_m: f64, contact: &WheelsetContact) -> bool {
        self.touches(
            y_m,
            [
                contact.left.contact_angle_rad,
                contact.right.contact_angle_rad,
            ],
        )
    }
}
