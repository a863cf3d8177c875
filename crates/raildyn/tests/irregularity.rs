//! Lateral alignment irregularities in the time domain (`simulate_on_track`): each wheelset's
//! contact sees its motion relative to the track at its own position.

use raildyn::analysis::simulation::{SystemHistory, WheelsetRun, simulate_on_track};
use raildyn::config::Config;
use raildyn::model::Model;
use raildyn::track::irregularity::LateralAlignment;
use raildyn::vehicle::StabilityModel;

fn run(speed: f64, duration: f64, y0: f64) -> WheelsetRun {
    WheelsetRun {
        speed_m_s: speed,
        speed_to_m_s: None,
        duration_s: duration,
        initial_lateral_m: y0,
        output_step_s: 0.01,
        options: Default::default(),
    }
}

fn simulate(which: StabilityModel, r: &WheelsetRun, a: Option<&LateralAlignment>) -> SystemHistory {
    let mut c = Config::default();
    if which == StabilityModel::FreeWheelset {
        c.restraint.lateral_stiffness_n_m = 0.0;
        c.restraint.yaw_stiffness_n_m_rad = 0.0;
    }
    let model = Model::new(c).unwrap();
    let track = raildyn::analysis::simulation::TrackInput {
        layout: None,
        alignment: a,
    };
    simulate_on_track(&model, which, r, track, &|_| {}).unwrap()
}

#[test]
fn a_track_shifted_sideways_shifts_the_free_wheelsets_motion() {
    // The free wheelset has no spring to the ground: on a track moved 2 mm to the left
    // everywhere, started 2 mm further left, it runs the same motion 2 mm to the left
    // (translation invariance; the integrator's steps differ with |y|, so to its tolerance).
    let c = 0.002;
    let shifted = LateralAlignment::new(&[-100.0, 1000.0], &[c, c]).unwrap();
    let r = run(15.0, 5.0, 1e-3);
    let plain = simulate(StabilityModel::FreeWheelset, &r, None);
    let on = simulate(
        StabilityModel::FreeWheelset,
        &run(15.0, 5.0, 1e-3 + c),
        Some(&shifted),
    );
    let worst = plain
        .states
        .iter()
        .zip(&on.states)
        .map(|(a, b)| (b[0] - c - a[0]).abs().max((b[1] - a[1]).abs()))
        .fold(0.0, f64::max);
    assert!(worst < 1e-7, "{worst}");
}

#[test]
fn each_wheelset_of_a_bogie_follows_the_track_at_its_own_position() {
    // A 40 m sinusoidal alignment of ±5 mm at 5 m/s (0.125 Hz, far below the bogie's own
    // motions): each wheelset follows the track's centre line where it is, the trailing one
    // 2a = 2.5 m behind the leading one.
    let (amp, wave) = (0.005, 40.0);
    let s: Vec<f64> = (-400..=4000).map(|i| i as f64 * 0.25).collect();
    let y: Vec<f64> = s
        .iter()
        .map(|s| amp * (2.0 * std::f64::consts::PI * s / wave).sin())
        .collect();
    let a = LateralAlignment::new(&s, &y).unwrap();
    let h = simulate(StabilityModel::Bogie, &run(5.0, 60.0, 0.0), Some(&a));
    let two_a = 2.0 * Config::default().bogie.half_wheelbase_m;
    let eta = |s: f64| a.at(s).0;
    let rms = |f: &dyn Fn(usize) -> f64| {
        let late: Vec<usize> = (0..h.time_s.len())
            .filter(|&i| h.time_s[i] > 20.0)
            .collect();
        (late.iter().map(|&i| f(i).powi(2)).sum::<f64>() / late.len() as f64).sqrt()
    };
    let (i1, i2) = (h.wheelsets[0].0, h.wheelsets[1].0);
    let own1 = rms(&|i| h.states[i][i1] - eta(h.distance_m[i]));
    let own2 = rms(&|i| h.states[i][i2] - eta(h.distance_m[i] - two_a));
    let other2 = rms(&|i| h.states[i][i2] - eta(h.distance_m[i]));
    // Measured 0.26, 0.09 and 1.41 mm against the track's RMS 3.54 mm: the leading wheelset
    // runs outward of the bends as in a curve (the bends' curvature reaches 1.2e-4 1/m, whose
    // pure-rolling offset e0·r0·κ/γe is 0.21 mm), the trailing one nearer the line.
    assert!(own1 < 0.1 * amp && own2 < 0.1 * amp, "{own1} {own2}");
    assert!(own2 < 0.1 * other2, "{own2} vs {other2}");
}

