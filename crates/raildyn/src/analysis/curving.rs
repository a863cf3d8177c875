//! Steady-state curving: the kineto-static equilibrium of a bogie with two wheelsets and its share
//! of the car body (paper §2.3, eq. 10–13), derived in docs/model.md §6.
//!
//! Unknowns: bogie lateral `Y_b` and yaw `α_b` (relative to the local track at the bogie centre);
//! per wheelset i (leading i = 1 at `x = +a`, trailing at `x = −a`) the lateral `y_i` and yaw
//! `α_i` relative to the local track, the spin perturbation `ω_i` and the two normal forces. The
//! equations: lateral and yaw equilibrium of the bogie (primary springs, its and the body's
//! centrifugal load, the secondary yaw spring to the body chord), and per wheelset lateral, yaw,
//! spin (about the axle), vertical and roll equilibrium. Damped Newton with a finite-difference
//! Jacobian over each wheelset's own unknowns (the spring couplings are linear and analytic),
//! backtracking line search, warm start from a previous solution.

use crate::contact::{ContactError, ContactGeometry};
use crate::numerics::dense::solve;
use crate::vehicle::{
    BogieParameters, ContactCache, ContactEffects, CreepModel, Motion, WheelResult, WheelsetError,
    WheelsetForces, WheelsetState, wheelset_forces,
};
use serde::Serialize;

/// Standard gravity, m/s².
pub const GRAVITY_M_S2: f64 = 9.80665;

const N_UNKNOWNS: usize = 12;
/// A contact angle above this is on the flange, rad: 0.5 (29°), a convention. On S1002/60E1
/// (1435/1360) the contact angles up to |y| = 4 mm stay at or below 0.26 rad (0.10 at 1:40, 0.01
/// at 1:20, 0.26 at 1:∞ past its 3.7 mm jump); the angle passes 0.5 rad on the flange root
/// radius at y = 6.1–6.3 mm (from 0.47–0.49 to 0.51–0.54 rad within one 0.05 mm step at 1:40,
/// 1:20 and 1:∞, `raildyn contact`), before the jump onto the 70° flank (1.22 rad).
const FLANGE_CONTACT_ANGLE_RAD: f64 = 0.5;
/// A wheelset whose last iterate lies this close to a jump of the contact point is taken to
/// settle at the jump, m: 0.2 mm. Where the lateral force changes sign across a jump the last
/// iterates of S1002/60E1 stayed within 3 µm of it (0.226 mm at 1:40, 3.715 mm at 1:∞, 6.040
/// mm at 1:20); the margin leaves room for coarser tables and other profiles.
const AT_JUMP_M: f64 = 2e-4;
const MAX_ITERATIONS: usize = 100;
/// Convergence: largest scaled residual (forces over the axle load, moments over axle load × e0).
pub const TOLERANCE: f64 = 1e-11;

/// Everything but the curve.
pub struct CurvingModel {
    /// Bogie, wheelsets and body share.
    pub bogie: BogieParameters,
    /// Contact geometry of a wheelset.
    pub geometry: Box<dyn ContactGeometry>,
    /// Creep law and coefficients.
    pub creep: CreepModel,
    /// Contact effects.
    pub effects: ContactEffects,
    /// Flange contact is flagged at `|y| ≥` this, m.
    pub flangeway_clearance_m: f64,
    /// `s`, distance between the rail centres for cant, m.
    pub rail_centre_distance_m: f64,
}

impl std::fmt::Debug for CurvingModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CurvingModel")
            .field("bogie", &self.bogie)
            .field("geometry", &self.geometry.name())
            .field("creep", &self.creep)
            .field("effects", &self.effects)
            .finish()
    }
}

/// One curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurveCase {
    /// `Rc`, m; positive for a left-hand curve.
    pub radius_m: f64,
    /// `V`, m/s.
    pub speed_m_s: f64,
    /// Cant (superelevation of the outer rail), m.
    pub cant_m: f64,
}

