//! The result types of a steady-curving solution, and their assembly from the solved unknowns.

use super::CurvingError;
use super::equations::{N_UNKNOWNS, Unknowns, WheelsetEval, index};
use crate::numerics::newton::NewtonStats;
use crate::vehicle::{BogieModel, CurveCase, WheelResult};
use serde::Serialize;

/// The unknowns of a solution, for warm starts along a sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurvingState(pub(super) [f64; N_UNKNOWNS]);

/// Creepages in the contact frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Creepages {
    /// ξ.
    pub xi: f64,
    /// η.
    pub eta: f64,
    /// φ, 1/m.
    pub phi_per_m: f64,
}

/// Contact position at one wheel.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WheelContactSummary {
    /// r_j, m.
    pub rolling_radius_m: f64,
    /// δ'_j, rad.
    pub contact_angle_rad: f64,
    /// e_j, m.
    pub lateral_position_m: f64,
}

/// One wheel of a curving solution.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CurvingWheel {
    /// "left" or "right".
    pub side: &'static str,
    /// Creepages.
    pub creepage: Creepages,
    /// Creep forces in the contact frame, N, and spin moment, N·m.
    pub creep_forces: crate::creep::CreepForces,
    /// Normal force, N.
    pub normal_force_n: f64,
    /// Lateral force of the rail on the wheel, track frame (+y to the left), N.
    pub lateral_force_n: f64,
    /// Vertical force of the rail on the wheel `Q`, N.
    pub vertical_force_n: f64,
    /// `Y/Q`, with `Y` the lateral force of the wheel on its rail, positive toward the field
    /// side (outward on that rail), as the derailment quotient is taken.
    pub y_over_q: f64,
    /// Wear number `Tγ = |Fx·ξ| + |Fy·η|`, N.
    pub t_gamma_n: f64,
    /// Contact position.
    pub contact: WheelContactSummary,
}

/// One wheelset of a curving solution.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CurvingWheelset {
    /// `y_i`, lateral displacement from the local track centreline (+ to the left), m.
    pub lateral_m: f64,
    /// `y_i − y0` with `y0` the signed pure-rolling offset, m.
    pub lateral_rel_pure_rolling_m: f64,
    /// The same, positive outward (the paper's `y*_i`, its Figures 5–7), m.
    pub lateral_rel_pure_rolling_outward_m: f64,
    /// `α_i`, yaw relative to the local track tangent (0 = radial), rad.
    pub yaw_rad: f64,
    /// Angle of attack, positive when the wheelset points toward the outer rail, rad.
    pub angle_of_attack_rad: f64,
    /// The flange touches: `|y_i| ≥` the flangeway clearance (the analytic models have no
    /// flange), or a wheel's contact angle above 0.5 rad (real profiles).
    pub flange_contact: bool,
    /// `ω_i`: the spin is `(V/r0)·(1 + ω_i)`.
    pub spin_perturbation: f64,
    /// Lateral force of the primary suspension on the wheelset, N.
    pub primary_lateral_force_n: f64,
    /// Left and right wheel.
    pub wheels: [CurvingWheel; 2],
}

/// The bogie frame of a curving solution.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CurvingBogie {
    /// `α_b`, yaw relative to the local track tangent at the bogie centre, rad.
    pub yaw_rad: f64,
    /// `Y_b`, lateral displacement at the bogie centre (+ to the left), m.
    pub lateral_m: f64,
}

/// A steady-curving solution.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CurvingResult {
    /// Always true for a returned result (a failed solve is an error).
    pub converged: bool,
    /// Newton iterations.
    pub iterations: usize,
    /// Final largest scaled residual.
    pub residual: f64,
    /// Signed pure-rolling offset `y0` of eq. (10) (negative in a left-hand curve: outward), m.
    pub pure_rolling_offset_m: f64,
    /// Equivalent conicity of the geometry used for `y0`.
    pub equivalent_conicity: f64,
    /// Uncompensated lateral acceleration `a_q = V²/|Rc| − g·h/s`, outward, m/s².
    pub uncompensated_acceleration_m_s2: f64,
    /// Cant used, m.
    pub cant_m: f64,
    /// Leading, then trailing wheelset.
    pub wheelsets: [CurvingWheelset; 2],
    /// The bogie frame.
    pub bogie: CurvingBogie,
    /// Car body lateral displacement relative to the bogie, `M̄·a_q/(4K̄y)` (eq. 12), signed, m.
    pub car_body_lateral_rel_bogie_m: f64,
    /// Unknowns, for a warm start.
    #[serde(skip)]
    pub state: CurvingState,
    /// How Newton's method went (of the last step, where the solve went by continuation).
    #[serde(skip)]
    pub newton: NewtonStats,
}

