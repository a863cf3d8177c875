//! The rigid treads' normal loads: what carries the wheelset's load vertically and balances it
//! in roll, with the analytic flanges' share and the treads' creep forces taken first.

use super::contact_point;
use crate::vehicle::wheelset::WheelsetForces;

/// The vertical forces and roll moments about the centre (per wheel) that `shares` (the
/// flanges') and the treads' creep forces in `contact` put on the wheelset at roll `roll` (rad):
/// what the treads' normal loads balance besides the load.
pub(super) fn with_creep(
    contact: &WheelsetForces,
    roll: f64,
    shares: [[f64; 2]; 2],
) -> [[f64; 2]; 2] {
    let mut shares = shares;
    for (j, wheel) in contact.wheels.iter().enumerate() {
        let sigma = if j == 0 { 1.0 } else { -1.0 };
        if let Some(p) = wheel.iter().next() {
            let (sd, cd) = p.contact.contact_angle_rad.sin_cos();
            let fy = p.creep_forces.fy_n;
            let f = [fy * cd, fy * sigma * sd];
            let d = contact_point(sigma, &p.contact, roll);
            shares[j][0] += f[1];
            shares[j][1] += d[1] * f[1] - d[2] * f[0];
        }
    }
    shares
}

/// The treads' normal loads `[N_left, N_right]` that carry `load` N vertically and balance in
/// roll about the wheelset centre (creep forces aside), with the flanges' vertical forces and
/// roll moments `flange` (per wheel) taken first; half each where the two contacts cannot share
/// it (a degenerate geometry). A tread the flange unloads keeps a thousandth of the load: the
/// rigid contact has no wheel lift, and a tread without load has no creep law. `vertical`: the
/// normals taken vertical (`effects.gravitational_stiffness = false`).
pub(super) fn normal_loads(
    c: &crate::contact::WheelsetContact,
    load: f64,
    flange: [[f64; 2]; 2],
    vertical: bool,
) -> [f64; 2] {
    let floor = 1e-3 * load;
    let n = normal_loads_balanced(
        c,
        load - flange[0][0] - flange[1][0],
        -flange[0][1] - flange[1][1],
        vertical,
    );
    [n[0].max(floor), n[1].max(floor)]
}

fn normal_loads_balanced(
    c: &crate::contact::WheelsetContact,
    load: f64,
    moment: f64,
    vertical: bool,
) -> [f64; 2] {
    let mut rows = [[0.0; 2]; 2];
    for (j, w) in [&c.left, &c.right].into_iter().enumerate() {
        let sigma = if j == 0 { 1.0 } else { -1.0 };
        let (sd, cd) = w.contact_angle_rad.sin_cos();
        let n = if vertical {
            [0.0, 0.0, 1.0]
        } else {
            [0.0, -sigma * sd, cd]
        };
        let d = contact_point(sigma, w, c.roll_rad);
        rows[0][j] = n[2];
        rows[1][j] = d[1] * n[2] - d[2] * n[1];
    }
    let det = rows[0][0] * rows[1][1] - rows[0][1] * rows[1][0];
    if det.abs() <= 1e-12 * (rows[0][0].abs() + rows[0][1].abs()).max(1e-300) {
        return [0.5 * load; 2];
    }
    // [n_zL n_zR; m_L m_R]·N = [load, moment].
    [
        (load * rows[1][1] - rows[0][1] * moment) / det,
        (rows[0][0] * moment - load * rows[1][0]) / det,
    ]
}