/// A constant cross level c (the right rail c above the left) on straight track tilts the track
/// plane as a cant does: the bogie settles where steady curving puts it on a curve so large
/// that only its cant counts (Rc = 10^7 m, cant c: a_q = −g·c/s), with the body laterally free
/// as steady curving takes it. y within 1 % or 0.05 mm, yaw within 1 % or 5 µrad, as for the
/// curve entries.
#[test]
fn a_constant_cross_level_acts_as_a_cant() {
    use raildyn::analysis::curving;
    use raildyn::analysis::simulation::TrackInput;
    let c = 0.01;
    let mut cfg = Config::default();
    cfg.secondary.lateral_stiffness_n_m = 0.0;
    let track =
        LateralAlignment::with_cross_level(&[-100.0, 0.0, 1000.0], &[0.0; 3], &[c; 3]).unwrap();
    assert!(track.has_cross_level() && (track.cross_level_at(5e3) - c).abs() < 1e-15);
    let model = Model::new(cfg.clone()).unwrap();
    let r = run(20.0, 20.0, 0.0);
    let h = simulate_on_track(
        &model,
        StabilityModel::Bogie,
        &r,
        TrackInput {
            layout: None,
            alignment: Some(&track),
        },
        &|_| {},
    )
    .unwrap();
    cfg.track.curve_radius_m = 1e7;
    cfg.track.cant_m = c;
    let steady_model = Model::new(cfg).unwrap();
    let mut case = steady_model.curve_case();
    case.speed_m_s = 20.0;
    let steady = curving::solve(&steady_model.bogie().unwrap(), &case, None).unwrap();
    let end = h.states.last().unwrap();
    let pairs = [
        (
            (end[0], end[1]),
            (steady.bogie.lateral_m, steady.bogie.yaw_rad),
        ),
        (
            (end[2], end[3]),
            (steady.wheelsets[0].lateral_m, steady.wheelsets[0].yaw_rad),
        ),
        (
            (end[4], end[5]),
            (steady.wheelsets[1].lateral_m, steady.wheelsets[1].yaw_rad),
        ),
    ];
    for ((y, a), (ys, as_)) in pairs {
        assert!((y - ys).abs() <= (0.01 * ys.abs()).max(5e-5), "{y} vs {ys}");
        assert!(
            (a - as_).abs() <= (0.01 * as_.abs()).max(5e-6),
            "{a} vs {as_}"
        );
    }
    // The bogie moves to the low (left) side, as the cant's gravity pushes it.
    assert!(end[0] > 0.0, "{end:?}");
}

#[test]
fn a_file_with_a_cross_level_column_is_read() {
    let a = LateralAlignment::parse("s_m,lateral_m,cross_level_m\n0,0,0\n10,0,0.004\n20,0,0\n")
        .unwrap();
    assert!(a.has_cross_level());
    assert!((a.cross_level_at(10.0) - 0.004).abs() < 1e-15);
    let zeros = LateralAlignment::parse("s_m,lateral_m,cross_level_m\n0,0,0\n10,0,0\n").unwrap();
    assert!(!zeros.has_cross_level());
    let e = LateralAlignment::parse("s_m,lateral_m,cross_level_m\n0,0,0\n10,0,0.2\n").unwrap_err();
    assert!(e.contains("cross_level_m") && e.contains("50 mm"), "{e}");
}

/// A gauge column is read (its excess over the nominal gauge, m), held at its end values beyond
/// the points and limited to ±20 mm; the rigid contact, built for one gauge, refuses a run on
/// it with the reason.
#[test]
fn a_gauge_column_is_read_and_the_rigid_contact_refuses_it() {
    let a =
        LateralAlignment::parse("s_m,lateral_m,gauge_m\n0,0,0\n10,0,0.004\n20,0,0.004\n").unwrap();
    assert!(a.has_gauge() && !a.has_cross_level());
    assert_eq!(a.gauge_at(10.0), 0.004);
    assert_eq!(a.gauge_at(-5.0), 0.0);
    assert_eq!(a.gauge_at(50.0), 0.004);
    let zeros = LateralAlignment::parse("s_m,lateral_m,gauge_m\n0,0,0\n10,0,0\n").unwrap();
    assert!(!zeros.has_gauge());
    let e = LateralAlignment::parse("s_m,lateral_m,gauge_m\n0,0,0\n10,0,0.03\n").unwrap_err();
    assert!(e.contains("gauge_m") && e.contains("20 mm"), "{e}");
    let model = Model::new(Config::default()).unwrap();
    let track = raildyn::analysis::simulation::TrackInput {
        layout: None,
        alignment: Some(&a),
    };
    let e = simulate_on_track(
        &model,
        StabilityModel::Bogie,
        &run(20.0, 1.0, 0.0),
        track,
        &|_| {},
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("gauge_m") && e.contains("elastic contact"),
        "{e}"
    );
}
