//! A wheelset's equations of motion in elastic multi-point contact (`contact::elastic`, real
//! profiles): every patch of both wheels carries its own normal force from its
//! interpenetration and its own creep forces, so the tread, the flange root and the flange share
//! the load continuously instead of the rigid contact point jumping to the flange.
//!
//! The height `z` and roll `ψ` are no longer tied to `(y, α)` by the rigid geometry: at every
//! evaluation they solve the wheelset's vertical and roll balance — the patches' normal and
//! creep forces against the load, with the spin's gyroscopic roll moment `Iy·Ω·α̇` — as steady
//! curving solves them (docs/model.md §13.4). They are quasi-static: the wheelset's vertical and
//! roll inertia against the contact stiffness (k ≈ 1e9 N/m on 1 500 kg: near 130 Hz) is left
//! out, as the paper's model has no vertical dynamics. With `z` and `ψ` independent coordinates
//! in balance, the generalised forces on `y` and `α` are the rails' lateral force and yaw
//! moment (no `W·g·z_q` term: the normal forces' lateral components carry the gravitational
//! stiffness themselves). The velocities `ż`, `ψ̇` that enter the creepages, and the roll
//! inertia's share of the mass, are the rigid geometry's (`z_q·q̇`, `Γ_q·q̇`): they differ from
//! the elastic ones by the change of the contact's deflection along the motion.

use super::dynamics::{
    DynamicsError, WheelsetEquations, WheelsetModel, WheelsetMotion, contact_point_at,
};
use super::wheelset::{Motion, WheelsetForces};
use super::wheelset_elastic::{ElasticState, elastic_wheelset_forces_into, static_sink_m};
use crate::contact::elastic::{ElasticProfileContact, ElasticScratch, WheelPatches, WheelsetPose};
use crate::contact::flange::FLANGE_CONTACT_ANGLE_RAD;
use crate::contact::{ContactError, WheelsetContact};
use std::cell::RefCell;

thread_local! {
    /// The strip scan's buffers (one per thread of work: the equations stay a shared,
    /// copyable description).
    static SCRATCH: RefCell<ElasticScratch> = RefCell::new(ElasticScratch::default());
    /// Both wheels' patches at the balance's pose, a spare set for its Jacobian's differences
    /// and the creep forces of the last pass (kept per thread: 6 kB that would otherwise be set
    /// up, returned and moved at every evaluation).
    static BUFFERS: RefCell<Buffers> = RefCell::new(Buffers {
        patches: [[WheelPatches::NONE; 2]; 2],
        forces: WheelsetForces::none(),
    });
}

/// [`BUFFERS`]' contents.
struct Buffers {
    patches: [[WheelPatches; 2]; 2],
    forces: WheelsetForces,
}

/// Newton iterations of the balance at most (each evaluates both wheels' patches).
const MAX_ITERATIONS: usize = 30;
/// Passes of the creep forces' share of the balance and of the spin at most: they repeat
/// until the creep forces' vertical force and roll moment (over 1 m) move by less than
/// `PASS_TOLERANCE` of the load and the spin perturbation by less than `SPIN_TOLERANCE`.
const MAX_PASSES: usize = 8;
const PASS_TOLERANCE: f64 = 1e-8;
const SPIN_TOLERANCE: f64 = 1e-12;
/// A residual (over the load; the roll moment's over the load times 1 m) accepted where the
/// Newton steps stall: 1e-5, a few times the jump of the roll moment where a patch splits.
const STALL_TOLERANCE: f64 = 1e-5;
/// A wheel that carries less than this share of the normal forces where the balance fails has
/// lifted (raildyn's convention: at 80 m/s on S1002/60E1 1:40 the balance failed with the
/// lighter wheel above it, docs/model.md §13.4).
const LIFT_SHARE: f64 = 0.05;
/// The largest Newton step: 50 µm in height, 0.1 mrad in roll (the static approach is about
/// 0.1 mm).
const MAX_STEP: [f64; 2] = [5e-5, 1e-4];
/// Newton steps on a kept Jacobian before it is renewed (a choice, not tuned: a warm balance
/// converges in 1.4 steps on average, so the renewal acts only where a start is poor).
const REFRESH: usize = 3;
/// Difference steps of the balance's Jacobian: 10 nm in height, 10 nrad in roll.
const JACOBIAN_STEP: [f64; 2] = [1e-8, 1e-8];
/// The balance is solved when a Newton step moves the height by less than this (m; the roll
/// by less than this over 1 m).
const TOLERANCE_M: f64 = 1e-13;

