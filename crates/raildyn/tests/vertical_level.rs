//! Vertical level irregularities in the time domain: the bogie frames' and the car body's
//! bounce and pitch on the primary and secondary vertical suspension, and the wheel loads they
//! change (`vehicle::vertical`, docs/model.md §13.7).
//!
//! The expected responses are the steady harmonic solutions of the linear vertical equations,
//! derived by hand here (not taken from raildyn): a level `w(s) = W·sin(2π·s/L)` at speed V
//! excites at ω = 2π·V/L, each axle with the phase of its own position.

use raildyn::analysis::simulation::{
    SystemHistory, TrackInput, WheelsetRecord, WheelsetRun, simulate_on_track,
};
use raildyn::config::Config;
use raildyn::model::Model;
use raildyn::track::irregularity::LateralAlignment;
use raildyn::vehicle::StabilityModel;
use std::f64::consts::PI;

/// A complex number as (re, im).
type C = (f64, f64);

fn mul(a: C, b: C) -> C {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}

fn abs(a: C) -> f64 {
    a.0.hypot(a.1)
}

/// A level of amplitude `amp` m and wavelength `wave` m over 0–`length` m, every 2.5 cm.
fn harmonic_level(amp: f64, wave: f64, length: f64) -> LateralAlignment {
    let n = (length / 0.025) as usize;
    let s: Vec<f64> = (0..=n).map(|i| i as f64 * 0.025).collect();
    let zero = vec![0.0; s.len()];
    let v: Vec<f64> = s
        .iter()
        .map(|s| amp * (2.0 * PI * s / wave).sin())
        .collect();
    LateralAlignment::new(&s, &zero)
        .unwrap()
        .with_level(&s, &v)
        .unwrap()
}

fn simulate(
    c: Config,
    which: StabilityModel,
    speed: f64,
    duration: f64,
    a: &LateralAlignment,
) -> SystemHistory {
    let model = Model::new(c).unwrap();
    let run = WheelsetRun {
        speed_m_s: speed,
        speed_to_m_s: None,
        duration_s: duration,
        initial_lateral_m: 0.0,
        output_step_s: 0.001,
        options: Default::default(),
    };
    let track = TrackInput {
        layout: None,
        alignment: Some(a),
    };
    simulate_on_track(&model, which, &run, track, &|_| {}).unwrap()
}

/// The complex amplitude `X` of `x(t) = Im(X·e^{iωt})` over the samples in `[t0, t1)` (an
/// integer number of periods): `2/n·Σ x·e^{−iωt} = −i·X`.
fn phasor(h: &SystemHistory, x: &dyn Fn(usize) -> f64, omega: f64, t0: f64, t1: f64) -> C {
    let (mut re, mut im, mut n) = (0.0, 0.0, 0);
    for (i, &t) in h.time_s.iter().enumerate() {
        if t >= t0 && t < t1 {
            re += x(i) * (omega * t).cos();
            im -= x(i) * (omega * t).sin();
            n += 1;
        }
    }
    let m = (2.0 * re / n as f64, 2.0 * im / n as f64);
    // −i·X = m  ⇒  X = i·m.
    (-m.1, m.0)
}

fn dof(h: &SystemHistory, name: &str) -> usize {
    h.dofs.iter().position(|d| d == name).unwrap()
}

/// A wheelset's field `f` of its record (`WheelsetRecord`) over the samples.
fn column(
    h: &SystemHistory,
    wheelset: usize,
    f: fn(&WheelsetRecord) -> f64,
) -> impl Fn(usize) -> f64 + '_ {
    move |i| f(&h.wheel_forces[i][wheelset])
}

/// The bogie model's frame (its body moving straight at a constant height) over a level whose
/// wavelength `wave` puts its two axles in phase (L = 2a) or in antiphase (L = 4a).
fn bogie_response(c: Config, wave: f64) -> (SystemHistory, f64) {
    let (amp, speed) = (1e-3, 10.0);
    let a = harmonic_level(amp, wave, 200.0);
    (
        simulate(c, StabilityModel::Bogie, speed, 3.0, &a),
        2.0 * PI * speed / wave,
    )
}

/// Per spring: the primary's vertical stiffness and damping, then the secondary's.
fn vertical_suspension(c: &Config) -> (f64, f64, f64, f64) {
    (
        c.primary.vertical_stiffness_n_m,
        c.primary.vertical_damping_n_s_m,
        c.secondary.vertical_stiffness_n_m,
        c.secondary.vertical_damping_n_s_m,
    )
}