/// What was solved besides the unknowns: the pure-rolling offset `y0` and the conicity it came
/// from, `a_q`, the curve and its sense (`sign` +1 left-hand, −1 right-hand).
pub(super) struct Solved<'a> {
    pub u: [f64; N_UNKNOWNS],
    pub evals: [WheelsetEval; 2],
    pub newton: NewtonStats,
    pub y0: f64,
    pub gamma: f64,
    pub aq: f64,
    pub case: &'a CurveCase,
    pub sign: f64,
}

/// One wheel of the solution, or the wheel that lifted off.
fn wheel(
    model: &BogieModel,
    wheelset: usize,
    j: usize,
    w: &WheelResult,
) -> Result<CurvingWheel, CurvingError> {
    let (sigma, side) = if j == 0 {
        (1.0, "left")
    } else {
        (-1.0, "right")
    };
    if model.bogie.axle_load_n > 0.0 && w.normal_force_n <= 0.0 {
        return Err(CurvingError::WheelLift {
            wheelset: wheelset + 1,
            wheel: side,
            normal_n: w.normal_force_n,
        });
    }
    let q = w.force_n[2];
    let y = -sigma * w.force_n[1];
    Ok(CurvingWheel {
        side,
        creepage: Creepages {
            xi: w.creepage[0],
            eta: w.creepage[1],
            phi_per_m: w.creepage[2],
        },
        creep_forces: w.creep_forces,
        normal_force_n: w.normal_force_n,
        lateral_force_n: w.force_n[1],
        vertical_force_n: q,
        y_over_q: if q != 0.0 { y / q } else { f64::NAN },
        t_gamma_n: (w.creep_forces.fx_n * w.creepage[0]).abs()
            + (w.creep_forces.fy_n * w.creepage[1]).abs(),
        contact: WheelContactSummary {
            rolling_radius_m: w.contact.rolling_radius_m,
            contact_angle_rad: w.contact.contact_angle_rad,
            lateral_position_m: w.contact.lateral_position_m,
        },
    })
}

/// The result of a converged solve, or the wheel that lifted off in it.
pub(super) fn assemble(model: &BogieModel, s: Solved) -> Result<CurvingResult, CurvingError> {
    let Solved {
        u,
        evals,
        newton,
        y0,
        gamma,
        aq,
        case,
        sign,
    } = s;
    let x = Unknowns::from_vector(&u);
    let wheelset = |i: usize, ev: &WheelsetEval| -> Result<CurvingWheelset, CurvingError> {
        let o = x.wheelsets[i];
        let (y, yaw) = (o[index::LATERAL], o[index::YAW]);
        let rel = y - y0;
        let angles = ev.forces.wheels.map(|w| w.contact.contact_angle_rad);
        Ok(CurvingWheelset {
            lateral_m: y,
            lateral_rel_pure_rolling_m: rel,
            lateral_rel_pure_rolling_outward_m: -sign * rel,
            yaw_rad: yaw,
            angle_of_attack_rad: -sign * yaw,
            flange_contact: model.flange.touches(y, angles),
            spin_perturbation: o[index::SPIN],
            primary_lateral_force_n: ev.primary_lateral_n,
            wheels: [
                wheel(model, i, 0, &ev.forces.wheels[0])?,
                wheel(model, i, 1, &ev.forces.wheels[1])?,
            ],
        })
    };
    let ky_body = model.bogie.secondary_lateral_n_m;
    Ok(CurvingResult {
        converged: true,
        iterations: newton.iterations,
        residual: newton.residual(),
        pure_rolling_offset_m: y0,
        equivalent_conicity: gamma,
        uncompensated_acceleration_m_s2: aq,
        cant_m: case.cant_m,
        wheelsets: [wheelset(0, &evals[0])?, wheelset(1, &evals[1])?],
        bogie: CurvingBogie {
            yaw_rad: x.bogie_yaw_rad,
            lateral_m: x.bogie_lateral_m,
        },
        car_body_lateral_rel_bogie_m: if ky_body > 0.0 {
            -sign * model.bogie.body_share_kg * aq / ky_body
        } else {
            f64::NAN
        },
        state: CurvingState(u),
        newton,
    })
}
