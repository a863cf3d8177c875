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

use crate::contact::elastic::{
    ElasticProfileContact, ElasticScratch, Evaluation, WheelPatches, WheelsetPose,
};
use crate::contact::flange::FLANGE_CONTACT_ANGLE_RAD;
use crate::contact::{ContactError, WheelsetContact};
use crate::numerics::dense;
use crate::vehicle::wheelset::dynamics::{
    DynamicsError, WheelsetEquations, WheelsetModel, WheelsetMotion,
};
use crate::vehicle::wheelset::elastic::{
    ElasticState, elastic_wheelset_forces_into, static_sink_m,
};
use crate::vehicle::wheelset::{Motion, WheelsetForces};
use std::cell::RefCell;

mod passes;

thread_local! {
    /// The strip scan's buffers (one per thread of work: the equations stay a shared,
    /// copyable description).
    static SCRATCH: RefCell<ElasticScratch> = RefCell::new(ElasticScratch::default());
    /// Both wheels' patches and their creep forces at the balance's pose, and a spare set of
    /// each for its Jacobian's differences (kept per thread: 8 kB that would otherwise be set
    /// up, returned and moved at every evaluation).
    static BUFFERS: RefCell<Buffers> = RefCell::new(Buffers {
        patches: [[WheelPatches::NONE; 2]; 2],
        forces: [WheelsetForces::none(), WheelsetForces::none()],
    });
}

/// [`BUFFERS`]' contents: `[0]` at the balance's pose, `[1]` the spare.
struct Buffers {
    patches: [[WheelPatches; 2]; 2],
    forces: [WheelsetForces; 2],
}

/// Newton iterations of a balance by passes at most (each evaluates both wheels' patches).
const MAX_ITERATIONS: usize = 30;
/// Iterations of the joint Newton at most (each evaluates both wheels' patches and their creep
/// forces; from a warm start it takes one or two): beyond them from a warm start the passes take
/// over, after the passes their balance stands.
const WARM_ITERATIONS: usize = 10;
/// The balance is solved when a Newton step moves the spin perturbation `ω` by less than this
/// (and the height and roll by less than [`TOLERANCE_M`]).
const SPIN_TOLERANCE: f64 = 1e-12;
/// A residual (the vertical force over the load; the roll and axle moments over the load
/// times 1 m) accepted where the Newton steps stall: 1e-5, a few times the jump of the roll
/// moment where a patch splits.
const STALL_TOLERANCE: f64 = 1e-5;
/// A wheel that carries less than this share of the normal forces where the balance fails has
/// lifted (raildyn's convention: at 80 m/s on S1002/60E1 1:40 the balance failed with the
/// lighter wheel above it, docs/model.md §13.4).
const LIFT_SHARE: f64 = 0.05;
/// The largest Newton step: 50 µm in height, 0.1 mrad in roll (the static approach is about
/// 0.1 mm).
const MAX_STEP: [f64; 2] = [5e-5, 1e-4];
/// Newton steps on a kept Jacobian before it is renewed (a choice, not tuned: a warm balance
/// converges in one step on a kept Jacobian in most evaluations, so the renewal acts only where
/// a start is poor).
const REFRESH: usize = 3;
/// Difference steps of the balance's Jacobian: 10 nm in height, 10 nrad in roll, 1e-8 in `ω`
/// (a choice: `ω` is of the order of a rolling-radius difference over `r0`, 4.5e-3 on the flange
/// root of a 300 m curve, so 1e-8 moves the creepages by a part in 1e5, far above round-off and
/// far inside the creep law's curvature).
const JACOBIAN_STEP: [f64; 3] = [1e-8, 1e-8, 1e-8];
/// The balance is solved when a Newton step moves the height by less than this (m; the roll
/// by less than this over 1 m).
const TOLERANCE_M: f64 = 1e-13;

/// How closely the balance is solved: to round-off for the integrator, whose step-size control
/// needs a right-hand side smooth to its tolerances (the states' 1e-9 m), or to what an output
/// can show.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub(crate) enum Precision {
    /// The equations of motion: [`TOLERANCE_M`], [`SPIN_TOLERANCE`].
    #[default]
    Motion,
    /// A sampled output (the wheel forces of a time series): the height and roll to 0.1 nm
    /// (under 0.1 N of a wheel's load on a contact stiffness near 1e9 N/m), the spin
    /// perturbation to 1e-10 — four orders below the table's own deviation from the direct
    /// search (docs/model.md §12.9: 0.97 % of a wheel's load), at about half the cost of a
    /// sample (docs/PERFORMANCE.md).
    Output,
    /// Steady curving's equilibrium (`analysis::curving::vehicle`): the elastic balance as for
    /// the motion; the rigid contact's normal loads and spin balanced to round-off rather than
    /// by a fixed number of passes.
    Steady,
}

