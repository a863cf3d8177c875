//! Wheel–rail contact geometry.
//!
//! A [`ContactGeometry`] maps the wheelset's lateral displacement `y` and yaw `α` relative to the
//! track to the contact state of both wheels. Curving and stability only ever see this trait.
//!
//! Frames and signs (see `docs/model.md`): track frame x forward, y to the left, z up. The left
//! wheel is j = 1, the right wheel j = 2, as in the paper. Positive `y` moves the wheelset to the
//! left, so the left rolling radius grows (`r1 = r0 + γe·y`). Contact angles are reported per
//! wheel, positive when the contact normal acting on the wheel points toward the track centre
//! (both equal δ'0 in the centred position). Lateral positions `e_j` are distances from the
//! wheelset centre along the axle, positive on both sides.

pub mod conical;
pub mod conicity;
pub mod elastic;
pub mod flange;
pub mod rigid_profile;
pub mod two_arc;

pub use conical::Conical;
pub use two_arc::exact::TwoArcExact;
pub use two_arc::linear::TwoArcLinear;
pub use two_arc::{TreadShape, TwoArc, TwoArcConstants};

use crate::invalid::InvalidInput;
use serde::Serialize;

/// Principal curvatures at one contact point, as Hertz needs them (1/m).
///
/// Convex surfaces have positive curvature; the concave tread of the two-arc wheel has negative
/// lateral curvature `−1/R`. The half sums `A`, `B` of the gap `h = A·x² + B·y²` follow from
/// [`ContactCurvatures::a_per_m`] and [`ContactCurvatures::b_per_m`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ContactCurvatures {
    /// Wheel curvature in the rolling direction, `cos δw / r_j` (Meusnier), 1/m.
    pub wheel_rolling_per_m: f64,
    /// Wheel profile curvature across the tread, `−1/R` for the two-arc wheel, 1/m.
    pub wheel_lateral_per_m: f64,
    /// Rail curvature along the track (`1/R1`, zero for straight rail), 1/m.
    pub rail_rolling_per_m: f64,
    /// Rail crown curvature, `1/R'`, 1/m.
    pub rail_lateral_per_m: f64,
}

impl ContactCurvatures {
    /// Half sum `A` of the relative curvatures in the rolling direction, 1/m.
    pub fn a_per_m(&self) -> f64 {
        0.5 * (self.wheel_rolling_per_m + self.rail_rolling_per_m)
    }
    /// Half sum `B` of the relative curvatures across the track, 1/m.
    pub fn b_per_m(&self) -> f64 {
        0.5 * (self.wheel_lateral_per_m + self.rail_lateral_per_m)
    }
}

/// The contact state of one wheel.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WheelContact {
    /// `r_j`: rolling radius, the distance of the contact point from the axle axis, m.
    pub rolling_radius_m: f64,
    /// `e_j`: distance of the contact point from the wheelset centre along the axle, m.
    pub lateral_position_m: f64,
    /// `δ'_j`: contact angle between the contact plane and the track plane, rad, positive when
    /// the normal on the wheel points toward the track centre.
    pub contact_angle_rad: f64,
    /// Longitudinal position of the contact point relative to the wheelset centre, track frame
    /// (non-zero only with yaw), m.
    pub longitudinal_position_m: f64,
    /// Curvatures at the contact; `None` where the model has no finite contact curvature
    /// (the conical model's knife-edge rails).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub curvatures: Option<ContactCurvatures>,
}

/// The contact state of a wheelset at one `(y, α)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WheelsetContact {
    /// `ψ`: wheelset roll angle, rad, positive anticlockwise seen from behind (left wheel up).
    pub roll_rad: f64,
    /// `z`: height of the wheelset centre above its centred position, m.
    pub centre_height_m: f64,
    /// Left wheel (j = 1).
    pub left: WheelContact,
    /// Right wheel (j = 2).
    pub right: WheelContact,
}

impl WheelsetContact {
    /// Rolling-radius difference `Δr = r1 − r2` (left minus right), m.
    pub fn delta_r_m(&self) -> f64 {
        self.left.rolling_radius_m - self.right.rolling_radius_m
    }
}

/// Errors of a contact-geometry evaluation or construction.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ContactError {
    /// A geometric parameter violates its rule.
    #[error("invalid contact parameter {0}")]
    InvalidParameter(InvalidInput),

    /// A wheel or rail profile could not be loaded or placed.
    #[error("{key}: {message}")]
    Profile {
        /// Config key naming the profile.
        key: &'static str,
        /// What went wrong (file:line where known).
        message: String,
    },
    /// The wheelset position is not a finite number.
    #[error("wheelset position is not finite: y = {y_m} m, yaw = {yaw_rad} rad")]
    NonFiniteInput {
        /// Lateral displacement, m.
        y_m: f64,
        /// Yaw angle, rad.
        yaw_rad: f64,
    },
    /// No physical contact exists at this position for this model.
    #[error(
        "no valid contact at y = {} m, yaw = {} rad: {reason}",
        crate::invalid::number(*y_m),
        crate::invalid::number(*yaw_rad)
    )]
    OutsideDomain {
        /// Lateral displacement, m.
        y_m: f64,
        /// Yaw angle, rad.
        yaw_rad: f64,
        /// Why.
        reason: &'static str,
    },
    /// The contact solver did not converge.
    #[error(
        "contact solver did not converge at y = {} m, yaw = {} rad after {iterations} iterations (last residual {residual_m:e} m)",
        crate::invalid::number(*y_m),
        crate::invalid::number(*yaw_rad)
    )]
    NoConvergence {
        /// Lateral displacement, m.
        y_m: f64,
        /// Yaw angle, rad.
        yaw_rad: f64,
        /// Iterations performed.
        iterations: usize,
        /// Largest contact-condition residual at the last iterate, m.
        residual_m: f64,
    },
}

