//! A wheel's contact patches in the elastic contact ([`crate::contact::elastic`]): each patch's contact,
//! load and extent, and a wheel's set of them with the weights of the cuts between them.

use super::MAX_PATCHES;
use crate::contact::WheelContact;
use serde::Serialize;

/// One contact patch of a wheel.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Patch {
    /// The load-weighted S on the wheel profile (UIC 519 frame, from the tape circle), m.
    pub wheel_position_m: f64,
    /// s of that point on the rail profile (its local inclined frame, from its top), m.
    pub rail_position_m: f64,
    /// The contact there: rolling radius, lateral and longitudinal position, the direction of
    /// the patch's resultant normal force as its contact angle, and the curvatures for Hertz:
    /// the load-weighted means of A and B over the patch's strips (B no smaller than
    /// [`MIN_CURVATURE_RATIO`](super::MIN_CURVATURE_RATIO)·A), as the wheel's
    /// rolling curvature (the rail's zero) and the wheel's lateral curvature at the point with
    /// the rail's the rest of 2B.
    pub contact: WheelContact,
    /// `sin δ`, `cos δ` of its contact angle, from the resultant's components (what the angle
    /// was taken from: no trigonometry where the forces need them).
    pub angle_sin_cos: [f64; 2],
    /// Normal load, N.
    pub normal_force_n: f64,
    /// The largest vertical interpenetration in the patch (after the reduction factor), m.
    pub interpenetration_m: f64,
    /// Extent across the wheel, m.
    pub width_m: f64,
}

/// The patches of one wheel, ordered along the wheel (S ascending: flange first).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelPatches {
    pub(super) n: usize,
    pub(super) patches: [Option<Patch>; MAX_PATCHES],
    /// The weight of the cut between patch i and i + 1: 1 separate, toward 0 one patch.
    pub(super) cuts: [f64; MAX_PATCHES - 1],
    /// The union of patches i and i + 1 where the cut between them is partial.
    pub(super) merged: [Option<Patch>; MAX_PATCHES - 1],
}

impl WheelPatches {
    /// No patch.
    pub const NONE: WheelPatches = WheelPatches {
        n: 0,
        patches: [None; MAX_PATCHES],
        cuts: [1.0; MAX_PATCHES - 1],
        merged: [None; MAX_PATCHES - 1],
    };

    /// Back to [`WheelPatches::NONE`], writing the options' tags only.
    pub(super) fn clear(&mut self) {
        self.n = 0;
        self.patches.iter_mut().for_each(|p| *p = None);
        self.cuts = [1.0; MAX_PATCHES - 1];
        self.merged.iter_mut().for_each(|p| *p = None);
    }

    /// The patches.
    pub fn iter(&self) -> impl Iterator<Item = &Patch> {
        self.patches[..self.n].iter().flatten()
    }

    /// Patch i.
    pub fn get(&self, i: usize) -> Option<&Patch> {
        self.patches.get(i).and_then(Option::as_ref)
    }

    /// Number of patches.
    pub fn len(&self) -> usize {
        self.n
    }

    /// No patch: the wheel is off its rail.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// The total normal load, N.
    pub fn normal_force_n(&self) -> f64 {
        self.iter().map(|p| p.normal_force_n).sum()
    }

    /// The weight of the cut between patches i and i + 1 (1: two patches; below 1 they are
    /// partly one, [`WheelPatches::merged`]).
    pub fn cut_weight(&self, i: usize) -> f64 {
        self.cuts.get(i).copied().unwrap_or(1.0)
    }

    /// The union of patches i and i + 1 where their cut is partial.
    pub fn merged(&self, i: usize) -> Option<&Patch> {
        self.merged.get(i).and_then(Option::as_ref)
    }

    /// The same patches with the wheelset yawed by `yaw_rad` on wheel `sigma`: the yaw moves
    /// the contacts longitudinally alone (module doc).
    pub fn with_yaw(mut self, sigma: f64, yaw_rad: f64) -> Self {
        self.set_yaw(sigma, yaw_rad);
        self
    }

    /// [`WheelPatches::with_yaw`] in place.
    pub fn set_yaw(&mut self, sigma: f64, yaw_rad: f64) {
        let at = |p: &mut Patch| {
            let [sd, cd] = p.angle_sin_cos;
            let c = &mut p.contact;
            c.longitudinal_position_m = longitudinal(sigma, yaw_rad, c, sd / cd);
        };
        self.patches.iter_mut().flatten().for_each(at);
        self.merged.iter_mut().flatten().for_each(at);
    }
}

/// `X = −σ·α·(e − r·tan δ)`, m (`tan_delta` the contact angle's tangent).
pub(super) fn longitudinal(sigma: f64, yaw_rad: f64, c: &WheelContact, tan_delta: f64) -> f64 {
    -sigma * yaw_rad * (c.lateral_position_m - c.rolling_radius_m * tan_delta)
}