#[test]
fn a_bogie_bounces_on_its_primary_as_the_closed_form_says_and_loads_its_wheels() {
    let c = Config::default();
    let (kp, cp, ks, cs) = vertical_suspension(&c);
    let (m, mw) = (c.bogie.mass_kg, c.wheelset.mass_kg);
    let q0 = 0.5 * c.wheelset.load_kg * raildyn::track::GRAVITY_M_S2;
    let wave = 2.0 * c.bogie.half_wheelbase_m;
    for contact in ["default", "profiles"] {
        let mut cfg = c.clone();
        if contact == "profiles" {
            cfg.contact.model = raildyn::config::ContactModel::Profiles;
        }
        let (h, omega) = bogie_response(cfg, wave);
        // M·z̈ + (4c_p + 2c_s)·ż + (4k_p + 2k_s)·z = (4k_p + iω·4c_p)·w, both axles in phase:
        // H = Z/W.
        let num = (4.0 * kp, omega * 4.0 * cp);
        let den = (
            4.0 * kp + 2.0 * ks - m * omega * omega,
            omega * (4.0 * cp + 2.0 * cs),
        );
        let h_abs = abs(num) / abs(den);
        let hc = {
            let d2 = den.0 * den.0 + den.1 * den.1;
            mul(num, (den.0 / d2, -den.1 / d2))
        };
        let zi = dof(&h, "bogie bounce");
        let z = phasor(&h, &|i| h.states[i][zi], omega, 2.0, 3.0);
        let w = 1e-3;
        assert!(
            (abs(z) - h_abs * w).abs() < 1e-4 * h_abs * w,
            "{contact}: bounce {} against {}",
            abs(z),
            h_abs * w
        );
        let pi = dof(&h, "bogie pitch");
        let pitch = phasor(&h, &|i| h.states[i][pi], omega, 2.0, 3.0);
        assert!(abs(pitch) < 1e-9, "{contact}: pitch {pitch:?}");
        // The summary's largest bounce: at least the steady amplitude (the start's transient
        // may exceed it).
        let v = h.vertical_maxima();
        assert_eq!(v.len(), 1);
        assert_eq!(v[0].body, "bogie1");
        assert!(v[0].max_abs_bounce_m >= 0.999 * abs(z), "{v:?}");
        // Per axle: ΔP = (2k_p + iω·2c_p)·(W − Z) − m_w·ω²·W, half on each wheel.
        let one_minus = (1.0 - hc.0, -hc.1);
        let dp = mul((2.0 * kp, omega * 2.0 * cp), one_minus);
        let dp = (dp.0 - mw * omega * omega, dp.1);
        let expected = abs(dp) * w / 2.0 / q0;
        for wheelset in 0..2 {
            let delta_q: [fn(&WheelsetRecord) -> f64; 2] =
                [|w| w.left_delta_q_over_q, |w| w.right_delta_q_over_q];
            for col in delta_q {
                let got = abs(phasor(&h, &column(&h, wheelset, col), omega, 2.0, 3.0));
                assert!(
                    (got - expected).abs() < 1e-3 * expected,
                    "{contact}: wheelset {wheelset} ΔQ/Q {got} against {expected}"
                );
            }
        }
    }
}

#[test]
fn a_bogie_pitches_when_its_axles_meet_the_level_in_antiphase() {
    let c = Config::default();
    let (kp, cp, a, i) = (
        c.primary.vertical_stiffness_n_m,
        c.primary.vertical_damping_n_s_m,
        c.bogie.half_wheelbase_m,
        c.bogie.pitch_inertia_kg_m2,
    );
    let (h, omega) = bogie_response(c, 4.0 * a);
    // I·θ̈ + 4c_p·a²·θ̇ + 4k_p·a²·θ = −4a·(k_p + iω·c_p)·W (the leading axle's rails up lift the
    // front: a negative pitch).
    let num = (-4.0 * a * kp, -4.0 * a * omega * cp);
    let den = (
        4.0 * kp * a * a - i * omega * omega,
        omega * 4.0 * cp * a * a,
    );
    let d2 = den.0 * den.0 + den.1 * den.1;
    let expected = mul(num, (den.0 / d2, -den.1 / d2));
    let expected = (expected.0 * 1e-3, expected.1 * 1e-3);
    let pi = dof(&h, "bogie pitch");
    let got = phasor(&h, &|k| h.states[k][pi], omega, 2.0, 3.0);
    let err = abs((got.0 - expected.0, got.1 - expected.1));
    assert!(err < 1e-4 * abs(expected), "{got:?} against {expected:?}");
    let zi = dof(&h, "bogie bounce");
    let bounce = phasor(&h, &|k| h.states[k][zi], omega, 2.0, 3.0);
    assert!(abs(bounce) < 1e-9, "{bounce:?}");
}