/// How closely the balance is solved: to round-off for the integrator, whose step-size control
/// needs a right-hand side smooth to its tolerances (the states' 1e-9 m), or to what an output
/// can show.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub(crate) enum Precision {
    /// The equations of motion: [`TOLERANCE_M`], [`PASS_TOLERANCE`], [`SPIN_TOLERANCE`].
    #[default]
    Motion,
    /// A sampled output (the wheel forces of a time series): the height and roll to 0.1 nm
    /// (under 0.1 N of a wheel's load on a contact stiffness near 1e9 N/m), the passes to 1e-6
    /// of the load, the spin perturbation to 1e-10 — four orders below the table's own
    /// deviation from the direct search (docs/model.md §12.9: 0.97 % of a wheel's load), at
    /// about half the cost of a sample (docs/PERFORMANCE.md).
    Output,
}

impl Precision {
    /// `(step tolerance (m), pass tolerance (of the load), spin tolerance)`.
    fn tolerances(self) -> (f64, f64, f64) {
        match self {
            Precision::Motion => (TOLERANCE_M, PASS_TOLERANCE, SPIN_TOLERANCE),
            Precision::Output => (1e-10, 1e-6, 1e-10),
        }
    }
}

/// The balance's unknowns between passes and between calls: `(z, ψ)`, the Jacobian kept, the
/// creep forces' vertical force and roll moment (N, N·m), `ω`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PassState {
    x: [f64; 2],
    jacobian: Option<[[f64; 2]; 2]>,
    creep_share: [f64; 2],
    spin: f64,
}

/// The last call's balance: the start of the next.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ElasticWarm {
    pass: PassState,
    /// The rigid contact's `(z, ψ)` at the same `(y, α)`: the next start moves with the rigid
    /// geometry's change.
    rigid: [f64; 2],
}

/// What the elastic equations take from the rigid evaluation at `(y, α)`.
pub(super) struct RigidStart<'c> {
    /// The rigid contact at `(y, α)`: the balance's starting pose.
    pub contact: &'c WheelsetContact,
    /// `Γ_q = (∂ψ/∂y, ∂ψ/∂α)` of the rigid geometry.
    pub roll_q: [f64; 2],
    /// The creepages' motion (the wheelset's velocities, the track's curvature).
    pub motion: Motion,
    /// The gauge's excess over the nominal at the wheelset, m (+ wider).
    pub widening_m: f64,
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

/// Both wheels' patches at `x = (z, ψ)` (the wheelset's `(y, α)` and the gauge fixed), written
/// into the buffer (two wheels' patches are about 2 kB: they are written in place, not moved).
type PatchesAt<'a> = dyn Fn(&[f64; 2], &mut [WheelPatches; 2]) -> Result<(), ContactError> + 'a;

/// The wheelset's pose at `m`'s `(y, α)` with `x = (z, ψ)`.
fn pose(m: &WheelsetMotion, x: &[f64; 2]) -> WheelsetPose {
    WheelsetPose {
        y_m: m.y_m,
        z_m: x[0],
        roll_rad: x[1],
        yaw_rad: m.yaw_rad,
    }
}

/// Both wheels' patches at `pose` on a gauge `widening_m` over the nominal, into `out`.
fn patches(
    elastic: &ElasticProfileContact,
    pose: &WheelsetPose,
    widening_m: f64,
    out: &mut [WheelPatches; 2],
) -> Result<(), ContactError> {
    SCRATCH.with(|s| elastic.wheels_on_gauge_into(pose, widening_m, &mut s.borrow_mut(), out))
}

