//! Rigid contact of a wheel profile on a rail profile without wheelset roll (the EN 15302
//! set-up): for each lateral position of the wheel over its rail, the wheel is lowered until it
//! touches, and every point where it touches (within a tolerance) is a contact candidate.
//!
//! Both profiles in the same local frame: lateral coordinate positive toward the field side,
//! z up, in metres. The wheel profile `z_w(S)` is the file's z with `r = r0 − z_w` (UIC 519
//! convention: S from the tape circle); the wheel's S-origin stands over the rail's origin when
//! `u = 0`, and `u > 0` moves the wheel toward the field side. The wheel height that makes it
//! touch is `h = max_s [z_r(s) − z_w(s − u)]`; the contact is at the maximiser.

use crate::profile::Profile;

/// Candidates closer than this to the deepest touch count as a second contact point, m.
pub const TWO_POINT_TOLERANCE_M: f64 = 1e-6;

/// The contact of one wheel on its rail.
#[derive(Debug, Clone, PartialEq)]
pub struct ProfileContact {
    /// Rail coordinate of the contact point, m.
    pub rail_position_m: f64,
    /// Wheel coordinate S of the contact point, m.
    pub wheel_position_m: f64,
    /// Wheel profile height at the contact, `z_w(S)`, m (`r = r0 − z_w`).
    pub wheel_height_m: f64,
    /// Height of the wheel's profile origin when touching, m.
    pub lift_m: f64,
    /// Rail coordinates of every touch within [`TWO_POINT_TOLERANCE_M`], the deepest first.
    pub candidates_m: Vec<f64>,
}

impl ProfileContact {
    /// More than one separate contact point.
    pub fn two_point(&self) -> bool {
        self.candidates_m.len() > 1
    }
}

/// The contact for the wheel displaced by `u` (m, toward the field side); `None` when the shifted
/// profiles do not overlap.
pub fn contact(wheel: &Profile, rail: &Profile, u: f64) -> Option<ProfileContact> {
    let (wa, wb) = wheel.range();
    let (ra, rb) = rail.range();
    let (a, b) = (ra.max(wa + u), rb.min(wb + u));
    if b.is_nan() || a.is_nan() || b <= a {
        return None;
    }
    let gap = |s: f64| -> Option<f64> { Some(rail.eval(s)?.0 - wheel.eval(s - u)?.0) };
    let step = 1e-5;
    let n = ((b - a) / step).ceil() as usize;
    let mut vals = Vec::with_capacity(n + 1);
    for k in 0..=n {
        let s = (a + k as f64 * step).min(b);
        vals.push((s, gap(s)?));
    }
    // Local maxima of the gap on the grid, refined by golden section (on −gap).
    let refine = |lo: f64, hi: f64| -> Option<(f64, f64)> {
        let x =
            crate::numerics::golden::minimise(|s| gap(s).map_or(f64::INFINITY, |g| -g), lo, hi, 60);
        Some((x, gap(x)?))
    };
    let mut maxima = Vec::new();
    for k in 0..vals.len() {
        let v = vals[k].1;
        let left = if k > 0 { vals[k - 1].1 } else { f64::MIN };
        let right = if k + 1 < vals.len() {
            vals[k + 1].1
        } else {
            f64::MIN
        };
        if v >= left && v > right {
            let lo = vals[k.saturating_sub(1)].0;
            let hi = vals[(k + 1).min(vals.len() - 1)].0;
            maxima.push(refine(lo, hi).unwrap_or(vals[k]));
        }
    }
    maxima.sort_by(|x, y| y.1.total_cmp(&x.1));
    let (s, lift) = *maxima.first()?;
    let candidates_m = maxima
        .iter()
        .filter(|m| lift - m.1 <= TWO_POINT_TOLERANCE_M)
        .map(|m| m.0)
        .collect();
    Some(ProfileContact {
        rail_position_m: s,
        wheel_position_m: s - u,
        wheel_height_m: wheel.eval(s - u)?.0,
        lift_m: lift,
        candidates_m,
    })
}

/// `Δr(y) = r(wheel the wheelset moves toward) − r(other)` for identical wheels on identical rails
/// without roll (EN 15302): the moving-toward wheel at `u = +y`, the other at `u = −y`.
pub fn delta_r(wheel: &Profile, rail: &Profile, y: f64) -> Option<(f64, bool)> {
    let toward = contact(wheel, rail, y)?;
    let other = contact(wheel, rail, -y)?;
    // r = r0 − z_w: Δr = z_w(other) − z_w(toward).
    Some((
        other.wheel_height_m - toward.wheel_height_m,
        toward.two_point() || other.two_point(),
    ))
}

/// `(points (y, Δr) in m, first shift with flange contact)` of [`no_roll_delta_r`].
pub type NoRollDeltaR = (Vec<(f64, f64)>, Option<f64>);

/// `Δr(y)` without wheelset roll (EN 15302) of `wheel` on `rail` placed at `gauge_m` and
/// `back_to_back_m`, at `y = −n·step … n·step`; also the first shift y > 0 at which the contact
/// of the wheel the wheelset moves toward lies on the flange (S below
/// [`crate::contact::flange::FLANGE_WHEEL_POSITION_M`], −30 mm). `None` when the rail
/// has no gauge point or the profiles do not touch at some shift.
pub fn no_roll_delta_r(
    wheel: &Profile,
    rail: &Profile,
    gauge_m: f64,
    back_to_back_m: f64,
    n: usize,
    step_m: f64,
) -> Option<NoRollDeltaR> {
    let off = crate::profile::track::centred_offset(rail, gauge_m, back_to_back_m)?;
    let mut pts = Vec::with_capacity(2 * n + 1);
    let mut flange_from = None;
    let n = n as i64;
    for i in -n..=n {
        let y = i as f64 * step_m;
        let toward = contact(wheel, rail, off + y)?;
        let other = contact(wheel, rail, off - y)?;
        if y > 0.0
            && flange_from.is_none()
            && toward.wheel_position_m < crate::contact::flange::FLANGE_WHEEL_POSITION_M
        {
            flange_from = Some(y);
        }
        pts.push((y, other.wheel_height_m - toward.wheel_height_m));
    }
    Some((pts, flange_from))
}
