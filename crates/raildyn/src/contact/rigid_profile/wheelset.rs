//! A wheelset of two profiled wheels on two profiled rails, rigid contact with the wheelset roll
//! solved so that both wheels touch, tabulated over the lateral shift and interpolated as a
//! [`ContactGeometry`](crate::contact::ContactGeometry).
//!
//! Frames: track y to the left, z up. Each rail in its local frame (s toward its field side, z up,
//! origin at its top) has its origin at `±Y_r`; each wheel in the UIC 519 frame (S from the tape
//! circle toward the field side, z up, `r = r0 − z_w(S)`) has its tape circle at `±e_w` from the
//! wheelset centre (`e_w = back_to_back/2 + 70 mm`). For a shift y and roll ψ the vertical gap of
//! each wheel over its rail is minimised over S; the centre height makes the smaller of the two
//! gaps zero and ψ makes them equal (a bracketed root: the left gap grows with ψ, the right one
//! falls). Each wheel's contact is followed from iterate to iterate and from shift to shift, and
//! checked by a scan of the whole wheel at the solved roll (docs/model.md §11). The gap and its
//! minimum are `contact::rigid_profile::gap`, the roll solution and the branch following
//! `contact::rigid_profile::roll`, the table over the shift `contact::rigid_profile::table`.

// The table lives in `rigid_profile::table`; its names stay reachable from here, where they were first.
pub use super::table::{ContactJump, ContactTable, JUMP_LOCATION_M, JUMP_M, JUMP_RATE};
use crate::contact::{ContactCurvatures, WheelContact, WheelsetContact};
use crate::profile::Profile;

use super::gap::{SCAN_STEP_M, Touch};
use super::roll::Solved;

/// One wheel on its rail, for [`ProfileWheelset::asymmetric`].
#[derive(Debug, Clone)]
pub struct WheelOnRail {
    /// Wheel profile (UIC 519 frame, S from the tape circle toward the field side, z up).
    pub wheel: Profile,
    /// Rail profile (its inclined local frame, s from the top toward the field side, z up).
    pub rail: Profile,
    /// `r0`, tape-circle radius of this wheel, m.
    pub rolling_radius_m: f64,
    /// The tape circle relative to the rail's top in the rail's frame when the wheelset is
    /// centred (`profile::track::centred_offset`), m.
    pub rail_offset_m: f64,
}

#[derive(Debug, Clone)]
pub(in crate::contact) struct Side {
    pub(in crate::contact) wheel: Profile,
    pub(in crate::contact) rail: Profile,
    pub(in crate::contact) r0: f64,
    pub(in crate::contact) y_rail: f64,
    /// Wheel points (S, z_w) sampled once.
    pub(in crate::contact) samples: Vec<(f64, f64)>,
}

impl Side {
    fn new(w: WheelOnRail, e_w: f64) -> Self {
        let (a, b) = w.wheel.range();
        let n = ((b - a) / SCAN_STEP_M).ceil() as usize;
        let samples = (0..=n)
            .filter_map(|k| {
                let s = (a + k as f64 * SCAN_STEP_M).min(b);
                w.wheel.eval(s).map(|e| (s, e.0))
            })
            .collect();
        Self {
            y_rail: e_w - w.rail_offset_m,
            wheel: w.wheel,
            rail: w.rail,
            r0: w.rolling_radius_m,
            samples,
        }
    }
}

/// A wheelset with profiled wheels on profiled rails; left and right may differ (profiles,
/// radii, rail inclinations), each side given in its own mirrored frame.
#[derive(Debug, Clone)]
pub struct ProfileWheelset {
    pub(in crate::contact) left: Side,
    pub(in crate::contact) right: Side,
    pub(in crate::contact) e_w: f64,
    /// Height of the rail tops below the wheelset's reference, m (any constant common to both).
    pub(in crate::contact) r_ref: f64,
}

impl ProfileWheelset {
    /// Both sides alike (mirrored). `rail_offset_m`: the wheel's tape circle relative to the
    /// rail's top in the rail's local frame when centred (`profile::track::centred_offset`).
    pub fn new(
        wheel: Profile,
        rail: Profile,
        r0: f64,
        back_to_back_m: f64,
        rail_offset_m: f64,
    ) -> Self {
        let side = WheelOnRail {
            wheel,
            rail,
            rolling_radius_m: r0,
            rail_offset_m,
        };
        Self::asymmetric(side.clone(), side, back_to_back_m)
    }

    /// Left and right given separately.
    pub fn asymmetric(left: WheelOnRail, right: WheelOnRail, back_to_back_m: f64) -> Self {
        let e_w = back_to_back_m / 2.0 + 0.070;
        let r_ref = left.rolling_radius_m;
        Self {
            left: Side::new(left, e_w),
            right: Side::new(right, e_w),
            e_w,
            r_ref,
        }
    }

    pub(in crate::contact) fn side(&self, sigma: f64) -> &Side {
        if sigma > 0.0 { &self.left } else { &self.right }
    }