/// Solves the complex n × n system `a·x = b` (Gaussian elimination with partial pivoting on
/// the real 2n × 2n form).
fn solve(a: &[Vec<C>], b: &[C]) -> Vec<C> {
    let n = b.len();
    let m = 2 * n;
    let mut r = vec![vec![0.0; m + 1]; m];
    for i in 0..n {
        for j in 0..n {
            let (re, im) = a[i][j];
            r[i][j] = re;
            r[i][n + j] = -im;
            r[n + i][j] = im;
            r[n + i][n + j] = re;
        }
        r[i][m] = b[i].0;
        r[n + i][m] = b[i].1;
    }
    for k in 0..m {
        let p = (k..m)
            .max_by(|&x, &y| r[x][k].abs().total_cmp(&r[y][k].abs()))
            .unwrap();
        r.swap(k, p);
        let pivot = r[k].clone();
        for row in r.iter_mut().skip(k + 1) {
            let f = row[k] / pivot[k];
            for (x, p) in row.iter_mut().zip(&pivot).skip(k) {
                *x -= f * p;
            }
        }
    }
    let mut x = vec![0.0; m];
    for k in (0..m).rev() {
        let s: f64 = (k + 1..m).map(|j| r[k][j] * x[j]).sum();
        x[k] = (r[k][m] - s) / r[k][k];
    }
    (0..n).map(|i| (x[i], x[n + i])).collect()
}

#[test]
fn the_vehicle_s_bodies_answer_a_level_as_their_linear_equations_do() {
    // 17-DOF vehicle at 20 m/s over a 7 m level wave (2.86 Hz): every body's bounce and pitch
    // against the steady solution of the six vertical equations, written out here.
    let c = Config::default();
    let (kp, cp, ks, cs) = vertical_suspension(&c);
    let (big_a, a) = (c.car_body.half_bogie_distance_m, c.bogie.half_wheelbase_m);
    let (speed, wave, amp) = (20.0, 7.0, 1e-3);
    let omega = 2.0 * PI * speed / wave;
    let big_omega = 2.0 * PI / wave;
    // DOFs: body bounce, body pitch, bogie 1 bounce, pitch, bogie 2 bounce, pitch.
    let mass = [
        c.car_body.mass_kg,
        c.car_body.pitch_inertia_kg_m2,
        c.bogie.mass_kg,
        c.bogie.pitch_inertia_kg_m2,
        c.bogie.mass_kg,
        c.bogie.pitch_inertia_kg_m2,
    ];
    let mut z = vec![vec![(0.0, 0.0); 6]; 6];
    for (k, m) in mass.iter().enumerate() {
        z[k][k].0 -= m * omega * omega;
    }
    let mut spring = |terms: &[(usize, f64)], k: f64, c: f64| {
        for &(i, ai) in terms {
            for &(j, aj) in terms {
                z[i][j].0 += k * ai * aj;
                z[i][j].1 += omega * c * ai * aj;
            }
        }
    };
    let mut force = [(0.0, 0.0); 6];
    // Secondary: Δs = z_c − x·θ_c − z_b, bogie 1 at x = +A, bogie 2 at −A.
    for (b, x) in [(2usize, big_a), (4, -big_a)] {
        spring(&[(0, 1.0), (1, -x), (b, -1.0)], 2.0 * ks, 2.0 * cs);
        // Primary: Δp = z_b − ξ·θ_b − w, the axles at ξ = ±a.
        for xi in [a, -a] {
            spring(&[(b, 1.0), (b + 1, -xi)], 2.0 * kp, 2.0 * cp);
        }
    }
    // The rails' level under each axle (distance behind the leading one), phasor
    // W·e^{−iΩ·b}, pushes through 2(k_p + iω·c_p) on its frame's bounce and −ξ times it on
    // its pitch.
    for (b, xi, behind) in [
        (2usize, a, 0.0),
        (2, -a, 2.0 * a),
        (4, a, 2.0 * big_a),
        (4, -a, 2.0 * big_a + 2.0 * a),
    ] {
        let w = (
            amp * (big_omega * behind).cos(),
            -amp * (big_omega * behind).sin(),
        );
        let f = mul((2.0 * kp, 2.0 * omega * cp), w);
        force[b].0 += f.0;
        force[b].1 += f.1;
        force[b + 1].0 -= xi * f.0;
        force[b + 1].1 -= xi * f.1;
    }
    let expected = solve(&z, &force);
    let level = harmonic_level(amp, wave, 600.0);
    let h = simulate(c, StabilityModel::Vehicle, speed, 16.0, &level);
    assert_eq!(h.dofs.len(), 23);
    for (k, name) in [
        "body bounce",
        "body pitch",
        "leading bogie bounce",
        "leading bogie pitch",
        "trailing bogie bounce",
        "trailing bogie pitch",
    ]
    .iter()
    .enumerate()
    {
        let i = dof(&h, name);
        let got = phasor(
            &h,
            &|n| h.states[n][i],
            omega,
            14.0,
            14.0 + 5.0 * wave / speed,
        );
        let err = abs((got.0 - expected[k].0, got.1 - expected[k].1));
        assert!(
            err < 2e-4 * abs(expected[k]),
            "{name}: {got:?} against {:?}",
            expected[k]
        );
    }
}

