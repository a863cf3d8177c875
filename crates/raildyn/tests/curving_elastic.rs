//! Steady curving on real profiles with the elastic multi-point contact (`contact.normal`,
//! docs/model.md §12): convergence at every radius and inclination, the balances of each body,
//! continuity in the radius, flange contact.

mod common;

use raildyn::analysis::curving::{CurvingError, CurvingResult, solve};
use raildyn::config::{Config, load};

fn config(sets: &[String]) -> Config {
    let mut all = vec!["contact.model=profiles".to_string()];
    all.extend_from_slice(sets);
    load(None, &all).unwrap_or_else(|e| panic!("{e}"))
}

fn curve(sets: &[String]) -> (Config, Result<CurvingResult, CurvingError>) {
    let c = config(sets);
    let m = common::bogie(&c);
    let r = solve(&m, &raildyn::model::curve_case(&c), None);
    (c, r)
}

fn case(inclination: &str, radius_m: f64) -> Vec<String> {
    vec![
        format!("track.rail_inclination_rad=\"{inclination}\""),
        format!("track.curve_radius_m={radius_m}"),
    ]
}

/// The lateral, vertical and yaw balances of each wheelset and the lateral and yaw balances of
/// the bogie, recomputed from the reported forces, close to 1e-9 of the largest force (moments
/// over that force times e0 = 0.75 m).
fn assert_balanced(c: &Config, r: &CurvingResult, what: &str) {
    let m = common::bogie(c);
    let p = &m.bogie;
    let sign = c.track.curve_radius_m.signum();
    let aq = r.uncompensated_acceleration_m_s2;
    let largest = r
        .wheelsets
        .iter()
        .flat_map(|w| &w.wheels)
        .map(|w| w.lateral_force_n.abs().max(w.vertical_force_n.abs()))
        .fold(p.axle_load_n, f64::max);
    let (tol_f, tol_m) = (1e-9 * largest, 1e-9 * largest * 0.75);
    for (i, w) in r.wheelsets.iter().enumerate() {
        let lateral = w.wheels[0].lateral_force_n + w.wheels[1].lateral_force_n;
        let vertical = w.wheels[0].vertical_force_n + w.wheels[1].vertical_force_n;
        let lat = lateral + w.primary_lateral_force_n - sign * p.wheelset_mass_kg * aq;
        let yaw = w.wheel_rail_yaw_moment_n_m + w.primary_yaw_moment_n_m;
        assert!(lat.abs() < tol_f, "{what}: wheelset {i} lateral {lat} N");
        assert!(
            (vertical - p.axle_load_n).abs() < tol_f,
            "{what}: wheelset {i} vertical {vertical} N"
        );
        assert!(yaw.abs() < tol_m, "{what}: wheelset {i} yaw {yaw} N·m");
        // ΣY is the wheelset's lateral force on the track, outward.
        assert!((w.sum_y_outward_n - sign * lateral).abs() < 1e-9 * largest);
    }
    let (p1, p2) = (
        r.wheelsets[0].primary_lateral_force_n,
        r.wheelsets[1].primary_lateral_force_n,
    );
    let bogie_lat = -(p1 + p2) - sign * (p.bogie_mass_kg + p.body_share_kg) * aq;
    assert!(
        bogie_lat.abs() < tol_f,
        "{what}: bogie lateral {bogie_lat} N"
    );
    let a = p.half_wheelbase_m;
    let bogie_yaw = -(p1 * a - p2 * a)
        - (r.wheelsets[0].primary_yaw_moment_n_m + r.wheelsets[1].primary_yaw_moment_n_m)
        - p.secondary_yaw_n_m_rad
            * (r.bogie.yaw_rad + p.half_bogie_distance_m / c.track.curve_radius_m);
    assert!(bogie_yaw.abs() < tol_m, "{what}: bogie yaw {bogie_yaw} N·m");
}