/// Errors of the curving solution.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum CurvingError {
    /// An input breaks its rule.
    #[error("{name} = {value}: {rule}")]
    Invalid {
        /// Input.
        name: &'static str,
        /// Value.
        value: f64,
        /// Rule.
        rule: &'static str,
    },
    /// Newton's method did not converge.
    #[error(
        "curving equilibrium did not converge after {iterations} iterations (last scaled residual {residual:e}){hint}"
    )]
    NoConvergence {
        /// Iterations.
        iterations: usize,
        /// Last scaled residual.
        residual: f64,
        /// A hint at the cause.
        hint: String,
    },
    /// The equilibrium sits at a jump of the contact point: a wheelset would need both contact
    /// points at once (two-point contact), which the single-point curving model does not carry.
    #[error(
        "wheelset {wheelset} settles at the contact-point jump at y = {:.3} mm (last iterate {:.3} mm): its equilibrium needs two-point contact there, sharing the load between the two touches, which raildyn's curving model (one contact per wheel) does not carry; `raildyn contact` lists the jumps",
        jump_m * 1e3,
        y_m * 1e3
    )]
    AtContactJump {
        /// 1 leading, 2 trailing.
        wheelset: usize,
        /// The wheelset's lateral shift at the last iterate, m.
        y_m: f64,
        /// The jump's shift, m.
        jump_m: f64,
    },
    /// Continuation toward the curve stopped where a wheelset reached a jump of the contact
    /// point: on sharper curves its equilibrium needs two-point contact.
    #[error(
        "wheelset {wheelset} reaches the contact-point jump at y = {:.3} mm (at {:.3} mm) already on a curve of radius {:.0} m: on sharper curves its equilibrium needs two-point contact there, sharing the load between the two touches, which raildyn's curving model (one contact per wheel) does not carry; `raildyn contact` lists the jumps",
        jump_m * 1e3,
        y_m * 1e3,
        radius_m.abs()
    )]
    AtContactJumpFrom {
        /// 1 leading, 2 trailing.
        wheelset: usize,
        /// The wheelset's lateral shift at the last solved curve, m.
        y_m: f64,
        /// The jump's shift, m.
        jump_m: f64,
        /// The last solved curve's radius, m.
        radius_m: f64,
    },
    /// The contact geometry refused a position of the solution.
    #[error("wheelset {wheelset}: {source}")]
    Geometry {
        /// 1 leading, 2 trailing.
        wheelset: usize,
        /// Why.
        source: ContactError,
    },
    /// The contact mechanics refused.
    #[error("wheelset {wheelset}: {source}")]
    Contact {
        /// 1 leading, 2 trailing.
        wheelset: usize,
        /// Why.
        source: WheelsetError,
    },
    /// Newton's path left the tread: the load is more than the wheelsets carry on it.
    #[error(
        "no equilibrium on the tread: with a_q = {uncompensated_acceleration_m_s2:.3} m/s² the wheelsets are pushed beyond the contact geometry's range ({source}); lower the speed, add cant (--balanced), or use a larger radius"
    )]
    OffTread {
        /// Uncompensated lateral acceleration, m/s².
        uncompensated_acceleration_m_s2: f64,
        /// What the geometry said.
        source: ContactError,
    },
    /// A wheel lifted off in the solution.
    #[error(
        "wheelset {wheelset}, {wheel} wheel lifts off (normal force {normal_n:.1} N): the curving load is beyond what the wheelset can carry on the tread"
    )]
    WheelLift {
        /// 1 leading, 2 trailing.
        wheelset: usize,
        /// "left" or "right".
        wheel: &'static str,
        /// Normal force, N.
        normal_n: f64,
    },
}

/// The unknowns of a solution, for warm starts along a sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurvingState([f64; N_UNKNOWNS]);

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
}

impl CurveCase {
    /// The cant that makes `a_q = 0` at this speed.
    pub fn balanced_cant_m(&self, rail_centre_distance_m: f64) -> f64 {
        rail_centre_distance_m * self.speed_m_s * self.speed_m_s
            / (GRAVITY_M_S2 * self.radius_m.abs())
    }
}

struct Scales {
    force: f64,
    moment: f64,
    normal: f64,
}