#[test]
fn without_a_level_the_model_keeps_its_lateral_degrees_of_freedom_only() {
    // An all-zero vertical_m column adds nothing: the 17 DOFs, byte for byte the same run.
    let flat =
        LateralAlignment::parse("s_m,lateral_m,vertical_m\n0,0,0\n100,0.001,0\n200,0,0\n").unwrap();
    let plain = LateralAlignment::parse("s_m,lateral_m\n0,0\n100,0.001\n200,0\n").unwrap();
    assert!(!flat.has_level());
    let a = simulate(Config::default(), StabilityModel::Vehicle, 30.0, 1.0, &flat);
    let b = simulate(
        Config::default(),
        StabilityModel::Vehicle,
        30.0,
        1.0,
        &plain,
    );
    assert_eq!(a.dofs.len(), 17);
    assert!(a.vertical_maxima().is_empty());
    assert_eq!(a, b);
}

#[test]
fn a_lone_wheelset_s_load_changes_by_its_own_inertia_only() {
    // No sprung body: ΔP = m_w·ẅ = −m_w·ω²·w, half on each wheel.
    let c = Config::default();
    let (mw, q0) = (
        c.wheelset.mass_kg,
        0.5 * c.wheelset.load_kg * raildyn::track::GRAVITY_M_S2,
    );
    let (amp, wave, speed) = (1e-3, 5.0, 10.0);
    let omega = 2.0 * PI * speed / wave;
    let h = simulate(
        c,
        StabilityModel::RestrainedWheelset,
        speed,
        1.0,
        &harmonic_level(amp, wave, 100.0),
    );
    assert_eq!(h.dofs.len(), 2);
    let got = abs(phasor(
        &h,
        &column(&h, 0, |w| w.left_delta_q_over_q),
        omega,
        0.5,
        1.0,
    ));
    let expected = mw * omega * omega * amp / 2.0 / q0;
    assert!(
        (got - expected).abs() < 1e-3 * expected,
        "{got} against {expected}"
    );
}

#[test]
fn a_level_that_lifts_the_axle_stops_the_run_and_says_so() {
    // A 50 mm, 2.5 m level at 40 m/s: the wheelset's inertia alone asks for m_w·ω²·W ≈ 760 kN
    // against the 167 kN axle load.
    let model = Model::new(Config::default()).unwrap();
    let run = WheelsetRun {
        speed_m_s: 40.0,
        speed_to_m_s: None,
        duration_s: 1.0,
        initial_lateral_m: 0.0,
        output_step_s: 0.01,
        options: Default::default(),
    };
    let level = harmonic_level(0.05, 2.5, 100.0);
    let track = TrackInput {
        layout: None,
        alignment: Some(&level),
    };
    let e = simulate_on_track(&model, StabilityModel::Bogie, &run, track, &|_| {}).unwrap_err();
    assert!(e.to_string().contains("axle lift"), "{e}");
}