/// Where the balance fails with the more loaded wheel's heaviest patch on its flange (a contact
/// angle of [`FLANGE_CONTACT_ANGLE_RAD`] or more): the wheel climbs its flange. There the creep
/// forces on the steep flank carry a growing share of the load as the wheel rises, the other
/// wheel unloads, and the quasi-static height and roll run up the flank with no balance to hold
/// them: a derailment by flange climbing, or a flange impact whose rebound needs the
/// wheelset's vertical and roll inertia, which this model leaves out (module documentation).
/// Seen on the restrained wheelset at 50 m/s on S1002/60E1 without rail inclination
/// (docs/model.md §13.4). Asked before the wheel-lift check: a wheel without a patch (whose
/// empty sum is −0) or with a NaN load carries nothing.
fn flange_climb(patches: &[WheelPatches; 2]) -> Option<DynamicsError> {
    let load = |j: usize| {
        let n: f64 = patches[j].normal_force_n();
        if n > 0.0 { n } else { 0.0 }
    };
    let loads = [load(0), load(1)];
    let j = usize::from(loads[1] > loads[0]);
    let heaviest = patches[j]
        .iter()
        .max_by(|a, b| a.normal_force_n.total_cmp(&b.normal_force_n))?;
    let angle = heaviest.contact.contact_angle_rad.abs();
    (angle >= FLANGE_CONTACT_ANGLE_RAD).then_some(DynamicsError::FlangeClimb {
        wheel: wheel_name(j),
        contact_angle_rad: angle,
        normal_n: loads[j],
        other_normal_n: loads[1 - j],
    })
}

/// Wheel j's name: 0 left, 1 right.
fn wheel_name(j: usize) -> &'static str {
    if j == 0 { "left" } else { "right" }
}

/// A cold start `x` lowered, where a wheel does not touch its rail there (as on a gauge wider
/// than the rigid table's), in steps of 20 µm until both do (10 mm at most); `out` holds the
/// patches there.
fn touching(
    at: &PatchesAt<'_>,
    mut x: [f64; 2],
    out: &mut [WheelPatches; 2],
) -> Result<[f64; 2], DynamicsError> {
    for _ in 0..500 {
        at(&x, out)?;
        if !out[0].is_empty() && !out[1].is_empty() {
            return Ok(x);
        }
        x[0] -= 2e-5;
    }
    Err(DynamicsError::Balance(
        "the wheels do not touch their rails within 10 mm below the rigid contact",
    ))
}

/// Moves `x` by `dx`, held to MAX_STEP; a step whose patches `at` refuses (an overshoot that
/// takes a wheel beyond its profiles) is halved until they are not, twenty times at most (the
/// Jacobian renewed). The patches at the new `x` into `out`.
fn step(
    at: &PatchesAt<'_>,
    x: &mut [f64; 2],
    dx: [f64; 2],
    jacobian: &mut Option<[[f64; 2]; 2]>,
    out: &mut [WheelPatches; 2],
) -> Result<(), DynamicsError> {
    let scale = (dx[0].abs() / MAX_STEP[0])
        .max(dx[1].abs() / MAX_STEP[1])
        .max(1.0);
    let (mut dz, mut droll) = (dx[0] / scale, dx[1] / scale);
    let mut halvings = 0;
    loop {
        let trial = [x[0] + dz, x[1] + droll];
        match at(&trial, out) {
            Ok(()) => {
                *x = trial;
                return Ok(());
            }
            Err(e) if halvings == 20 => return Err(e.into()),
            Err(_) => {
                dz *= 0.5;
                droll *= 0.5;
                halvings += 1;
                *jacobian = None;
            }
        }
    }
}