/// Evaluation of one wheelset for given own unknowns and bogie position.
struct WheelsetEval {
    residual: [f64; 5],
    caches: [Option<ContactCache>; 2],
    forces: WheelsetForces,
    primary_lateral_n: f64,
    primary_yaw_n_m: f64,
}

impl CurvingModel {
    fn check(&self, case: &CurveCase) -> Result<(), CurvingError> {
        let bad = |name, value, rule| Err(CurvingError::Invalid { name, value, rule });
        if !(case.radius_m.is_finite() && case.radius_m != 0.0) {
            return bad(
                "radius_m",
                case.radius_m,
                "must be finite and non-zero (positive for a left-hand curve)",
            );
        }
        if !(case.speed_m_s.is_finite() && case.speed_m_s > 0.0) {
            return bad("speed_m_s", case.speed_m_s, "must be positive and finite");
        }
        if !case.cant_m.is_finite() {
            return bad("cant_m", case.cant_m, "must be finite");
        }
        Ok(())
    }

    /// Equivalent conicity of the geometry, `dΔr/dy / 2` at y = 0.
    pub fn equivalent_conicity(&self) -> Result<f64, ContactError> {
        let h = 1e-6;
        let p = self.geometry.evaluate(h, 0.0)?;
        let m = self.geometry.evaluate(-h, 0.0)?;
        Ok((p.delta_r_m() - m.delta_r_m()) / (4.0 * h))
    }

    fn scales(&self) -> Scales {
        let w = self.bogie.axle_load_n.max(1e3);
        Scales {
            force: w,
            moment: w * self.rail_centre_distance_m * 0.5,
            normal: (0.5 * self.bogie.axle_load_n).max(1.0),
        }
    }

    /// Wheelset `i` (0 leading, 1 trailing) with own unknowns `u = [y, α, ω, n1, n2]`.
    #[allow(clippy::too_many_arguments)]
    fn wheelset(
        &self,
        i: usize,
        u: [f64; 5],
        bogie: [f64; 2],
        motion: &Motion,
        centrifugal_n: f64,
        sc: &Scales,
        mut caches: [Option<ContactCache>; 2],
    ) -> Result<WheelsetEval, CurvingError> {
        let p = &self.bogie;
        let x = if i == 0 {
            p.half_wheelbase_m
        } else {
            -p.half_wheelbase_m
        };
        let kc = motion.curvature_per_m;
        let contact =
            self.geometry
                .evaluate(u[0], u[1])
                .map_err(|source| CurvingError::Geometry {
                    wheelset: i + 1,
                    source,
                })?;
        let state = WheelsetState {
            y_m: u[0],
            yaw_rad: u[1],
            spin_perturbation: u[2],
            normal_n: [u[3] * sc.normal, u[4] * sc.normal],
        };
        let forces = wheelset_forces(
            &contact,
            &state,
            motion,
            p.rolling_radius_m,
            &self.creep,
            self.effects,
            &mut caches,
        )
        .map_err(|source| CurvingError::Contact {
            wheelset: i + 1,
            source,
        })?;
        let dy = u[0] + 0.5 * x * x * kc - bogie[0] - bogie[1] * x;
        let da = u[1] + x * kc - bogie[1];
        let primary_lateral_n = -p.primary_lateral_n_m * dy;
        let primary_yaw_n_m = -p.primary_yaw_n_m_rad * da;
        let residual = [
            (forces.force_n[1] + primary_lateral_n + centrifugal_n) / sc.force,
            (forces.moment_n_m[2] + primary_yaw_n_m) / sc.moment,
            forces.axle_moment_n_m / sc.moment,
            (forces.force_n[2] - p.axle_load_n) / sc.force,
            forces.moment_n_m[0] / sc.moment,
        ];
        Ok(WheelsetEval {
            residual,
            caches,
            forces,
            primary_lateral_n,
            primary_yaw_n_m,
        })
    }

