//! The balance by passes, for a cold start and where the warm Newton of the parent module
//! fails: Newton on `(z, ψ)` against the patches' normal forces alone, with the creep forces'
//! share of the vertical force and roll moment and the spin perturbation `ω` held, then both
//! updated from the creep forces at that balance, pass after pass until they settle
//! (docs/model.md §13.4). Slower than the joint Newton (each pass balances again), but each
//! balance stands on the smooth normal forces alone, so it holds where the creep forces are
//! saturated far from the balance (a cold start pressed into a flange root).

use super::{
    BalanceState, Buffers, Held, JACOBIAN_STEP, MAX_ITERATIONS, PatchesAt, Precision, REFRESH,
    STALL_TOLERANCE, no_balance, step,
};
use crate::contact::elastic::WheelPatches;
use crate::vehicle::wheelset::dynamics::{DynamicsError, WheelsetModel, contact_point_at};

/// Passes at most.
const MAX_PASSES: usize = 8;

/// The passes settle when the creep forces' vertical force and roll moment (over 1 m) move by
/// less than this share of the load: 1e-8 for the equations of motion, 1e-6 for an output.
fn pass_tolerance(precision: Precision) -> f64 {
    match precision {
        Precision::Motion | Precision::Steady => 1e-8,
        Precision::Output => 1e-6,
    }
}

/// The vertical force and roll moment about the centre of both wheels' patches' normal forces
/// at roll `roll`, N and N·m (along the rail's normal, or vertical where the gravitational
/// stiffness is switched off, as `wheelset::point_forces` puts them).
fn normal_resultant(patches: &[WheelPatches; 2], roll: f64, gravitational: bool) -> [f64; 2] {
    let mut out = [0.0; 2];
    let roll = roll.sin_cos();
    for (j, wheel) in patches.iter().enumerate() {
        let sigma = if j == 0 { 1.0 } else { -1.0 };
        for p in wheel.iter() {
            let [sd, cd] = p.angle_sin_cos;
            let n = if gravitational {
                [0.0, -sigma * sd, cd]
            } else {
                [0.0, 0.0, 1.0]
            };
            let f = [0.0, p.normal_force_n * n[1], p.normal_force_n * n[2]];
            let d = contact_point_at(sigma, &p.contact, roll);
            out[0] += f[2];
            out[1] += d[1] * f[2] - d[2] * f[1];
        }
    }
    out
}