impl WheelsetModel<'_> {
    /// A cold start: the rigid contact `c`'s height and roll, sunk by the static half load's
    /// Hertz approach at its tread's (the flatter wheel's) curvatures.
    fn cold_pose(&self, c: &WheelsetContact) -> [f64; 2] {
        let tread = if c.left.contact_angle_rad.abs() <= c.right.contact_angle_rad.abs() {
            &c.left
        } else {
            &c.right
        };
        let sink = static_sink_m(tread, 0.5 * self.inertia.load_n, self.creep.material());
        [c.centre_height_m - sink, c.roll_rad]
    }

    /// The pose `(z, ψ)` from `st.x` at which the patches' normal forces carry `target`
    /// (vertical force, N; roll moment about the centre, N·m): Newton's method from `st.x` (its
    /// patches in `found` where `known`) with the Jacobian `st.jacobian` (differences where
    /// there is none, kept for the passes and calls after, evaluated into `spare`), until a step
    /// moves the height by less than `tolerance_m` (m; the roll by less than it over 1 m).
    /// Leaves the patches there in `found`.
    fn balance(
        &self,
        at: &PatchesAt<'_>,
        st: &mut PassState,
        found: &mut [WheelPatches; 2],
        known: bool,
        spare: &mut [WheelPatches; 2],
        (target, tolerance_m): ([f64; 2], f64),
    ) -> Result<(), DynamicsError> {
        let gravitational = self.effects.gravitational_stiffness;
        let PassState { x, jacobian, .. } = st;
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
            step(at, x, [dz, droll], jacobian, found)?;
            r = residual(found, x);
            if scaled(&r) < best.0 {
                best = (scaled(&r), *x);
            }
        }
        // The more loaded wheel on its flange: it climbs it, whether or not the other wheel
        // has lifted yet (the climb is the cause; which of the two a failed iteration shows
        // last depends on where its last step went, docs/model.md §13.4).
        if let Some(climb) = flange_climb(found) {
            return Err(climb);
        }
        // Without a patch on one wheel (or with under LIFT_SHARE of the load) both balances
        // rest on the other wheel alone, their Jacobian near singular: where its patches cannot
        // carry the load's roll moment the wheelset rolls over (wheel lift).
        let loads = [found[0].normal_force_n(), found[1].normal_force_n()];
        let total = loads[0] + loads[1];
        if let Some(j) = (0..2).find(|&j| loads[j].is_nan() || loads[j] < LIFT_SHARE * total) {
            return Err(DynamicsError::WheelLift {
                wheel: wheel_name(j),
            });
        }
        Err(DynamicsError::Balance(
            "the vertical and roll balance did not converge",
        ))
    }

    /// The balance of `(z, ψ)` and the passes of the creep forces' share and of the spin from
    /// `st` (left at the result), with the gyroscopic roll moment `gyro_roll_n_m`: the contact
    /// forces there, written into `buffers.forces`. `buffers.patches[0]` holds the patches at
    /// `st.x` where `known`; `buffers.patches[1]` takes the Jacobian's differences.
    #[allow(clippy::too_many_arguments)]
    fn settle(
        &self,
        at: &PatchesAt<'_>,
        m: &WheelsetMotion,
        motion: &Motion,
        gyro_roll_n_m: f64,
        st: &mut PassState,
        buffers: &mut Buffers,
        mut known: bool,
        precision: Precision,
    ) -> Result<(), DynamicsError> {
        let load = self.inertia.load_n;
        let (tolerance_m, pass_tolerance, spin_tolerance) = precision.tolerances();
        let mut passed = false;
        let Buffers {
            patches: [patches, spare],
            forces,
        } = buffers;
        // The last pass's spin and axle moment.
        let mut last: Option<(f64, f64)> = None;
        for _ in 0..MAX_PASSES {
            let target = [load - st.creep_share[0], -st.creep_share[1] - gyro_roll_n_m];
            self.balance(at, st, patches, known, spare, (target, tolerance_m))?;
            // The patches at `st.x` (this pass's balance), the next balance's start.
            known = true;
            let state = ElasticState {
                y_m: m.y_m,
                yaw_rad: m.yaw_rad,
                roll_rad: st.x[1],
                spin_perturbation: st.spin,
            };
            elastic_wheelset_forces_into(
                [&patches[0], &patches[1]],
                &state,
                motion,
                self.rolling_radius_m,
                self.creep,
                self.effects,
                forces,
            )?;
            let normal = normal_resultant(patches, st.x[1], self.effects.gravitational_stiffness);
            let share = [
                forces.force_n[2] - normal[0],
                forces.moment_n_m[0] - normal[1],
            ];
            // The linear law's slope, then the secant of the last two passes (the saturated
            // law's own).
            let linear = self.axle_moment_slope(forces, m.yaw_rad, st.x[1], true);
            let slope = match last {
                Some((w0, m0)) if st.spin != w0 => {
                    let secant = (forces.axle_moment_n_m - m0) / (st.spin - w0);
                    if secant < 0.0 { secant } else { linear }
                }
                _ => linear,
            };
            last = Some((st.spin, forces.axle_moment_n_m));
            let step = if slope < 0.0 {
                -forces.axle_moment_n_m / slope
            } else {
                0.0
            };
            let settled = (share[0] - st.creep_share[0]).abs() < pass_tolerance * load
                && (share[1] - st.creep_share[1]).abs() < pass_tolerance * load
                && step.abs() < spin_tolerance;
            st.creep_share = share;
            st.spin += step;
            passed = true;
            if settled {
                break;
            }
        }
        if passed {
            Ok(())
        } else {
            Err(DynamicsError::Balance("no pass"))
        }
    }

    /// The equations of motion in elastic contact at `m`, speed `V` (m/s), from the rigid
    /// evaluation `rigid` (module documentation).
    pub(super) fn elastic_equations(
        &self,
        elastic: &ElasticProfileContact,
        m: &WheelsetMotion,
        speed_m_s: f64,
        rigid: &RigidStart<'_>,
        warm: (&mut Option<ElasticWarm>, Precision),
    ) -> Result<WheelsetEquations, DynamicsError> {
        let [roll_y, roll_a] = rigid.roll_q;
        let (vy, rate) = (m.y_velocity_m_s, m.yaw_rate_rad_s);
        let roll_rate = roll_y * vy + roll_a * rate;
        let h = if self.effects.gyroscopic {
            self.inertia.spin_inertia_kg_m2 * speed_m_s / self.rolling_radius_m
        } else {
            0.0
        };
        let at = |x: &[f64; 2], out: &mut [WheelPatches; 2]| {
            patches(elastic, &pose(m, x), rigid.widening_m, out)
        };
        BUFFERS.with(|b| {
            let mut b = b.borrow_mut();
            self.elastic_settle(&at, m, rigid, warm, &mut b, [h, roll_rate])
        })
    }

    /// [`WheelsetModel::elastic_equations`] in the thread's patch buffers, with the spin's
    /// angular momentum `h = Iy·Ω` (N·m·s) and the roll rate `ψ̇` (rad/s).
    fn elastic_settle(
        &self,
        at: &PatchesAt<'_>,
        m: &WheelsetMotion,
        rigid: &RigidStart<'_>,
        (warm, precision): (&mut Option<ElasticWarm>, Precision),
        buffers: &mut Buffers,
        [h, roll_rate]: [f64; 2],
    ) -> Result<WheelsetEquations, DynamicsError> {
        let c = rigid.contact;
        let rate = m.yaw_rate_rad_s;
        // A cold start leaves the patches at its pose in `buffers[0]`.
        let known = warm.is_none();
        let mut st = match *warm {
            Some(w) => PassState {
                x: [
                    w.pass.x[0] + c.centre_height_m - w.rigid[0],
                    w.pass.x[1] + c.roll_rad - w.rigid[1],
                ],
                ..w.pass
            },
            None => PassState {
                x: touching(at, self.cold_pose(c), &mut buffers.patches[0])?,
                jacobian: None,
                creep_share: [0.0; 2],
                spin: 0.0,
            },
        };
        self.settle(
            at,
            m,
            &rigid.motion,
            h * rate,
            &mut st,
            buffers,
            known,
            precision,
        )?;
        let contact = &buffers.forces;
        // A balance that ends without a Jacobian (renewed after its last step) leaves the warm
        // start as it was.
        if st.jacobian.is_some() {
            *warm = Some(ElasticWarm {
                pass: st,
                rigid: [c.centre_height_m, c.roll_rad],
            });
        }
        // With z and ψ coordinates of their own, the generalised forces on y and α are the
        // rails' lateral force and yaw moment about the centre: the resultants, which carry a
        // partly cut pair's blend toward its union (its force and its moment with the union's
        // lever arm, `wheelset_elastic::blend`). Summing each patch's own force on its own lever
        // arm instead (`contact_forces`) left out the blend's moment: 25 N·m of the leading
        // wheelset's yaw moment at 1 000 m on a 1.439 m gauge, 0.3 % of its yaw in equilibrium
        // (docs/model.md §13.4).
        let mut q = [contact.force_n[1], contact.moment_n_m[2]];
        q[1] -= h * roll_rate;
        Ok(WheelsetEquations {
            mass: self.mass(rigid.roll_q),
            force: q,
            contact: *contact,
        })
    }
}