    #[allow(clippy::type_complexity)]
    fn residual(
        &self,
        u: &[f64; N_UNKNOWNS],
        motion: &Motion,
        cf: (f64, f64),
        sc: &Scales,
    ) -> Result<([f64; N_UNKNOWNS], [WheelsetEval; 2]), CurvingError> {
        let p = &self.bogie;
        let bogie = [u[0], u[1]];
        let w0 = self.wheelset(0, own(u, 0), bogie, motion, cf.0, sc, [None, None])?;
        let w1 = self.wheelset(1, own(u, 1), bogie, motion, cf.0, sc, [None, None])?;
        let a = p.half_wheelbase_m;
        let kc = motion.curvature_per_m;
        let lat = -(w0.primary_lateral_n + w1.primary_lateral_n) + cf.1;
        let yaw = -(w0.primary_lateral_n * a - w1.primary_lateral_n * a)
            - (w0.primary_yaw_n_m + w1.primary_yaw_n_m)
            - p.secondary_yaw_n_m_rad * (u[1] + p.half_bogie_distance_m * kc);
        let mut r = [0.0; N_UNKNOWNS];
        // A bogie with no primary restraint floats: place it on the wheelsets as eq. (10)–(11)
        // do (mean lateral, chord yaw).
        r[0] = if p.primary_lateral_n_m > 0.0 {
            lat / sc.force
        } else {
            (u[0] - 0.5 * (u[2] + u[7])) / 1e-3
        };
        r[1] = if self.bogie_yaw_stiffness() > 0.0 {
            yaw / sc.moment
        } else {
            (u[1] - (u[2] - u[7]) / (2.0 * a)) / 1e-3
        };
        r[2..7].copy_from_slice(&w0.residual);
        r[7..12].copy_from_slice(&w1.residual);
        Ok((r, [w0, w1]))
    }

    fn jacobian(
        &self,
        u: &[f64; N_UNKNOWNS],
        base: &[WheelsetEval; 2],
        motion: &Motion,
        cf: (f64, f64),
        sc: &Scales,
    ) -> Result<[[f64; N_UNKNOWNS]; N_UNKNOWNS], CurvingError> {
        let p = &self.bogie;
        let a = p.half_wheelbase_m;
        let (ky, kpsi) = (p.primary_lateral_n_m, p.primary_yaw_n_m_rad);
        let mut j = [[0.0; N_UNKNOWNS]; N_UNKNOWNS];
        let bogie = [u[0], u[1]];
        for (i, ev) in base.iter().enumerate() {
            let x = if i == 0 { a } else { -a };
            let row0 = 2 + 5 * i;
            let own0 = own(u, i);
            for k in 0..5 {
                let typical = if k >= 3 { 1.0 } else { 1e-3 };
                let h = 1e-7 * own0[k].abs().max(typical);
                let mut v = own0;
                v[k] += h;
                let e = self.wheelset(i, v, bogie, motion, cf.0, sc, ev.caches)?;
                for r in 0..5 {
                    j[row0 + r][row0 + k] = (e.residual[r] - ev.residual[r]) / h;
                }
            }
            // Wheelset rows against the bogie unknowns (primary springs).
            j[row0][0] = ky / sc.force;
            j[row0][1] = ky * x / sc.force;
            j[row0 + 1][1] = kpsi / sc.moment;
            // Bogie rows against this wheelset's y and α.
            j[0][row0] = ky / sc.force;
            j[1][row0] = ky * x / sc.moment;
            j[1][row0 + 1] = kpsi / sc.moment;
        }
        j[0][0] = -2.0 * ky / sc.force;
        j[1][1] = -self.bogie_yaw_stiffness() / sc.moment;
        if ky <= 0.0 {
            j[0] = [0.0; N_UNKNOWNS];
            j[0][0] = 1e3;
            j[0][2] = -0.5e3;
            j[0][7] = -0.5e3;
        }
        if self.bogie_yaw_stiffness() <= 0.0 {
            j[1] = [0.0; N_UNKNOWNS];
            j[1][1] = 1e3;
            j[1][2] = -1e3 / (2.0 * a);
            j[1][7] = 1e3 / (2.0 * a);
        }
        Ok(j)
    }

