//! Wheel–rail forces of a wheelset in elastic multi-point contact (`contact::elastic`): every
//! patch's creepages and forces, blended toward their union where a valley cuts two patches
//! only partly (docs/model.md §12.3).

use crate::contact::WheelContact;
use crate::contact::elastic::WheelPatches;
use crate::vehicle::Effects;
use crate::vehicle::wheelset::contact_cache::ContactCache;
use crate::vehicle::wheelset::{
    CreepModel, Kinematics, Motion, WheelResult, WheelsetError, WheelsetForces, point_forces_at,
    resultants_in_place,
};

/// How far a wheel sinks vertically into its rail under `wheel_load_n` N at the rigid contact
/// `wheel`: Hertz's approach along the normal for its curvatures (the lateral sum held to at
/// least 1 % of the rolling one) and material `(E Pa, ν)`, over cos δ; 50 µm where the contact
/// has no curvatures or Hertz fails. The elastic balances' starting point (steady curving's
/// cold start, the time domain's), not a result.
pub fn static_sink_m(wheel: &WheelContact, wheel_load_n: f64, (e, nu): (f64, f64)) -> f64 {
    let delta = wheel.contact_angle_rad;
    wheel
        .curvatures
        .and_then(|k| {
            let n = (wheel_load_n / delta.cos()).max(1.0);
            crate::creep::hertz(k.a_per_m(), k.b_per_m().max(1e-2 * k.a_per_m()), n, e, nu).ok()
        })
        .map_or(5e-5, |h| h.approach_m / delta.cos())
}

/// The pose and spin of a wheelset in elastic contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElasticState {
    /// `y`, lateral displacement relative to the local track centreline, m.
    pub y_m: f64,
    /// `α`, yaw relative to the local track tangent, rad.
    pub yaw_rad: f64,
    /// `ψ`, roll, rad.
    pub roll_rad: f64,
    /// `ω`: spin `Ω = (V/r0)·(1 + ω)`.
    pub spin_perturbation: f64,
}

/// Creepages and forces at every patch of both wheels in elastic contact (`patches`: left,
/// right), each patch with the normal load of its interpenetration.
pub fn elastic_wheelset_forces(
    patches: [&WheelPatches; 2],
    state: &ElasticState,
    motion: &Motion,
    rolling_radius_m: f64,
    creep: &CreepModel,
    effects: Effects,
) -> Result<WheelsetForces, WheelsetError> {
    let mut out = WheelsetForces::none();
    elastic_wheelset_forces_into(
        patches,
        state,
        motion,
        rolling_radius_m,
        creep,
        effects,
        &mut out,
    )?;
    Ok(out)
}

/// [`elastic_wheelset_forces`] written into `out` (a time integrator's buffer: both wheels'
/// results are about 2 kB, which a return by value copies). On an error `out` holds no
/// meaningful forces.
pub fn elastic_wheelset_forces_into(
    patches: [&WheelPatches; 2],
    state: &ElasticState,
    motion: &Motion,
    rolling_radius_m: f64,
    creep: &CreepModel,
    effects: Effects,
    out: &mut WheelsetForces,
) -> Result<(), WheelsetError> {
    elastic_wheelset_forces_reusing(
        patches,
        state,
        motion,
        rolling_radius_m,
        creep,
        effects,
        None,
        out,
    )
}

/// [`elastic_wheelset_forces_into`] reusing the Hertz ellipse and Kalker's coefficients of
/// `reuse` (forces of the same patches at another yaw or spin: a Jacobian's column) where a
/// patch's curvatures and load are those of the result at its place: the same numbers without
/// computing them again. Inlined into each caller: where `reuse` is `None`, as in
/// [`elastic_wheelset_forces_into`] (the time integrator's path), the reuse compiles away (the
/// free wheelset's run by BDF took 0.6 % more when the two shared one body).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub fn elastic_wheelset_forces_reusing(
    patches: [&WheelPatches; 2],
    state: &ElasticState,
    motion: &Motion,
    rolling_radius_m: f64,
    creep: &CreepModel,
    effects: Effects,
    reuse: Option<&WheelsetForces>,
    out: &mut WheelsetForces,
) -> Result<(), WheelsetError> {
    let k = Kinematics::new(
        state.y_m,
        state.yaw_rad,
        state.roll_rad,
        state.spin_perturbation,
        motion,
        rolling_radius_m,
    );
    for (j, out) in out.wheels.iter_mut().enumerate() {
        let (sigma, name) = if j == 0 {
            (1.0, "left")
        } else {
            (-1.0, "right")
        };
        let at = |p: &crate::contact::elastic::Patch, mut cache: Option<ContactCache>| {
            point_forces_at(
                &k,
                sigma,
                &p.contact,
                p.angle_sin_cos,
                p.normal_force_n,
                creep,
                effects,
                &mut cache,
            )
            .map_err(|source| WheelsetError::Creep {
                wheel: name,
                source,
            })
        };
        out.clear();
        for (i, p) in patches[j].iter().enumerate() {
            let cache = reuse
                .and_then(|f| f.wheels[j].iter().nth(i))
                .and_then(|r| ContactCache::of_result(r, p.normal_force_n));
            out.push(at(p, cache)?);
        }
        // A partly cut pair: the forces blended toward those of their union.
        for i in 0..out.len().saturating_sub(1) {
            let w = patches[j].cut_weight(i);
            if let Some(m) = patches[j].merged(i).filter(|_| w < 1.0) {
                let union = at(m, None)?;
                if let (Some(a), Some(b)) = out.pair_mut(i) {
                    blend(a, b, &union, 1.0 - w);
                }
            }
        }
    }
    resultants_in_place(out, &k);
    Ok(())
}

/// Blends the forces of two patches toward those of their union by `toward` (0: as they are,
/// 1: the union's): each patch toward its share of the union, the share that of its normal load
/// (their normal loads sum to the union's already), `a ← (1 − t)·a + t·s·u`,
/// `b ← (1 − t)·b + t·(1 − s)·u`; their creepages and coefficients stay theirs. The pair's sum is
/// `(1 − t)·(a + b) + t·u`, and each patch stays within its friction where the two and the union
/// do (`|a| ≤ μ·Na`, `|u| ≤ μ·(Na + Nb)` give `|a'| ≤ μ·Na`); sharing the difference `u − a − b`
/// instead gave the same sum but put a saturated patch beside one in adhesion above its μN.
fn blend(a: &mut WheelResult, b: &mut WheelResult, union: &WheelResult, toward: f64) {
    let total = a.normal_force_n + b.normal_force_n;
    let share = if total > 0.0 {
        a.normal_force_n / total
    } else {
        0.5
    };
    let mix = |x: &mut f64, y: &mut f64, u: f64| {
        *x = (1.0 - toward) * *x + toward * share * u;
        *y = (1.0 - toward) * *y + toward * (1.0 - share) * u;
    };
    for i in 0..3 {
        mix(&mut a.force_n[i], &mut b.force_n[i], union.force_n[i]);
        mix(
            &mut a.moment_n_m[i],
            &mut b.moment_n_m[i],
            union.moment_n_m[i],
        );
    }
    let (ca, cb, cu) = (
        &mut a.creep_forces,
        &mut b.creep_forces,
        &union.creep_forces,
    );
    mix(&mut ca.fx_n, &mut cb.fx_n, cu.fx_n);
    mix(&mut ca.fy_n, &mut cb.fy_n, cu.fy_n);
    mix(&mut ca.mz_n_m, &mut cb.mz_n_m, cu.mz_n_m);
}