#[test]
fn curving_converges_at_every_radius_and_inclination() {
    // Issue 12's user case: the paper's bogie at 20 m/s without cant on S1002/60E1 (rigid
    // contact: failures at 500–1000 m and beyond 2 km at 1:40, all but 20 km at 1:20).
    for inc in ["1:20", "1:40", "1:inf"] {
        for rc in [
            100.0, 150.0, 250.0, 400.0, 700.0, 1000.0, 1500.0, 2500.0, 5000.0, 2e4,
        ] {
            for sign in [1.0, -1.0] {
                let (c, r) = curve(&case(inc, sign * rc));
                let what = format!("{inc} Rc {}", sign * rc);
                let r = r.unwrap_or_else(|e| panic!("{what}: {e}"));
                assert_balanced(&c, &r, &what);
                // The leading wheelset runs outward (to −y in a left-hand curve).
                assert!(sign * r.wheelsets[0].lateral_m < 0.0, "{what}");
            }
        }
    }
}

#[test]
fn the_benchmark_profiles_curve_too() {
    // The Manchester benchmark's S1002 and UIC60 files (data/README.md).
    for inc in ["1:20", "1:40", "1:inf"] {
        for rc in [120.0, 300.0, 1200.0, 6000.0] {
            let mut sets = case(inc, rc);
            sets.push("contact.wheel_profile=\"mbench-s1002\"".into());
            sets.push("contact.rail_profile=\"mbench-uic60\"".into());
            let (c, r) = curve(&sets);
            let what = format!("benchmark files {inc} Rc {rc}");
            assert_balanced(&c, &r.unwrap_or_else(|e| panic!("{what}: {e}")), &what);
        }
    }
}

#[test]
fn cant_deficiency_and_excess_converge() {
    // Cant 150 mm; speeds for a_q = 1.5 m/s² (deficiency) and −0.5 m/s² (excess), with
    // s = 1.5 m the rail-centre distance of the default track.
    for inc in ["1:20", "1:40"] {
        for rc in [150.0f64, 600.0, 3000.0, 12000.0] {
            for aq in [1.5, -0.5] {
                let v = (rc * (aq + 9.81 * 0.15 / 1.5)).sqrt();
                let mut sets = case(inc, rc);
                sets.push("track.cant_m=0.15".into());
                sets.push(format!("operation.speed_m_s={v}"));
                let (c, r) = curve(&sets);
                let what = format!("{inc} Rc {rc} a_q {aq}");
                let r = r.unwrap_or_else(|e| panic!("{what}: {e}"));
                assert!(
                    (r.uncompensated_acceleration_m_s2 - aq).abs() < 0.01,
                    "{what}"
                );
                assert_balanced(&c, &r, &what);
            }
        }
    }
}

#[test]
fn a_radius_sweep_has_no_failure_and_no_jump() {
    // 100–5000 m at 5 m, warm-started along the radius as `raildyn sweep` does: every case
    // solves, and no step of y or yaw is more than three times the larger of its neighbours'
    // (a jump would be; the flange patch growing in is not).
    for inc in ["1:20", "1:40", "1:inf"] {
        let c = config(&case(inc, 100.0));
        let m = common::bogie(&c);
        let base = raildyn::model::curve_case(&c);
        let mut warm = None;
        let mut ys = Vec::new();
        for k in 0..=980 {
            let rc = 100.0 + 5.0 * k as f64;
            let r = solve(
                &m,
                &raildyn::analysis::curving::CurveCase {
                    radius_m: rc,
                    ..base
                },
                warm.as_ref(),
            )
            .unwrap_or_else(|e| panic!("{inc} Rc {rc}: {e}"));
            ys.push((
                rc,
                [
                    r.wheelsets[0].lateral_m,
                    r.wheelsets[1].lateral_m,
                    r.wheelsets[0].yaw_rad,
                    r.wheelsets[1].yaw_rad,
                ],
            ));
            warm = Some(r.state);
        }
        for q in 0..4 {
            let d: Vec<f64> = ys.windows(2).map(|w| w[1].1[q] - w[0].1[q]).collect();
            for i in 2..d.len() - 2 {
                let around = [d[i - 2], d[i - 1], d[i + 1], d[i + 2]]
                    .iter()
                    .fold(0.0f64, |m, v| m.max(v.abs()));
                assert!(
                    d[i].abs() <= 3.0 * around + 1e-9,
                    "{inc}: quantity {q} jumps by {} at Rc {} (neighbours {around})",
                    d[i],
                    ys[i].0
                );
            }
        }
    }
}