    /// Solves the equilibrium, starting from `warm` if given (else from the pure-rolling offset).
    ///
    /// On a geometry with jumps of the contact point (real profiles), a cold solve that fails is
    /// retried by continuation: the curve's curvature and cant scaled by t from near 0 (straight
    /// track, the centred wheelset) up to 1, each step warm-started from the last, the step
    /// halved where Newton fails. A wheelset whose equilibrium reaches a jump on the way stops
    /// it there ([`CurvingError::AtContactJump`], with the radius reached): beyond, its
    /// equilibrium needs two contact points on a wheel.
    pub fn solve(
        &self,
        case: &CurveCase,
        warm: Option<&CurvingState>,
    ) -> Result<CurvingResult, CurvingError> {
        let direct = self.solve_direct(case, warm);
        match &direct {
            Err(
                CurvingError::NoConvergence { .. }
                | CurvingError::OffTread { .. }
                | CurvingError::AtContactJump { .. },
            ) if warm.is_none() && !self.geometry.jumps_m().is_empty() => {
                match self.solve_by_continuation(case) {
                    Ok(r) => Ok(r),
                    Err(e @ CurvingError::AtContactJumpFrom { .. }) => Err(e),
                    Err(_) => direct,
                }
            }
            _ => direct,
        }
    }

