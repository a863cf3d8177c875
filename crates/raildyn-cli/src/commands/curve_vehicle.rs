//! `raildyn curve` of a whole vehicle: its bodies and wheelsets as a table or CSV (the JSON is
//! `VehicleCurving` itself).

use crate::output::{Num, Table};
use raildyn::analysis::curving::VehicleCurving;

/// One row per wheel: the wheelset's position and yaw, the wheel's creepages and forces, and
/// the case's quantities.
pub(super) fn csv(r: &VehicleCurving) -> String {
    let mut s = String::from(
        "wheelset,wheel,lateral_m,lateral_rel_pure_rolling_outward_m,yaw_rad,angle_of_attack_rad,flange_contact,\
xi,eta,phi_per_m,fx_n,fy_n,mz_n_m,normal_force_n,lateral_force_n,vertical_force_n,y_over_q,\
nadal_limit,above_nadal,t_gamma_n,\
sum_y_outward_n,uncompensated_acceleration_m_s2,cant_m,converged,iterations,residual\n",
    );
    for (i, w) in r.wheelsets.iter().enumerate() {
        for wh in &w.wheels {
            s.push_str(&format!(
                "{},{},{},{},{},{},{},{}\n",
                super::curve::wheel_cells(&(i + 1).to_string(), w, wh),
                Num(wh.t_gamma_n),
                Num(w.sum_y_outward_n),
                Num(r.uncompensated_acceleration_m_s2),
                Num(r.cant_m),
                r.converged,
                r.iterations,
                Num(r.residual),
            ));
        }
    }
    s
}

/// The bodies, the wheelsets, each wheel's forces, in mm and mrad.
pub(super) fn table(r: &VehicleCurving, radius: f64, speed: f64) -> String {
    let mut s = format!(
        "steady curving of the whole vehicle: Rc = {radius} m ({}), V = {speed} m/s, cant {:.1} mm, a_q = {:.3} m/s² outward; converged in {} iterations (residual {:.1e})\n\n",
        if radius > 0.0 {
            "left-hand"
        } else {
            "right-hand"
        },
        r.cant_m * 1e3,
        r.uncompensated_acceleration_m_s2,
        r.iterations,
        r.residual,
    );
    let mut t = Table::new(&["body", "y[mm]", "yaw[mrad]", "roll[mrad]"]);
    for b in &r.bodies {
        t.row(vec![
            b.name.clone(),
            format!("{:.3}", b.lateral_m * 1e3),
            format!("{:.4}", b.yaw_rad * 1e3),
            b.roll_rad.map_or("—".into(), |v| format!("{:.4}", v * 1e3)),
        ]);
    }
    s.push_str(&t.render());
    s.push('\n');
    let mut t = Table::new(&[
        "wheelset",
        "y[mm]",
        "y*out[mm]",
        "attack[mrad]",
        "flange",
        "ΣY[N]",
        "Prud'homme[N]",
    ]);
    for (i, w) in r.wheelsets.iter().enumerate() {
        t.row(vec![
            (i + 1).to_string(),
            format!("{:.3}", w.lateral_m * 1e3),
            w.lateral_rel_pure_rolling_outward_m
                .map_or("—".to_string(), |v| format!("{:.3}", v * 1e3)),
            format!("{:.4}", w.angle_of_attack_rad * 1e3),
            if w.flange_contact { "yes" } else { "no" }.to_string(),
            format!("{:.0}", w.sum_y_outward_n),
            format!("{:.0}", w.prudhomme_limit_n),
        ]);
    }
    s.push_str(&t.render());
    s.push('\n');
    let mut t = Table::new(&["wheel", "Fx[N]", "Fy[N]", "N[N]", "Y/Q", "Tγ[N]"]);
    for (i, w) in r.wheelsets.iter().enumerate() {
        for wh in &w.wheels {
            t.row(vec![
                format!("{} {}", i + 1, wh.side),
                format!("{:.1}", wh.creep_forces.fx_n),
                format!("{:.1}", wh.creep_forces.fy_n),
                format!("{:.0}", wh.normal_force_n),
                format!("{:.4}", wh.y_over_q),
                format!("{:.2}", wh.t_gamma_n),
            ]);
        }
    }
    s.push_str(&t.render());
    s
}