#[test]
fn a_sharp_curve_runs_on_the_flange() {
    // 150 m at 1:40, 20 m/s uncanted (a_q = 2.7 m/s²), Polach's law: the leading outer (right)
    // wheel runs on its flange root (a patch with its contact angle above
    // FLANGE_CONTACT_ANGLE_RAD: the conformal S1002 root on the 60E1 gauge corner carries it
    // alone), its Nadal limit is reported, and Y/Q follows from the patches.
    let mut sets = case("1:40", 150.0);
    sets.push("creep.law=polach".into());
    let (c, r) = curve(&sets);
    let r = r.unwrap();
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    assert_balanced(&c, &r, "150 m");
    let lead = &r.wheelsets[0];
    assert!(lead.flange_contact);
    let outer = &lead.wheels[1];
    assert_eq!(outer.side, "right");
    let flange = outer
        .patches
        .iter()
        .max_by(|a, b| {
            a.contact
                .contact_angle_rad
                .total_cmp(&b.contact.contact_angle_rad)
        })
        .unwrap();
    assert!(flange.contact.contact_angle_rad > raildyn::contact::flange::FLANGE_CONTACT_ANGLE_RAD);
    let mu = c.creep.friction_coefficient;
    let t = flange.contact.contact_angle_rad.tan();
    // The current angle's Nadal is the diagnostic; the limit is the flank's (issue 40 item 7).
    assert_eq!(
        outer.nadal_at_contact_angle,
        Some((t - mu) / (1.0 + mu * t))
    );
    let flank = raildyn::profile::source::load("s1002", 0.0)
        .unwrap()
        .flank_angle_rad()
        .unwrap()
        .tan();
    assert_eq!(outer.nadal_limit, Some((flank - mu) / (1.0 + mu * flank)));
    assert_patches_sum(outer);
    // The curve's moment loads the outer wheel more.
    assert!(outer.vertical_force_n > lead.wheels[0].vertical_force_n);
    // The inner wheel stays on its tread, without a Nadal limit.
    assert!(lead.wheels[0].nadal_limit.is_none());
}

/// A wheel's forces are the sums of its patches'.
fn assert_patches_sum(w: &raildyn::analysis::curving::CurvingWheel) {
    let lat: f64 = w.patches.iter().map(|p| p.lateral_force_n).sum();
    let vert: f64 = w.patches.iter().map(|p| p.vertical_force_n).sum();
    let normal: f64 = w.patches.iter().map(|p| p.normal_force_n).sum();
    assert!((lat - w.lateral_force_n).abs() < 1e-9 * vert);
    assert!((vert - w.vertical_force_n).abs() < 1e-9 * vert);
    assert!((normal - w.normal_force_n).abs() < 1e-9 * normal);
    let y = if w.side == "left" { -lat } else { lat };
    assert!((w.y_over_q - y / vert).abs() < 1e-12);
}

#[test]
fn load_shares_between_patches_in_two_point_contact() {
    // 700 m at 1:20 (Polach): the leading outer wheel touches on its flange root and its tread
    // at once, each patch with its own load.
    let mut sets = case("1:20", 700.0);
    sets.push("creep.law=polach".into());
    let (c, r) = curve(&sets);
    let r = r.unwrap();
    assert_balanced(&c, &r, "700 m");
    let outer = &r.wheelsets[0].wheels[1];
    assert!(outer.patches.len() >= 2, "{:?}", outer.patches);
    assert!(outer.patches.iter().all(|p| p.normal_force_n > 1e3));
    assert_patches_sum(outer);
}

#[test]
fn the_default_law_on_profiles_saturates() {
    // Issue 40 item 9: unset, `creep.law` is Polach's on real profiles (the linear law warned
    // in every curve at 1:20), the paper's linear law on its two arcs.
    let (c, r) = curve(&case("1:20", 300.0));
    assert_eq!(c.creep_law(), raildyn::config::CreepLawName::Polach);
    assert!(r.unwrap().warnings.is_empty());
    let paper = load(None, &[]).unwrap();
    assert_eq!(paper.creep_law(), raildyn::config::CreepLawName::Linear);
}