    fn wheel_contact(
        &self,
        t: &Touch,
        sigma: f64,
        y: f64,
        psi: f64,
    ) -> Option<(WheelContact, bool)> {
        let side = self.side(sigma);
        let (zw, dzw, kw) = side.wheel.eval(t.s_wheel)?;
        let (sp, cp) = psi.sin_cos();
        let (by, bz) = (sigma * (self.e_w + t.s_wheel), -side.r0 + zw);
        let local = sigma * (y + by * cp - bz * sp) - side.y_rail;
        let (_, dzr, kr) = side.rail.eval(local)?;
        let r = side.r0 - zw;
        let delta = dzr.atan();
        Some((
            WheelContact {
                rolling_radius_m: r,
                lateral_position_m: self.e_w + t.s_wheel,
                contact_angle_rad: delta,
                longitudinal_position_m: 0.0,
                curvatures: Some(ContactCurvatures {
                    wheel_rolling_per_m: dzw.atan().cos() / r,
                    // Seen from the rail: a wheel surface curving like the rail crown
                    // (z'' < 0) is concave toward it, −1/R as for the two-arc wheel.
                    wheel_lateral_per_m: kw,
                    rail_rolling_per_m: 0.0,
                    rail_lateral_per_m: -kr,
                }),
            },
            t.two_point,
        ))
    }

    /// The full contact row at shift y, computed (not interpolated): positions on wheel and rail
    /// and the two-point flags besides the contact. `None` where the profiles do not touch inside
    /// their ranges.
    pub fn row(&self, y: f64) -> Option<ProfileRow> {
        let Solved {
            psi,
            z,
            left: l,
            right: r,
        } = self.solve(y)?;
        let side = |t: &Touch, sigma: f64| -> Option<ProfileWheelRow> {
            let (contact, two_point) = self.wheel_contact(t, sigma, y, psi)?;
            let (sp, cp) = psi.sin_cos();
            let s = self.side(sigma);
            let zw = s.wheel.eval(t.s_wheel)?.0;
            let (by, bz) = (sigma * (self.e_w + t.s_wheel), -s.r0 + zw);
            Some(ProfileWheelRow {
                contact,
                wheel_position_m: t.s_wheel,
                rail_position_m: sigma * (y + by * cp - bz * sp) - s.y_rail,
                two_point,
            })
        };
        Some(ProfileRow {
            y_m: y,
            roll_rad: psi,
            centre_height_m: z,
            left: side(&l, 1.0)?,
            right: side(&r, -1.0)?,
        })
    }

    /// The contact at shift y (no yaw): `(contact, two-point left, two-point right)`.
    pub fn contact_at(&self, y: f64) -> Option<(WheelsetContact, bool, bool)> {
        self.contact_from(y, 0.0)
    }

    /// [`ProfileWheelset::contact_at`] with the roll searched around `guess` (rad): the same
    /// result, faster when the guess is close (a neighbouring shift's roll).
    pub fn contact_from(&self, y: f64, guess: f64) -> Option<(WheelsetContact, bool, bool)> {
        let mut gaps = Vec::new();
        self.contact_tracked(y, guess, &[], &mut gaps)
            .map(|(c, _)| c)
    }

    /// [`ProfileWheelset::contact_from`] with the contacts followed from `hints` (neighbouring
    /// shifts' contact samples); returns this shift's for the next.
    pub(in crate::contact) fn contact_tracked(
        &self,
        y: f64,
        guess: f64,
        hints: &[(usize, usize)],
        gaps: &mut Vec<f64>,
    ) -> Option<(ContactWithFlags, (usize, usize))> {
        let Solved {
            psi,
            z,
            left: l,
            right: r,
        } = self.solve_from(y, guess, hints, gaps)?;
        let (left, tl) = self.wheel_contact(&l, 1.0, y, psi)?;
        let (right, tr) = self.wheel_contact(&r, -1.0, y, psi)?;
        Some((
            (
                WheelsetContact {
                    roll_rad: psi,
                    centre_height_m: z,
                    left,
                    right,
                },
                tl,
                tr,
            ),
            (l.sample, r.sample),
        ))
    }
}

/// A contact with its two-point flags (left, right).
pub(in crate::contact) type ContactWithFlags = (WheelsetContact, bool, bool);

/// One wheel's contact in a [`ProfileRow`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProfileWheelRow {
    /// The contact (radius, angle, lateral position from the wheelset centre, curvatures).
    pub contact: WheelContact,
    /// S of the contact on the wheel profile (UIC 519 frame, from the tape circle), m.
    pub wheel_position_m: f64,
    /// s of the contact on the rail profile (its local inclined frame, from its top), m.
    pub rail_position_m: f64,
    /// A second touch within 1 µm elsewhere on this wheel.
    pub two_point: bool,
}

/// The contact of both wheels at one shift, as computed by [`ProfileWheelset::row`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProfileRow {
    /// Lateral shift of the wheelset, m.
    pub y_m: f64,
    /// Roll ψ, rad.
    pub roll_rad: f64,
    /// Height of the wheelset centre over its height when the gap closes at y = 0 is *not*
    /// subtracted here: the raw centre height in the track frame, m.
    pub centre_height_m: f64,
    /// Left wheel.
    pub left: ProfileWheelRow,
    /// Right wheel.
    pub right: ProfileWheelRow,
}
