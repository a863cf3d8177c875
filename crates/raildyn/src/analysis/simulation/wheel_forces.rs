//! The wheel forces of one sample: per wheelset the quotients and forces of
//! [`SystemHistory::wheel_forces`](super::SystemHistory::wheel_forces).

use super::system::relative;
use super::{PATCH_COLUMNS, PatchRecord, WheelsetRecord};
use crate::track::irregularity::LateralAlignment;
use crate::vehicle::wheelset::dynamics::{WheelsetModel, WheelsetMotion};

/// Per wheelset of `state` (positions then velocities), carrying `loads[n]` (N) onto its rails:
/// left and right Y/Q, left and right ΔQ/Q over its static half load, and ΣY
/// ([`SystemHistory::wheel_forces`]); the balances from the samples' own `caches`, where one
/// fails from the integrator's `fallback`, then from a cold start.
#[allow(clippy::too_many_arguments)]
pub(super) fn wheel_force_row(
    models: &[WheelsetModel<'_>],
    wheelsets: &[(usize, usize)],
    state: &[f64],
    speed: f64,
    (caches, fallback): (
        &mut [crate::vehicle::wheelset::dynamics::WheelsetCache],
        &[crate::vehicle::wheelset::dynamics::WheelsetCache],
    ),
    alignment: Option<&LateralAlignment>,
    positions: &[f64],
    curvatures: &[f64],
    loads: &[f64],
) -> Vec<WheelsetRecord> {
    let d = state.len() / 2;
    let mut row = Vec::with_capacity(wheelsets.len());
    for (n, &(iy, ia)) in wheelsets.iter().enumerate() {
        let w = &models[n];
        let q0 = 0.5 * w.inertia.load_n;
        let m = relative(
            alignment,
            positions[n],
            speed,
            WheelsetMotion {
                y_m: state[iy],
                yaw_rad: state[ia],
                y_velocity_m_s: state[d + iy],
                yaw_rate_rad_s: state[d + ia],
            },
        );
        let gauge = alignment.map_or(0.0, |a| a.gauge_at(positions[n]));
        // A balance that fails from the last sample's start is tried again from the
        // integrator's (its last evaluation, near this state: in a fast flange impact the last
        // sample's can be too far), then from a cold one.
        let equations = w.with_load(loads[n]).and_then(|w| {
            let at = |cache: &mut crate::vehicle::wheelset::dynamics::WheelsetCache| {
                w.equations_on_track(&m, speed, curvatures[n], gauge, cache)
            };
            at(&mut caches[n])
                .or_else(|_| {
                    caches[n].warm_from(&fallback[n]);
                    at(&mut caches[n])
                })
                .or_else(|_| {
                    caches[n].reset();
                    at(&mut caches[n])
                })
        });
        match equations {
            Ok(e) => {
                let [l, r] = [e.contact.wheels[0].force_n(), e.contact.wheels[1].force_n()];
                // A wheel off its rail (no patch: Y = Q = 0) has Y/Q 0; its ΔQ/Q of −1 says
                // that it lifted.
                let quotient = |f: [f64; 3], sigma: f64| {
                    if f[2] != 0.0 {
                        -sigma * f[1] / f[2]
                    } else {
                        0.0
                    }
                };
                let t_gamma =
                    |w: &crate::vehicle::WheelForces| w.iter().map(|p| p.t_gamma_n()).sum::<f64>();
                let angle = |w: &crate::vehicle::WheelForces| {
                    w.iter()
                        .map(|p| p.contact.contact_angle_rad.abs())
                        .fold(0.0f64, f64::max)
                };
                let [lw, rw] = &e.contact.wheels;
                let mut sample = WheelsetRecord {
                    left_y_over_q: quotient(l, 1.0),
                    right_y_over_q: quotient(r, -1.0),
                    left_delta_q_over_q: (l[2] - q0) / q0,
                    right_delta_q_over_q: (r[2] - q0) / q0,
                    sum_y_n: -(l[1] + r[1]),
                    left_lateral_force_n: l[1],
                    left_vertical_force_n: l[2],
                    left_t_gamma_n: t_gamma(lw),
                    left_contact_angle_rad: angle(lw),
                    right_lateral_force_n: r[1],
                    right_vertical_force_n: r[2],
                    right_t_gamma_n: t_gamma(rw),
                    right_contact_angle_rad: angle(rw),
                    ..WheelsetRecord::NAN
                };
                for (k, wheel) in [lw, rw].into_iter().enumerate() {
                    sample.set_patches(k, patches(wheel));
                }
                row.push(sample);
            }
            Err(_) => row.push(WheelsetRecord::NAN),
        }
    }
    row
}

/// A wheel's [`PATCH_COLUMNS`] most loaded contact points by contact angle from the tread:
/// each one's normal force (N) and contact angle (rad), zeros where it has fewer.
fn patches(wheel: &crate::vehicle::WheelForces) -> [PatchRecord; PATCH_COLUMNS] {
    // (contact angle, normal force) of every point; a wheel has at most a handful.
    let mut points = [(0.0f64, 0.0f64); 8];
    let mut n = 0;
    for p in wheel.iter().take(points.len()) {
        points[n] = (p.contact.contact_angle_rad.abs(), p.normal_force_n);
        n += 1;
    }
    let points = &mut points[..n];
    points.sort_by(|a, b| b.1.total_cmp(&a.1));
    let kept = &mut points[..n.min(PATCH_COLUMNS)];
    kept.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out = [PatchRecord::default(); PATCH_COLUMNS];
    for (k, (angle, normal)) in kept.iter().enumerate() {
        out[k] = PatchRecord {
            normal_n: *normal,
            contact_angle_rad: *angle,
        };
    }
    out
}
