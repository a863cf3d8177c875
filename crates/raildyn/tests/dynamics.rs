//! The wheelset's nonlinear equations of motion (issue 13, first floor) against the linear model
//! they linearise to.

use raildyn::config::Config;
use raildyn::model::Model;
use raildyn::vehicle::dynamics::{WheelsetModel, WheelsetMotion};

mod common;

type Matrix = [[f64; 2]; 2];

/// Central differences of Q at the centred state, and −K (positions) and −(C_c/V + V·C_g)
/// (velocities) of `vehicle::linear::wheelset_matrices`: (nonlinear K, linear K, nonlinear C,
/// linear C), all as ∂Q.
fn jacobians(c: &Config, speed: f64) -> (Matrix, Matrix, Matrix, Matrix) {
    let model = Model::new(c.clone()).unwrap();
    let bogie = model.bogie().unwrap();
    let (centre, f) = model.linearisation().unwrap();
    let lin = model.wheelset_matrices(&centre, &f);
    let w = WheelsetModel {
        geometry: bogie.geometry.as_ref(),
        inertia: raildyn::model::wheelset_inertia(c),
        rolling_radius_m: bogie.bogie.rolling_radius_m,
        creep: &bogie.creep,
        effects: bogie.effects,
        flange: None,
    };
    let q = |m: WheelsetMotion| w.equations(&m, speed, &mut [None, None]).unwrap().force;
    let (hq, hv) = (1e-7, 1e-6);
    let columns = [
        WheelsetMotion {
            y_m: hq,
            ..Default::default()
        },
        WheelsetMotion {
            yaw_rad: hq,
            ..Default::default()
        },
        WheelsetMotion {
            y_velocity_m_s: hv,
            ..Default::default()
        },
        WheelsetMotion {
            yaw_rate_rad_s: hv,
            ..Default::default()
        },
    ];
    let neg = |m: &WheelsetMotion| WheelsetMotion {
        y_m: -m.y_m,
        yaw_rad: -m.yaw_rad,
        y_velocity_m_s: -m.y_velocity_m_s,
        yaw_rate_rad_s: -m.yaw_rate_rad_s,
    };
    let mut jac = [[0.0; 4]; 2];
    for (k, m) in columns.iter().enumerate() {
        let h = if k < 2 { hq } else { hv };
        let (p, n) = (q(*m), q(neg(m)));
        for r in 0..2 {
            jac[r][k] = (p[r] - n[r]) / (2.0 * h);
        }
    }
    let mut stiff = [[0.0; 2]; 2];
    let mut damp = [[0.0; 2]; 2];
    for r in 0..2 {
        for k in 0..2 {
            stiff[r][k] = -lin.stiffness[r][k];
            damp[r][k] = -(lin.creep_damping[r][k] / speed + lin.gyroscopic[r][k] * speed);
        }
    }
    let gk = [[jac[0][0], jac[0][1]], [jac[1][0], jac[1][1]]];
    let gc = [[jac[0][2], jac[0][3]], [jac[1][2], jac[1][3]]];
    for (name, lin, non) in [("stiffness", stiff, gk), ("damping", damp, gc)] {
        for r in 0..2 {
            for k in 0..2 {
                println!(
                    "{name} [{r}][{k}]: linear {:12.5e}, nonlinear {:12.5e}",
                    lin[r][k], non[r][k]
                );
            }
        }
    }
    (gk, stiff, gc, damp)
}

fn config(extra: &[&str]) -> Config {
    let mut sets: Vec<String> = [
        "contact.model=two-arc-exact",
        "track.rail_inclination_rad=1:40",
        "creep.coefficients=given",
        "creep.f11_n=1e7",
        "creep.f22_n=1e7",
        "creep.f23_n_m=1e4",
        "creep.f33_n_m2=1e3",
    ]
    .map(String::from)
    .to_vec();
    sets.extend(extra.iter().map(|s| s.to_string()));
    raildyn::config::load(None, &sets).unwrap()
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs())
}

#[test]
fn the_generalised_forces_linearise_to_the_linear_model() {
    // Issue 13: the Jacobian of the nonlinear equations at the centre against the linear
    // matrices, on the paper's pair at 1:40 solved exactly with given coefficients (f11 = f22 =
    // 10 MN, f23 = 10 kN·m, f33 = 1 kN·m²), every effect on, V = 20 m/s. Every entry within
    // 0.1 % but K_αα: the nonlinear forces carry the pre-stress of the static spin forces,
    // ±f23·sin δ'0/r0 per wheel, turning with the yaw, which the linear model neglects
    // (docs/model.md §6.1) — 2·f23·e0·sin δ'0/r0 = 1,666 N·m/rad here; measured 1,618.
    let c = config(&[]);
    let (gk, lk, gc, lc) = jacobians(&c, 20.0);
    for r in 0..2 {
        for k in 0..2 {
            assert!(close(gc[r][k], lc[r][k], 1e-9), "C[{r}][{k}]");
            if (r, k) != (1, 1) {
                assert!(close(gk[r][k], lk[r][k], 1e-3), "K[{r}][{k}]");
            }
        }
    }
    let delta = 0.025 + (1.0f64 / 40.0).atan();
    let prestress = 2.0 * 1e4 * 0.75 * delta.sin() / 0.45;
    let measured = lk[1][1] - gk[1][1];
    assert!(
        close(measured, prestress, 0.05),
        "{measured} vs {prestress}"
    );
    // Without spin creep there is no pre-stress: every entry agrees.
    let (gk, lk, gc, lc) = jacobians(&config(&["effects.spin_creep=false"]), 20.0);
    for r in 0..2 {
        for k in 0..2 {
            assert!(close(gc[r][k], lc[r][k], 1e-9), "spin off: C[{r}][{k}]");
            assert!(close(gk[r][k], lk[r][k], 1e-3), "spin off: K[{r}][{k}]");
        }
    }
}