impl Precision {
    /// `(step tolerance (m), spin tolerance)`.
    fn tolerances(self) -> (f64, f64) {
        match self {
            Precision::Motion | Precision::Steady => (TOLERANCE_M, SPIN_TOLERANCE),
            Precision::Output => (1e-10, 1e-10),
        }
    }
}

/// The balance's unknowns between calls: `x = (z, ψ, ω)` (m, rad, –) and the Jacobian kept.
#[derive(Debug, Clone, Copy)]
pub(crate) struct BalanceState {
    x: [f64; 3],
    jacobian: Option<[[f64; 3]; 3]>,
}

/// The last call's balance: the start of the next.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ElasticWarm {
    balance: BalanceState,
    /// The rigid contact's `(z, ψ)` at the same `(y, α)`: the next start moves with the rigid
    /// geometry's change.
    rigid: [f64; 2],
}

/// What the elastic equations take from the rigid evaluation at `(y, α)`.
pub(in crate::vehicle) struct RigidStart<'c> {
    /// The rigid contact at `(y, α)`: the balance's starting pose.
    pub contact: &'c WheelsetContact,
    /// `Γ_q = (∂ψ/∂y, ∂ψ/∂α)` of the rigid geometry.
    pub roll_q: [f64; 2],
    /// The creepages' motion (the wheelset's velocities, the track's curvature).
    pub motion: Motion,
    /// The gauge's excess over the nominal at the wheelset, m (+ wider).
    pub widening_m: f64,
}

/// Both wheels' patches at `x = (z, ψ)` (the wheelset's `(y, α)` and the gauge fixed), written
/// into the buffer (two wheels' patches are about 2 kB: they are written in place, not moved).
type PatchesAt<'a> = dyn Fn(&[f64; 2], &mut [WheelPatches; 2]) -> Result<(), ContactError> + 'a;

/// What a balance holds fixed: the patches at `(z, ψ)`, the wheelset's `(y, α)`, the
/// creepages' motion, and the gyroscopic roll moment `Iy·Ω·α̇` (N·m).
struct Held<'a> {
    at: &'a PatchesAt<'a>,
    m: &'a WheelsetMotion,
    motion: &'a Motion,
    gyro_roll_n_m: f64,
}

/// The height and roll `(z, ψ)` of the balance's unknowns `(z, ψ, ω)`.
fn height_roll(x: &[f64; 3]) -> [f64; 2] {
    [x[0], x[1]]
}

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
    let how = Evaluation {
        widening_m,
        ..Default::default()
    };
    SCRATCH.with(|s| elastic.evaluate(pose, &how, &mut s.borrow_mut(), out))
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
/// takes a wheel beyond its profiles) is halved until they are not, twenty times at most. The
/// patches at the new `x` into `out`; `true` where the step was halved (a Jacobian kept from
/// before is then to be renewed).
fn step(
    at: &PatchesAt<'_>,
    x: &mut [f64; 2],
    dx: [f64; 2],
    out: &mut [WheelPatches; 2],
) -> Result<bool, DynamicsError> {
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
                return Ok(halvings > 0);
            }
            Err(e) if halvings == 20 => return Err(e.into()),
            Err(_) => {
                dz *= 0.5;
                droll *= 0.5;
                halvings += 1;
            }
        }
    }
}

