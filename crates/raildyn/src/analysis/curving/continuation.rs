//! Continuation toward a curve on a geometry with jumps of the contact point: the curve's
//! curvature and cant scaled by t from near 0 (straight track, the centred wheelset) up to 1,
//! each step warm-started from the last, the step halved where Newton fails.

use super::{CurvingError, CurvingResult, nearest_jump, solve_direct};
use crate::vehicle::{BogieModel, CurveCase};

/// The first step of t, and the smallest before giving up.
const FIRST_STEP: f64 = 0.05;
const SMALLEST_STEP: f64 = 1e-4;

/// [`super::solve`]'s continuation; its own failure in place of the direct one when it learnt
/// where the equilibrium stops ([`CurvingError::AtContactJumpFrom`]).
pub(super) fn solve(model: &BogieModel, case: &CurveCase) -> Result<CurvingResult, CurvingError> {
    let at = |t: f64| CurveCase {
        radius_m: case.radius_m / t,
        speed_m_s: case.speed_m_s,
        cant_m: case.cant_m * t,
    };
    let (mut t, mut dt) = (0.0f64, FIRST_STEP);
    let mut last: Option<CurvingResult> = None;
    loop {
        let next = (t + dt).min(1.0);
        match solve_direct(model, &at(next), last.as_ref().map(|r| &r.state)) {
            Ok(r) if next >= 1.0 => return Ok(r),
            Ok(r) => {
                (t, dt) = (next, dt * 1.5);
                last = Some(r);
            }
            Err(e) => {
                dt *= 0.5;
                if dt >= SMALLEST_STEP {
                    continue;
                }
                // Stuck: at a jump if a converged wheelset sits next to one.
                let jumps = model.geometry.jumps_m();
                let at_jump = last.as_ref().and_then(|r| {
                    r.wheelsets.iter().enumerate().find_map(|(i, w)| {
                        nearest_jump(&jumps, w.lateral_m).map(|j| (i + 1, w.lateral_m, j))
                    })
                });
                return Err(match at_jump {
                    Some((wheelset, y_m, jump_m)) => CurvingError::AtContactJumpFrom {
                        wheelset,
                        y_m,
                        jump_m,
                        radius_m: at(t).radius_m,
                    },
                    None => e,
                });
            }
        }
    }
}