#[test]
fn linear_creep_beyond_friction_is_flagged() {
    // The paper's linear law does not saturate: at 150 m uncanted the wheels' creep forces
    // exceed μN, and the result says so.
    let mut sets = case("1:40", 150.0);
    sets.push("creep.law=linear".into());
    let (_, r) = curve(&sets);
    let r = r.unwrap();
    assert_eq!(r.warnings.len(), 1, "{:?}", r.warnings);
    assert!(r.warnings[0].contains("leading right") && r.warnings[0].contains("polach"));
}

/// Issue 40, item 4: no patch carries more than μN. A valley partly cutting two patches blends
/// their forces toward their union's; the blend shared the difference by the normal loads, so a
/// saturated patch beside one in adhesion took more than its friction (1.043 μN in curving at
/// 1:40 between 530 and 670 m with FASTSIM), and the warning blamed the law for not
/// saturating. Each patch now moves toward its share of the union (the wheel's sum the same).
#[test]
fn issue_40_no_patch_carries_more_than_friction() {
    let mut worst = 0.0f64;
    for r_m in (530..=670).step_by(10) {
        let mut sets = case("1:40", r_m as f64);
        sets.push("creep.law=fastsim".into());
        let (c, r) = curve(&sets);
        let r = r.unwrap_or_else(|e| panic!("{r_m} m: {e}"));
        let mu = c.creep.friction_coefficient;
        for p in r
            .wheelsets
            .iter()
            .flat_map(|w| &w.wheels)
            .flat_map(|w| &w.patches)
            .filter(|p| p.normal_force_n > 0.0)
        {
            worst = worst.max(p.creep_forces.tangential_n() / (mu * p.normal_force_n));
        }
        assert!(
            r.warnings.iter().all(|w| !w.contains("beyond friction")),
            "{r_m} m: {:?}",
            r.warnings
        );
    }
    assert!(worst <= 1.0 + 1e-9, "{worst} μN");
}

/// Issue 40, item 7: Nadal's limit as engineers use it, at the flange's flank angle (S1002's
/// 70°, EN 13715), not at the wheel's current steepest contact angle (where a saturated flange
/// patch's Y/Q equalled it by construction, and on the flange root Y/Q reached 2.09 times it).
/// The current-angle value stays as a labelled diagnostic; a wheel above the limit is flagged and
/// warned of. R = 100 m at 20 m/s on S1002/60E1 1:40, FASTSIM (the Y/Q are raildyn's own
/// output; the limits Nadal's formula at the flank): at μ = 0.4 the leading outer wheel's Y/Q
/// 0.93 is below the 1.119 of a 70° flank; at μ = 0.5 its 0.96 is above 0.947.
#[test]
fn issue_40_nadal_at_the_flank_angle_flags_the_wheels_above_it() {
    let s1002 = raildyn::profile::source::load("s1002", 0.0).unwrap();
    let flank = s1002.flank_angle_rad().unwrap();
    assert!(
        (flank.to_degrees() - 70.0).abs() < 0.5,
        "{}°",
        flank.to_degrees()
    );
    for (mu, above) in [(0.4, false), (0.5, true)] {
        let mut sets = case("1:40", 100.0);
        sets.push("creep.law=fastsim".into());
        sets.push(format!("creep.friction_coefficient={mu}"));
        let (_, r) = curve(&sets);
        let r = r.unwrap();
        let outer = &r.wheelsets[0].wheels[1];
        let t = flank.tan();
        let want = (t - mu) / (1.0 + mu * t);
        let limit = outer.nadal_limit.unwrap();
        assert!(
            (limit - want).abs() < 1e-12,
            "μ = {mu}: {limit} against {want}"
        );
        assert!(outer.nadal_at_contact_angle.is_some());
        assert_eq!(outer.above_nadal, above, "μ = {mu}: Y/Q {}", outer.y_over_q);
        assert_eq!(outer.above_nadal, outer.y_over_q > limit);
        assert_eq!(
            r.warnings.iter().any(|w| w.contains("Nadal")),
            above,
            "{:?}",
            r.warnings
        );
    }
}