/// Why a balance found none, from the patches where it stopped: the more loaded wheel on its
/// flange climbs it, whether or not the other wheel has lifted yet (the climb is the cause;
/// which of the two a failed iteration shows last depends on where its last step went,
/// docs/model.md §13.4); without a patch on one wheel (or with under LIFT_SHARE of the load)
/// the balance rests on the other wheel alone, its Jacobian near singular: where its patches
/// cannot carry the load's roll moment the wheelset rolls over (wheel lift).
fn no_balance(found: &[WheelPatches; 2]) -> DynamicsError {
    if let Some(climb) = flange_climb(found) {
        return climb;
    }
    let loads = [found[0].normal_force_n(), found[1].normal_force_n()];
    let total = loads[0] + loads[1];
    if let Some(j) = (0..2).find(|&j| loads[j].is_nan() || loads[j] < LIFT_SHARE * total) {
        return DynamicsError::WheelLift {
            wheel: wheel_name(j),
        };
    }
    DynamicsError::Balance("the vertical and roll balance did not converge")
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

    /// The contact forces at `x = (z, ψ, ω)` from both wheels' `patches` there, into `out`,
    /// and the balance's residual: the vertical force less the load (N), the roll moment about
    /// the centre with the gyroscopic moment (N·m), the axle moment (N·m).
    fn residual(
        &self,
        held: &Held<'_>,
        patches: &[WheelPatches; 2],
        x: &[f64; 3],
        out: &mut WheelsetForces,
    ) -> Result<[f64; 3], DynamicsError> {
        let state = ElasticState {
            y_m: held.m.y_m,
            yaw_rad: held.m.yaw_rad,
            roll_rad: x[1],
            spin_perturbation: x[2],
        };
        elastic_wheelset_forces_into(
            [&patches[0], &patches[1]],
            &state,
            held.motion,
            self.rolling_radius_m,
            self.creep,
            self.effects,
            out,
        )?;
        Ok([
            out.force_n[2] - self.inertia.load_n,
            out.moment_n_m[0] + held.gyro_roll_n_m,
            out.axle_moment_n_m,
        ])
    }

    /// The joint balance's Jacobian at `x` with the residual `r`, the patches `found` and the
    /// contact forces `forces` there, by differences (the height's and roll's patches into
    /// `spare`, their forces into `spare_forces`). Where the axle moment does not fall with the
    /// spin (the longitudinal creep forces saturated, as at a start pressed deep into the rail),
    /// its slope is the linear law's, as it falls for a free axle.
    fn joint_jacobian(
        &self,
        held: &Held<'_>,
        (found, forces): (&[WheelPatches; 2], &WheelsetForces),
        (x, r): (&[f64; 3], &[f64; 3]),
        (spare, spare_forces): (&mut [WheelPatches; 2], &mut WheelsetForces),
    ) -> Result<[[f64; 3]; 3], DynamicsError> {
        let mut j = [[0.0; 3]; 3];
        for k in 0..3 {
            let mut xs = *x;
            xs[k] += JACOBIAN_STEP[k];
            // The spin moves the creep forces alone: the patches stay.
            let patches = if k < 2 {
                (held.at)(&height_roll(&xs), spare)?;
                &*spare
            } else {
                found
            };
            let rs = self.residual(held, patches, &xs, spare_forces)?;
            for (i, row) in j.iter_mut().enumerate() {
                row[k] = (rs[i] - r[i]) / JACOBIAN_STEP[k];
            }
        }
        if j[2][2] >= 0.0 || j[2][2].is_nan() {
            j[2][2] = self.axle_moment_slope(forces, held.m.yaw_rad, x[1], true);
        }
        Ok(j)
    }

    /// [`WheelsetModel::joint_newton`] from `st`, which takes its result where it converges
    /// (`true`) and stays as it was where it does not (`false`; the buffers then hold its last
    /// iterate's patches and forces).
    fn settle(
        &self,
        held: &Held<'_>,
        st: &mut BalanceState,
        buffers: &mut Buffers,
        precision: Precision,
    ) -> bool {
        let mut trial = *st;
        let solved = self
            .joint_newton(held, &mut trial, buffers, precision)
            .is_ok();
        if solved {
            *st = trial;
        }
        solved
    }

    /// The balance from `st` (left at the result) of the wheelset's vertical force, roll moment
    /// and axle moment — the patches' normal and creep forces against the load, the gyroscopic
    /// roll moment and a free axle: Newton's method on `(z, ψ, ω)` with the Jacobian
    /// `st.jacobian` (differences where there is none, kept for the calls after), until a step
    /// moves the height by less than the precision's tolerance (m; the roll by less than it
    /// over 1 m) and `ω` by less than its spin tolerance, in [`WARM_ITERATIONS`] at most. The
    /// patches and contact forces there into `buffers.patches[0]` and `buffers.forces[0]`; the
    /// `[1]`s take the Jacobian's differences.
    fn joint_newton(
        &self,
        held: &Held<'_>,
        st: &mut BalanceState,
        buffers: &mut Buffers,
        precision: Precision,
    ) -> Result<(), DynamicsError> {
        let (tolerance_m, spin_tolerance) = precision.tolerances();
        let Buffers {
            patches: [found, spare],
            forces: [forces, spare_forces],
        } = buffers;
        let at = held.at;
        let scaled = |r: &[f64; 3]| {
            r.iter().fold(0.0f64, |a, v| a.max(v.abs())) / self.inertia.load_n.abs().max(1.0)
        };
        at(&height_roll(&st.x), found)?;
        let mut r = self.residual(held, found, &st.x, forces)?;
        // The smallest residual so far and its pose.
        let mut best = (scaled(&r), st.x);
        let mut jacobian_at =
            |found: &[WheelPatches; 2], forces: &WheelsetForces, x: &[f64; 3], r: &[f64; 3]| {
                self.joint_jacobian(
                    held,
                    (found, forces),
                    (x, r),
                    (&mut *spare, &mut *spare_forces),
                )
            };
        let newton = |j: [[f64; 3]; 3], r: &[f64; 3]| {
            let mut dx = r.map(|v| -v);
            match dense::solve(j, &mut dx) {
                Some(()) if dx.iter().all(|v| v.is_finite()) => Ok(dx),
                _ => Err(DynamicsError::Balance("its Jacobian is singular")),
            }
        };
        // Where the next step is below the tolerances, the pose is the balance.
        let converged = |dx: &[f64; 3]| {
            dx[0].abs() < tolerance_m && dx[1].abs() < tolerance_m && dx[2].abs() < spin_tolerance
        };
        for iteration in 0..WARM_ITERATIONS {
            // Where the contact's own small discontinuities (a patch split at its cut) hold
            // the steps above the tolerance, a residual below STALL_TOLERANCE is the balance.
            if iteration >= 2 * REFRESH && best.0 < STALL_TOLERANCE {
                if st.x != best.1 {
                    st.x = best.1;
                    at(&height_roll(&st.x), found)?;
                    self.residual(held, found, &st.x, forces)?;
                }
                return Ok(());
            }
            let (mut dx, kept) = match st.jacobian {
                Some(j) => (newton(j, &r)?, true),
                None => {
                    let j = jacobian_at(found, forces, &st.x, &r)?;
                    st.jacobian = Some(j);
                    (newton(j, &r)?, false)
                }
            };
            if converged(&dx) {
                return Ok(());
            }
            // A kept Jacobian that converges slowly is renewed.
            if kept && iteration % REFRESH == REFRESH - 1 {
                let j = jacobian_at(found, forces, &st.x, &r)?;
                st.jacobian = Some(j);
                dx = newton(j, &r)?;
                if converged(&dx) {
                    return Ok(());
                }
            }
            let mut xy = height_roll(&st.x);
            if step(at, &mut xy, [dx[0], dx[1]], found)? {
                st.jacobian = None;
            }
            st.x = [xy[0], xy[1], st.x[2] + dx[2]];
            r = self.residual(held, found, &st.x, forces)?;
            if scaled(&r) < best.0 {
                best = (scaled(&r), st.x);
            }
        }
        Err(no_balance(found))
    }

    /// The equations of motion in elastic contact at `m`, speed `V` (m/s), from the rigid
    /// evaluation `rigid` (module documentation).
    pub(in crate::vehicle) fn elastic_equations(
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
            Some(w) => BalanceState {
                x: [
                    w.balance.x[0] + c.centre_height_m - w.rigid[0],
                    w.balance.x[1] + c.roll_rad - w.rigid[1],
                    w.balance.x[2],
                ],
                ..w.balance
            },
            None => {
                let [z, roll] = touching(at, self.cold_pose(c), &mut buffers.patches[0])?;
                BalanceState {
                    x: [z, roll, 0.0],
                    jacobian: None,
                }
            }
        };
        let held = Held {
            at,
            m,
            motion: &rigid.motion,
            gyro_roll_n_m: h * rate,
        };
        // From a warm start the joint Newton; from a cold one, or where that fails from the
        // warm start, the passes, polished by the joint Newton: in flange contact their creep
        // share alternates from a cold start and stands unsettled after the last pass (tens of
        // newtons off on the 300 m curve's flange root). Where the Newton fails after them, the
        // passes' balance stands, its patches and forces evaluated again.
        if !(warm.is_some() && self.settle(&held, &mut st, buffers, precision)) {
            self.settle_by_passes(&held, &mut st, buffers, known, precision)?;
            if !self.settle(&held, &mut st, buffers, precision) {
                at(&height_roll(&st.x), &mut buffers.patches[0])?;
                let Buffers {
                    patches: [found, _],
                    forces: [forces, _],
                } = buffers;
                self.residual(&held, found, &st.x, forces)?;
            }
        }
        let contact = &buffers.forces[0];
        let balanced = st.x;
        *warm = Some(ElasticWarm {
            balance: st,
            rigid: [c.centre_height_m, c.roll_rad],
        });
        // With z and ψ coordinates of their own, the generalised forces on y and α are the
        // rails' lateral force and yaw moment about the centre: the resultants, which carry a
        // partly cut pair's blend toward its union (its force and its moment with the union's
        // lever arm, `wheelset::elastic::blend`). Summing each patch's own force on its own lever
        // arm instead (`contact_forces`) left out the blend's moment: 25 N·m of the leading
        // wheelset's yaw moment at 1 000 m on a 1.439 m gauge, 0.3 % of its yaw in equilibrium
        // (docs/model.md §13.4).
        let mut q = [contact.force_n[1], contact.moment_n_m[2]];
        q[1] -= h * roll_rate;
        Ok(WheelsetEquations {
            mass: self.mass(rigid.roll_q),
            force: q,
            contact: *contact,
            spin_perturbation: balanced[2],
            height_roll: Some([balanced[0], balanced[1]]),
        })
    }
}