    /// [`CurvingModel::solve`]'s continuation (see there); its own failure in place of the
    /// direct one when it learnt where the equilibrium stops.
    fn solve_by_continuation(&self, case: &CurveCase) -> Result<CurvingResult, CurvingError> {
        let at = |t: f64| CurveCase {
            radius_m: case.radius_m / t,
            speed_m_s: case.speed_m_s,
            cant_m: case.cant_m * t,
        };
        let (mut t, mut dt) = (0.0f64, 0.05f64);
        let mut last: Option<CurvingResult> = None;
        loop {
            let next = (t + dt).min(1.0);
            match self.solve_direct(&at(next), last.as_ref().map(|r| &r.state)) {
                Ok(r) if next >= 1.0 => return Ok(r),
                Ok(r) => {
                    (t, dt) = (next, dt * 1.5);
                    last = Some(r);
                }
                Err(e) => {
                    dt *= 0.5;
                    if dt >= 1e-4 {
                        continue;
                    }
                    // Stuck: at a jump if a converged wheelset sits next to one.
                    let jumps = self.geometry.jumps_m();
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

    /// One Newton solve from `warm` or the pure-rolling offset.
    fn solve_direct(
        &self,
        case: &CurveCase,
        warm: Option<&CurvingState>,
    ) -> Result<CurvingResult, CurvingError> {
        self.check(case)?;
        let p = &self.bogie;
        if p.primary_lateral_n_m <= 0.0 && (p.bogie_mass_kg + p.body_share_kg) > 0.0 {
            let aq = case.speed_m_s * case.speed_m_s / case.radius_m.abs()
                - GRAVITY_M_S2 * case.cant_m / self.rail_centre_distance_m;
            if aq.abs() > 1e-9 {
                return Err(CurvingError::Invalid {
                    name: "primary.lateral_stiffness_n_m",
                    value: p.primary_lateral_n_m,
                    rule: "must be positive when the bogie carries an uncompensated lateral load (a_q ≠ 0)",
                });
            }
        }
        let sign = case.radius_m.signum();
        let kc = 1.0 / case.radius_m;
        let motion = Motion {
            speed_m_s: case.speed_m_s,
            curvature_per_m: kc,
        };
        let aq = case.speed_m_s * case.speed_m_s / case.radius_m.abs()
            - GRAVITY_M_S2 * case.cant_m / self.rail_centre_distance_m;
        // Centrifugal loads, lateral components (outward is −y in a left-hand curve).
        let cf = (
            -sign * p.wheelset_mass_kg * aq,
            -sign * (p.bogie_mass_kg + p.body_share_kg) * aq,
        );
        let gamma = self
            .equivalent_conicity()
            .map_err(|source| CurvingError::Geometry {
                wheelset: 1,
                source,
            })?;
        if !(gamma.is_finite() && gamma > 0.0) {
            return Err(CurvingError::Invalid {
                name: "equivalent_conicity",
                value: gamma,
                rule: "the geometry's conicity must be positive for a pure-rolling offset",
            });
        }
        let y0 = -sign * self.rolling_radius() * self.half_contact_distance()
            / (gamma * case.radius_m.abs());
        // A table's centre may be nearly flat (S1002 on 60E1 at 1:20: γe = 0.009 there), its
        // offset far beyond the flange: start inside the table instead.
        let start = match self.geometry.range_m() {
            Some(range) => y0.clamp(-0.5 * range, 0.5 * range),
            None => y0,
        };
        let sc = self.scales();
        let n0 = p.axle_load_n * 0.5 / sc.normal;
        let mut u = match warm {
            Some(s) => s.0,
            None => [0.0, 0.0, start, 0.0, 0.0, n0, n0, start, 0.0, 0.0, n0, n0],
        };
        let norm = |r: &[f64; N_UNKNOWNS]| r.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let (mut r, mut evals) = self.residual(&u, &motion, cf, &sc)?;
        let mut res = norm(&r);
        let mut iterations = 0;
        // Newton with Jacobian reuse (chord steps): the Jacobian is rebuilt only when a step
        // fails to cut the residual tenfold at full length.
        let mut jac: Option<[[f64; N_UNKNOWNS]; N_UNKNOWNS]> = None;
        while res.is_nan() || res > TOLERANCE {
            if iterations == MAX_ITERATIONS {
                return Err(self.no_convergence(iterations, res, &u));
            }
            iterations += 1;
            let fresh = jac.is_none();
            let j = match jac {
                Some(j) => j,
                None => self.jacobian(&u, &evals, &motion, cf, &sc)?,
            };
            let mut step = r.map(|x| -x);
            if solve(j, &mut step).is_none() {
                return Err(CurvingError::NoConvergence {
                    iterations,
                    residual: res,
                    hint: ": the Jacobian is singular (no lateral or yaw restraint anywhere?)"
                        .into(),
                });
            }
            let mut lambda = 1.0;
            let mut off_tread = None;
            let previous = res;
            let accepted = loop {
                let mut trial = u;
                for (t, s) in trial.iter_mut().zip(&step) {
                    *t += lambda * s;
                }
                match self.residual(&trial, &motion, cf, &sc) {
                    Ok((tr, te)) => {
                        let tres = norm(&tr);
                        if tres < res || tres <= TOLERANCE {
                            u = trial;
                            r = tr;
                            evals = te;
                            res = tres;
                            break true;
                        }
                    }
                    Err(CurvingError::Geometry { source, .. }) => off_tread = Some(source),
                    Err(_) => {}
                }
                if !fresh {
                    // A stale Jacobian: rebuild it before searching along its direction.
                    break false;
                }
                lambda *= 0.5;
                if lambda < 1e-6 {
                    return Err(match off_tread {
                        Some(source) => CurvingError::OffTread {
                            uncompensated_acceleration_m_s2: aq,
                            source,
                        },
                        None => self.no_convergence(iterations, res, &u),
                    });
                }
            };
            jac = if accepted && lambda == 1.0 && res < 0.1 * previous {
                Some(j)
            } else {
                None
            };
        }
        self.assemble(u, evals, iterations, res, y0, gamma, aq, case, sign)
    }

    /// Total yaw stiffness of the bogie frame: `2·ky·a² + 2·kψ + k̄ψ`.
    fn bogie_yaw_stiffness(&self) -> f64 {
        let p = &self.bogie;
        2.0 * p.primary_lateral_n_m * p.half_wheelbase_m * p.half_wheelbase_m
            + 2.0 * p.primary_yaw_n_m_rad
            + p.secondary_yaw_n_m_rad
    }

    /// The failure at the last iterate `u`: at a jump of the contact point if a wheelset sits
    /// within [`AT_JUMP_M`] of one (there the equilibrium needs two contact points per wheel),
    /// else a stalled line search.
    fn no_convergence(
        &self,
        iterations: usize,
        residual: f64,
        u: &[f64; N_UNKNOWNS],
    ) -> CurvingError {
        for (wheelset, y) in [(1, u[2]), (2, u[7])] {
            if let Some(jump) = nearest_jump(&self.geometry.jumps_m(), y) {
                return CurvingError::AtContactJump {
                    wheelset,
                    y_m: y,
                    jump_m: jump,
                };
            }
        }
        CurvingError::NoConvergence {
            iterations,
            residual,
            hint: ": the line search stalled (flange contact or saturated creep beyond what the model carries?)".into(),
        }
    }

    fn rolling_radius(&self) -> f64 {
        self.bogie.rolling_radius_m
    }

    fn half_contact_distance(&self) -> f64 {
        0.5 * self.rail_centre_distance_m
    }

    #[allow(clippy::too_many_arguments)]
    fn assemble(
        &self,
        u: [f64; N_UNKNOWNS],
        evals: [WheelsetEval; 2],
        iterations: usize,
        residual: f64,
        y0: f64,
        gamma: f64,
        aq: f64,
        case: &CurveCase,
        sign: f64,
    ) -> Result<CurvingResult, CurvingError> {
        let wheelset = |i: usize, ev: &WheelsetEval| -> Result<CurvingWheelset, CurvingError> {
            let o = own(&u, i);
            let wheel = |j: usize, w: &WheelResult| -> Result<CurvingWheel, CurvingError> {
                let (sigma, side) = if j == 0 {
                    (1.0, "left")
                } else {
                    (-1.0, "right")
                };
                if self.bogie.axle_load_n > 0.0 && w.normal_force_n <= 0.0 {
                    return Err(CurvingError::WheelLift {
                        wheelset: i + 1,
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
            };
            let rel = o[0] - y0;
            Ok(CurvingWheelset {
                lateral_m: o[0],
                lateral_rel_pure_rolling_m: rel,
                lateral_rel_pure_rolling_outward_m: -sign * rel,
                yaw_rad: o[1],
                angle_of_attack_rad: -sign * o[1],
                flange_contact: o[0].abs() >= self.flangeway_clearance_m
                    || ev
                        .forces
                        .wheels
                        .iter()
                        .any(|w| w.contact.contact_angle_rad > FLANGE_CONTACT_ANGLE_RAD),
                spin_perturbation: o[2],
                primary_lateral_force_n: ev.primary_lateral_n,
                wheels: [
                    wheel(0, &ev.forces.wheels[0])?,
                    wheel(1, &ev.forces.wheels[1])?,
                ],
            })
        };
        let ky_body = self.bogie.secondary_lateral_n_m;
        Ok(CurvingResult {
            converged: true,
            iterations,
            residual,
            pure_rolling_offset_m: y0,
            equivalent_conicity: gamma,
            uncompensated_acceleration_m_s2: aq,
            cant_m: case.cant_m,
            wheelsets: [wheelset(0, &evals[0])?, wheelset(1, &evals[1])?],
            bogie: CurvingBogie {
                yaw_rad: u[1],
                lateral_m: u[0],
            },
            car_body_lateral_rel_bogie_m: if ky_body > 0.0 {
                -sign * self.bogie.body_share_kg * aq / ky_body
            } else {
                f64::NAN
            },
            state: CurvingState(u),
        })
    }
}

/// The jump nearest to shift y, if within [`AT_JUMP_M`], m.
fn nearest_jump(jumps: &[f64], y: f64) -> Option<f64> {
    jumps
        .iter()
        .copied()
        .filter(|j| (j - y).abs() <= AT_JUMP_M)
        .min_by(|a, b| (a - y).abs().total_cmp(&(b - y).abs()))
}

/// Wheelset `i`'s own unknowns from the full vector.
fn own(u: &[f64; N_UNKNOWNS], i: usize) -> [f64; 5] {
    let s = 2 + 5 * i;
    [u[s], u[s + 1], u[s + 2], u[s + 3], u[s + 4]]
}