/// Cold solves (no warm start) of every radius from 100 to 5,000 m at `step_m` steps at 12 m/s
/// uncanted, at 1:20, 1:40 and 1:∞, with each creep law, in a left-hand curve and its mirror
/// image: the list of failures (issue 40 item 5: 891 m at 1:40 with the linear law stalled on a
/// step of the patches while 890 and 892 m converged; issue 39 item 9: the two hands converged
/// differently) and of mirror images more than 1e-9 m or 1e-9 rad apart.
fn cold_sweep_failures(step_m: usize, laws: &[&str]) -> Vec<String> {
    let one = |law: &str, inc: &str| {
        let mut sets = case(inc, 100.0);
        sets.push(format!("creep.law={law}"));
        sets.push("operation.speed_m_s=12".into());
        let c = config(&sets);
        let m = common::bogie(&c);
        let base = raildyn::model::curve_case(&c);
        let mut failures = Vec::new();
        for rc in (100..=5000).step_by(step_m) {
            let run = |radius_m: f64| {
                let case = raildyn::analysis::curving::CurveCase { radius_m, ..base };
                solve(&m, &case, None)
            };
            match (run(rc as f64), run(-(rc as f64))) {
                (Ok(left), Ok(right)) => {
                    let apart = left
                        .wheelsets
                        .iter()
                        .zip(&right.wheelsets)
                        .map(|(l, r)| {
                            (l.lateral_m + r.lateral_m)
                                .abs()
                                .max((l.yaw_rad + r.yaw_rad).abs())
                        })
                        .fold(0.0f64, f64::max);
                    if apart > 1e-9 {
                        failures.push(format!("{law} {inc} {rc} m: mirror images {apart:e} apart"));
                    }
                }
                (l, r) => {
                    for (hand, e) in [("left", l.err()), ("right", r.err())] {
                        if let Some(e) = e {
                            failures.push(format!("{law} {inc} {rc} m {hand}-hand: {e}"));
                        }
                    }
                }
            }
        }
        failures
    };
    // One thread per law (the machine's cores share them).
    std::thread::scope(|s| {
        let runs: Vec<_> = laws
            .iter()
            .map(|&law| {
                s.spawn(move || {
                    ["1:20", "1:40", "1:inf"]
                        .iter()
                        .flat_map(|inc| one(law, inc))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        runs.into_iter()
            .flat_map(|r| {
                r.join()
                    .unwrap_or_else(|_| vec!["a sweep thread panicked".into()])
            })
            .collect()
    })
}

const LAWS: [&str; 4] = ["linear", "polach", "shen-hedrick-elkins", "fastsim"];

#[test]
fn every_radius_converges_from_a_cold_start_with_every_law() {
    // Every 7th metre in the suite; the whole sweep at 1 m (117,624 solves) is the ignored test
    // below, which .ci/run runs.
    let failures = cold_sweep_failures(7, &LAWS);
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
#[ignore = "117,624 cold solves: run by .ci/run"]
fn every_radius_at_1_m_converges_from_a_cold_start_with_every_law() {
    let failures = cold_sweep_failures(1, &LAWS);
    assert!(
        failures.is_empty(),
        "{} failures: {failures:#?}",
        failures.len()
    );
}

#[test]
fn issue_40_item_5_cases_converge_beside_their_neighbours() {
    // The outside check's two isolated failures at 1:40 with their neighbours: 117 m at
    // 7.6485 m/s with FASTSIM ("the wheel sinks into its rail at the end of a profile" while 116
    // and 118 m converged) and 891 m at 12 m/s with the linear law (the line search stalled).
    for (law, speed, radii) in [
        ("fastsim", 7.6485, [116.0, 117.0, 118.0]),
        ("linear", 12.0, [890.0, 891.0, 892.0]),
    ] {
        for rc in radii {
            let mut sets = case("1:40", rc);
            sets.push(format!("creep.law={law}"));
            sets.push(format!("operation.speed_m_s={speed}"));
            let (c, r) = curve(&sets);
            let r = r.unwrap_or_else(|e| panic!("{law} {rc} m: {e}"));
            assert_balanced(&c, &r, &format!("{law} {rc} m"));
        }
    }
}