/// Wheel–rail contact geometry of a wheelset on its track.
pub trait ContactGeometry: Send + Sync {
    /// Contact state for lateral displacement `y_m` (m, to the left) and yaw `yaw_rad`
    /// (rad, anticlockwise from above), both relative to the track.
    fn evaluate(&self, y_m: f64, yaw_rad: f64) -> Result<WheelsetContact, ContactError>;

    /// The roll `ψ` (rad) and centre height `z` (m) of [`ContactGeometry::evaluate`] alone, for
    /// their derivatives by differences (the time domain takes four at every evaluation; a
    /// table evaluates two of its columns instead of all).
    fn roll_and_height(&self, y_m: f64, yaw_rad: f64) -> Result<(f64, f64), ContactError> {
        let c = self.evaluate(y_m, yaw_rad)?;
        Ok((c.roll_rad, c.centre_height_m))
    }

    /// The rolling-radius difference `Δr = r_left − r_right` of [`ContactGeometry::evaluate`]
    /// at zero yaw alone, m (the pure-rolling offset searches it; a table evaluates two of its
    /// columns instead of all).
    fn delta_r_m(&self, y_m: f64) -> Result<f64, ContactError> {
        Ok(self.evaluate(y_m, 0.0)?.delta_r_m())
    }

    /// Short model name as in the config (`"two-arc-exact"`, …).
    fn name(&self) -> &'static str;

    /// Shifts (m) at which a wheel's contact point jumps (real profiles: the geometry is
    /// discontinuous there); none for the analytic models.
    fn jumps_m(&self) -> Vec<f64> {
        Vec::new()
    }

    /// The largest |y| (m) the geometry covers, where it is bounded (a table).
    fn range_m(&self) -> Option<f64> {
        None
    }

    /// The flank angles of the left and right wheels, rad (real profiles:
    /// [`crate::profile::Profile::flank_angle_rad`]); `None` where the geometry has no flange
    /// of its own.
    fn flank_angles_rad(&self) -> Option<[f64; 2]> {
        None
    }
}

pub(crate) fn check_input(y_m: f64, yaw_rad: f64) -> Result<(), ContactError> {
    if y_m.is_finite() && yaw_rad.is_finite() {
        Ok(())
    } else {
        Err(ContactError::NonFiniteInput { y_m, yaw_rad })
    }
}

/// One row of a contact table: the geometry at one lateral displacement.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ContactRow {
    /// Lateral displacement of the wheelset, m.
    pub y_m: f64,
    /// Wheelset roll `ψ`, rad.
    pub roll_rad: f64,
    /// Centre height `z`, m.
    pub centre_height_m: f64,
    /// `Δr = r1 − r2`, m.
    pub delta_r_m: f64,
    /// Left wheel.
    pub left: WheelContact,
    /// Right wheel.
    pub right: WheelContact,
}

impl ContactRow {
    /// Builds a row from an evaluation.
    pub fn new(y_m: f64, c: &WheelsetContact) -> Self {
        Self {
            y_m,
            roll_rad: c.roll_rad,
            centre_height_m: c.centre_height_m,
            delta_r_m: c.delta_r_m(),
            left: c.left,
            right: c.right,
        }
    }
}

/// Lateral displacements `−y_max, −y_max + step, …, y_max` (symmetric, including 0 when
/// `y_max` is a multiple of `step`), computed as `i·step` so that mirror points are exact.
pub fn symmetric_grid(y_max_m: f64, step_m: f64) -> Result<Vec<f64>, ContactError> {
    if !(step_m.is_finite() && step_m > 0.0) {
        return Err(ContactError::InvalidParameter(InvalidInput::new(
            "y_step",
            step_m,
            "must be a positive finite length",
        )));
    }
    if !(y_max_m.is_finite() && y_max_m >= 0.0) {
        return Err(ContactError::InvalidParameter(InvalidInput::new(
            "y_max",
            y_max_m,
            "must be a non-negative finite length",
        )));
    }
    let n = (y_max_m / step_m + 1e-9).floor();
    if n > 1.0e6 {
        return Err(ContactError::InvalidParameter(InvalidInput::new(
            "y_step",
            step_m,
            "gives more than 2 000 001 rows; use a larger step",
        )));
    }
    let n = n as i64;
    Ok((-n..=n).map(|i| i as f64 * step_m).collect())
}

/// Evaluates a geometry over lateral displacements at a fixed yaw.
pub fn contact_table(
    geometry: &dyn ContactGeometry,
    ys_m: &[f64],
    yaw_rad: f64,
) -> Result<Vec<ContactRow>, ContactError> {
    ys_m.iter()
        .map(|&y| {
            geometry
                .evaluate(y, yaw_rad)
                .map(|c| ContactRow::new(y, &c))
        })
        .collect()
}