impl WheelsetModel<'_> {
    /// The pose `x = (z, ψ)` at which the patches' normal forces carry `target` (vertical
    /// force, N; roll moment about the centre, N·m): Newton's method from `x` (its patches in
    /// `found` where `known`) with the Jacobian `jacobian` (differences where there is none,
    /// kept for the passes after, evaluated into `spare`), until a step moves the height by
    /// less than `tolerance_m` (m; the roll by less than it over 1 m). Leaves the patches
    /// there in `found`.
    #[allow(clippy::too_many_arguments)]
    fn normal_balance(
        &self,
        at: &PatchesAt<'_>,
        (x, jacobian): (&mut [f64; 2], &mut Option<[[f64; 2]; 2]>),
        found: &mut [WheelPatches; 2],
        known: bool,
        spare: &mut [WheelPatches; 2],
        (target, tolerance_m): ([f64; 2], f64),
    ) -> Result<(), DynamicsError> {
        let gravitational = self.effects.gravitational_stiffness;
        let residual = |patches: &[WheelPatches; 2], x: &[f64; 2]| {
            let r = normal_resultant(patches, x[1], gravitational);
            [r[0] - target[0], r[1] - target[1]]
        };
        let scaled = |r: &[f64; 2]| (r[0].abs().max(r[1].abs())) / target[0].abs().max(1.0);
        if !known {
            at(x, found)?;
        }
        let mut r = residual(found, x);
        // The smallest residual so far (over the load, the moment over 1 m) and its pose.
        let mut best = (scaled(&r), *x);
        for iteration in 0..MAX_ITERATIONS {
            // A kept Jacobian that converges slowly is renewed.
            if iteration % REFRESH == REFRESH - 1 {
                *jacobian = None;
            }
            // Where the contact's own small discontinuities (a patch split at its cut) hold
            // the steps above the tolerance, a residual below STALL_TOLERANCE of the load is the
            // balance.
            if iteration >= 2 * REFRESH && best.0 < STALL_TOLERANCE {
                if *x != best.1 {
                    *x = best.1;
                    at(x, found)?;
                }
                return Ok(());
            }
            let j = match *jacobian {
                Some(j) => j,
                None => {
                    let mut j = [[0.0; 2]; 2];
                    for k in 0..2 {
                        let mut xs = *x;
                        xs[k] += JACOBIAN_STEP[k];
                        at(&xs, spare)?;
                        let rs = residual(spare, &xs);
                        for (i, row) in j.iter_mut().enumerate() {
                            row[k] = (rs[i] - r[i]) / JACOBIAN_STEP[k];
                        }
                    }
                    *jacobian = Some(j);
                    j
                }
            };
            let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
            if !(det.is_finite() && det != 0.0) {
                return Err(DynamicsError::Balance("its Jacobian is singular"));
            }
            let dz = -(j[1][1] * r[0] - j[0][1] * r[1]) / det;
            let droll = -(j[0][0] * r[1] - j[1][0] * r[0]) / det;
            // Where the next step is below the tolerance, the pose is the balance.
            if dz.abs() < tolerance_m && droll.abs() < tolerance_m {
                return Ok(());
            }
            if step(at, x, [dz, droll], found)? {
                *jacobian = None;
            }
            r = residual(found, x);
            if scaled(&r) < best.0 {
                best = (scaled(&r), *x);
            }
        }
        Err(no_balance(found))
    }

    /// The balance by passes from `st` (left at the result, its Jacobian dropped: the next
    /// joint Newton takes its own): the contact forces there, written into
    /// `buffers.forces[0]`, the patches into `buffers.patches[0]` (holding those at `st`'s pose
    /// on entry where `known`).
    pub(super) fn settle_by_passes(
        &self,
        held: &Held<'_>,
        st: &mut BalanceState,
        buffers: &mut Buffers,
        mut known: bool,
        precision: Precision,
    ) -> Result<(), DynamicsError> {
        let load = self.inertia.load_n;
        let (tolerance_m, spin_tolerance) = precision.tolerances();
        let pass_tolerance = pass_tolerance(precision);
        let Buffers {
            patches: [patches, spare],
            forces: [forces, _],
        } = buffers;
        let (mut x, mut jacobian) = ([st.x[0], st.x[1]], None);
        let (mut creep_share, mut spin) = ([0.0; 2], st.x[2]);
        // The last pass's spin and axle moment.
        let mut last: Option<(f64, f64)> = None;
        for pass in 0..MAX_PASSES {
            let target = [load - creep_share[0], -creep_share[1] - held.gyro_roll_n_m];
            let unknowns = (&mut x, &mut jacobian);
            let at = held.at;
            self.normal_balance(at, unknowns, patches, known, spare, (target, tolerance_m))?;
            // The patches at `x` (this pass's balance), the next balance's start.
            known = true;
            // The contact forces there, into `forces` (the joint residual's vector is not used).
            self.residual(held, patches, &[x[0], x[1], spin], forces)?;
            let normal = normal_resultant(patches, x[1], self.effects.gravitational_stiffness);
            let share = [
                forces.force_n[2] - normal[0],
                forces.moment_n_m[0] - normal[1],
            ];
            // The linear law's slope, then the secant of the last two passes (the saturated
            // law's own).
            let linear = self.axle_moment_slope(forces, held.m.yaw_rad, x[1], true);
            let slope = match last {
                Some((w0, m0)) if spin != w0 => {
                    let secant = (forces.axle_moment_n_m - m0) / (spin - w0);
                    if secant < 0.0 { secant } else { linear }
                }
                _ => linear,
            };
            last = Some((spin, forces.axle_moment_n_m));
            let step = if slope < 0.0 {
                -forces.axle_moment_n_m / slope
            } else {
                0.0
            };
            let settled = (share[0] - creep_share[0]).abs() < pass_tolerance * load
                && (share[1] - creep_share[1]).abs() < pass_tolerance * load
                && step.abs() < spin_tolerance;
            creep_share = share;
            // The last pass stands where they do not settle (as the balance by passes always
            // had it).
            if settled || pass == MAX_PASSES - 1 {
                // The forces are those at `spin`: the state kept is theirs.
                *st = BalanceState {
                    x: [x[0], x[1], spin],
                    jacobian: None,
                };
                break;
            }
            spin += step;
        }
        Ok(())
    }
}
