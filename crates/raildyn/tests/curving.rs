//! Steady curving against the closed forms of `shared/reference/wheelset-dynamics.md` and the
//! paper's qualitative findings (Figures 5–9), which are either reproduced or, where raildyn
//! disagrees, asserted as raildyn computes them (docs/VALIDATION.md says why).

use raildyn::analysis::curving::{CurveCase, CurvingError, CurvingResult};
use raildyn::config::{Config, load};

mod common;

fn config(sets: &[&str]) -> Config {
    let owned: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    load(None, &owned).unwrap()
}

fn solve(sets: &[&str]) -> CurvingResult {
    let c = config(sets);
    raildyn::analysis::curving::solve(&common::bogie(&c), &raildyn::model::curve_case(&c), None)
        .unwrap()
}

/// [`solve`] on the paper's treads without a flange (`contact.flange = false`): the paper's
/// model, whose findings the tests below check.
fn paper(sets: &[&str]) -> CurvingResult {
    let mut all = vec!["contact.flange=false"];
    all.extend_from_slice(sets);
    solve(&all)
}

/// The textbook set-up of the closed forms: conical wheels λ = 0.15 on knife edges, r0 = 0.45,
/// l = 0.75, f11 = f22 = 10 MN, no gravitational stiffness or spin, a = 1.25 m, R = 1000 m, no
/// secondary yaw restraint, a_q = 0 (balanced cant), no flange (the closed forms' cones go on).
fn textbook(primary: &[&str]) -> CurvingResult {
    let mut sets = vec![
        "contact.flange=false",
        "contact.model=conical",
        "contact.equivalent_conicity=0.15",
        "wheelset.rolling_radius_m=0.45",
        "wheelset.contact_half_distance_m=0.75",
        "track.curve_radius_m=1000",
        "bogie.half_wheelbase_m=1.25",
        "secondary.longitudinal_stiffness_n_m=0",
    ];
    sets.extend_from_slice(&common::TEXTBOOK_CREEP);
    sets.extend_from_slice(primary);
    let c = config(&sets);
    let m = common::bogie(&c);
    let mut case = raildyn::model::curve_case(&c);
    case.cant_m = case.balanced_cant_m(m.rail_centre_distance_m);
    let r = raildyn::analysis::curving::solve(&m, &case, None).unwrap();
    assert!(r.uncompensated_acceleration_m_s2.abs() < 1e-12);
    r
}

#[test]
fn free_wheelsets_sit_at_the_pure_rolling_offset() {
    // wheelset-dynamics.md: y0 = l·r0/(λR) = 2.25 mm outward, yaw zero (radial).
    let r = textbook(&[
        "primary.longitudinal_stiffness_n_m=0",
        "primary.lateral_stiffness_n_m=0",
    ]);
    assert!((r.pure_rolling_offset_m.expect("y0 of eq. (10)") + 2.25e-3).abs() < 1e-9);
    for w in &r.wheelsets {
        assert!(
            (w.lateral_m / -2.25e-3 - 1.0).abs() < 5e-3,
            "{}",
            w.lateral_m
        );
        assert!(w.yaw_rad.abs() < 1e-9, "{}", w.yaw_rad);
    }
}

#[test]
fn soft_yaw_gives_radial_wheelsets_at_y0() {
    let r = textbook(&[
        "primary.longitudinal_stiffness_n_m=0",
        "primary.lateral_stiffness_n_m=5e6",
    ]);
    for w in &r.wheelsets {
        assert!(
            (w.lateral_m / -2.25e-3 - 1.0).abs() < 5e-3,
            "{}",
            w.lateral_m
        );
        assert!(w.yaw_rad.abs() < 1e-9);
    }
}

#[test]
fn rigid_bogie_closed_form() {
    // wheelset-dynamics.md: y = y0·(1 + (f22/f11)·a²/l²) = 8.5 mm outward, attack ±a/R = ±1.25 mrad.
    let r = textbook(&[
        "primary.longitudinal_stiffness_n_m=1e11",
        "primary.lateral_stiffness_n_m=1e11",
    ]);
    let want = 2.25e-3 * (1.0 + 1.25f64.powi(2) / 0.75f64.powi(2));
    assert!((want - 8.5e-3).abs() < 1e-9);
    for w in &r.wheelsets {
        assert!((w.lateral_m / -want - 1.0).abs() < 5e-3, "{}", w.lateral_m);
    }
    let [lead, trail] = &r.wheelsets;
    assert!((lead.angle_of_attack_rad / 1.25e-3 - 1.0).abs() < 5e-3);
    assert!((trail.angle_of_attack_rad / -1.25e-3 - 1.0).abs() < 5e-3);
}

#[test]
fn mirror_curve_mirrors_the_solution() {
    let l = solve(&["track.curve_radius_m=500"]);
    let r = solve(&["track.curve_radius_m=-500"]);
    for (a, b) in l.wheelsets.iter().zip(&r.wheelsets) {
        assert!((a.lateral_m + b.lateral_m).abs() < 1e-9);
        assert!((a.yaw_rad + b.yaw_rad).abs() < 1e-9);
        assert!(
            (a.lateral_rel_pure_rolling_outward_m
                .expect("y0 of eq. (10)")
                - b.lateral_rel_pure_rolling_outward_m
                    .expect("y0 of eq. (10)"))
            .abs()
                < 1e-9
        );
        assert!((a.angle_of_attack_rad - b.angle_of_attack_rad).abs() < 1e-9);
        assert!((a.wheels[0].normal_force_n - b.wheels[1].normal_force_n).abs() < 1e-3);
    }
}

#[test]
fn warm_start_reproduces_the_solution_faster() {
    let c = config(&["track.curve_radius_m=600"]);
    let m = common::bogie(&c);
    let cold =
        raildyn::analysis::curving::solve(&m, &raildyn::model::curve_case(&c), None).unwrap();
    let near = CurveCase {
        radius_m: 610.0,
        ..raildyn::model::curve_case(&c)
    };
    let a = raildyn::analysis::curving::solve(&m, &near, Some(&cold.state)).unwrap();
    let b = raildyn::analysis::curving::solve(&m, &near, None).unwrap();
    assert!(a.iterations <= b.iterations);
    assert!((a.wheelsets[0].lateral_m - b.wheelsets[0].lateral_m).abs() < 1e-12);
}

#[test]
fn equilibrium_balances_the_loads() {
    // Σ vertical forces = 2·W·g; Σ lateral contact forces = (2m + M + M̄/2)·a_q inward.
    let c = config(&["track.curve_radius_m=400"]);
    let r = raildyn::analysis::curving::solve(
        &common::bogie(&c),
        &raildyn::model::curve_case(&c),
        None,
    )
    .unwrap();
    let g = 9.80665;
    let vert: f64 = r
        .wheelsets
        .iter()
        .flat_map(|w| w.wheels.iter())
        .map(|w| w.vertical_force_n)
        .sum();
    assert!((vert - 2.0 * 17_000.0 * g).abs() < 1e-5 * vert);
    let lat: f64 = r
        .wheelsets
        .iter()
        .flat_map(|w| w.wheels.iter())
        .map(|w| w.lateral_force_n)
        .sum();
    let want = (2.0 * 1500.0 + 3020.0 + 21_600.0) * r.uncompensated_acceleration_m_s2;
    assert!((lat - want).abs() < 1e-5 * want, "{lat} vs {want}");
}

// ---- The paper's findings (§2.3.2), default parameters, the paper's flangeless treads ----

#[test]
fn paper_leading_wheelset_outward_trailing_near_centre_holds() {
    // "y*11 is always positive, y*12 negative; the leading wheelset moves towards the outside".
    for rc in ["200", "500", "1000", "3000"] {
        let r = paper(&[&format!("track.curve_radius_m={rc}")]);
        let [lead, trail] = &r.wheelsets;
        assert!(
            lead.lateral_rel_pure_rolling_outward_m
                .expect("y0 of eq. (10)")
                > 0.0,
            "Rc {rc}"
        );
        assert!(
            trail
                .lateral_rel_pure_rolling_outward_m
                .expect("y0 of eq. (10)")
                < 0.0,
            "Rc {rc}"
        );
        assert!(
            trail
                .lateral_rel_pure_rolling_outward_m
                .expect("y0 of eq. (10)")
                .abs()
                < lead
                    .lateral_rel_pure_rolling_outward_m
                    .expect("y0 of eq. (10)")
        );
    }
}

#[test]
fn paper_displacement_falls_with_curve_radius_holds() {
    // Figure 5: y* decreases as Rc grows. Measured y*11: 7.12, 2.79, 1.39, 0.46 mm.
    let y: Vec<f64> = ["200", "500", "1000", "3000"]
        .iter()
        .map(|rc| {
            paper(&[&format!("track.curve_radius_m={rc}")]).wheelsets[0]
                .lateral_rel_pure_rolling_outward_m
                .expect("y0 of eq. (10)")
        })
        .collect();
    assert!(y.windows(2).all(|w| w[1] < w[0]), "{y:?}");
}

#[test]
fn paper_displacement_grows_with_kx_holds() {
    // Figure 6 (Rc = 500 m): |y*11| increases with Kx. Measured: 0.56, 2.79, 7.79, 10.05, 11.70 mm.
    let y: Vec<f64> = ["1e6", "5e6", "2e7", "4e7", "1e8"]
        .iter()
        .map(|k| {
            paper(&[
                "track.curve_radius_m=500",
                &format!("primary.longitudinal_stiffness_n_m={k}"),
            ])
            .wheelsets[0]
                .lateral_rel_pure_rolling_outward_m
                .expect("y0 of eq. (10)")
        })
        .collect();
    assert!(y.windows(2).all(|w| w[1] > w[0]), "{y:?}");
}

#[test]
fn paper_displacement_falls_with_conicity_and_small_conicity_flanges_holds() {
    // Figure 7 (Rc = 500 m): y*11 decreases as γe grows; "for small wheel conicity there is an
    // evident flange contact". Measured y*11: 20.3, 7.39, 2.79, 1.62, 1.12 mm.
    let runs: Vec<CurvingResult> = ["0.05", "0.1", "0.2", "0.3", "0.4"]
        .iter()
        .map(|g| {
            paper(&[
                "track.curve_radius_m=500",
                &format!("contact.equivalent_conicity={g}"),
            ])
        })
        .collect();
    let y: Vec<f64> = runs
        .iter()
        .map(|r| {
            r.wheelsets[0]
                .lateral_rel_pure_rolling_outward_m
                .expect("y0 of eq. (10)")
        })
        .collect();
    assert!(y.windows(2).all(|w| w[1] < w[0]), "{y:?}");
    assert!(runs[0].wheelsets[0].flange_contact && runs[1].wheelsets[0].flange_contact);
    assert!(!runs[3].wheelsets[0].flange_contact);
}

#[test]
fn paper_inclination_reduces_displacement_is_contradicted() {
    // The paper (Figures 5–7): "the transverse displacement decreases if the inclination of the
    // rails increases". With γe held at 0.2, raildyn finds the opposite at Rc = 500 m: y*11 =
    // 2.79, 4.47, 5.11, 5.55 mm at β = 0°, 10°, 20°, 35°. Causes (docs/VALIDATION.md): at fixed γe
    // a larger δ'0 = δ0 + β makes the tread convex (R < 0 from β ≈ 8°), which turns the
    // gravitational stiffness negative, and the contact points move less along the axle
    // (e_j = e0 ∓ γe·y·cot δ'0), which changes the steering moment. It holds with all effects off.
    for fx in [
        vec![],
        vec![
            "effects.spin_creep=false",
            "effects.gravitational_stiffness=false",
        ],
    ] {
        let y: Vec<f64> = ["0", "0.1745", "0.349", "0.611"]
            .iter()
            .map(|b| {
                let mut s = vec![
                    "track.curve_radius_m=500".to_string(),
                    format!("track.rail_inclination_rad={b}"),
                ];
                s.extend(fx.iter().map(|x| x.to_string()));
                let s: Vec<&str> = s.iter().map(String::as_str).collect();
                paper(&s).wheelsets[0]
                    .lateral_rel_pure_rolling_outward_m
                    .expect("y0 of eq. (10)")
            })
            .collect();
        assert!(y[3] > y[0] * 1.5, "{fx:?}: {y:?}");
    }
}

#[test]
fn paper_yaw_grows_with_inclination_holds_for_the_trailing_wheelset() {
    // Figures 8–9: "the yaw angle increases with the angle β". raildyn: the trailing wheelset's
    // yaw grows (0.57 → 1.00 mrad, β 0 → 35°, Rc = 500 m, Kx = 5e6); the leading wheelset stays
    // nearly radial (|α11| < 0.2 mrad) and changes sign, so the claim holds for α12 only.
    let run = |b: &str| {
        paper(&[
            "track.curve_radius_m=500",
            &format!("track.rail_inclination_rad={b}"),
        ])
    };
    let (b0, b35) = (run("0"), run("0.611"));
    assert!(b35.wheelsets[1].yaw_rad > 1.5 * b0.wheelsets[1].yaw_rad);
    assert!(b0.wheelsets[0].yaw_rad.abs() < 2e-4 && b35.wheelsets[0].yaw_rad.abs() < 2e-4);
}

#[test]
fn the_analytic_flange_holds_the_wheelset_at_the_clearance() {
    // With the flange (the default), where the paper's tread lets the leading wheelset run past
    // the 7 mm clearance (Rc = 200 m: 7.12 mm beyond its pure-rolling offset; γe = 0.05 at 500 m:
    // 20 mm) it stops within 0.3 mm past it, in flange contact; where it stays clear the results
    // are the paper model's to 1e-12 m (no flange force).
    for (sets, clear) in [
        (vec!["track.curve_radius_m=200"], false),
        (
            vec![
                "track.curve_radius_m=500",
                "contact.equivalent_conicity=0.05",
            ],
            false,
        ),
        (vec!["track.curve_radius_m=500"], true),
        (vec!["track.curve_radius_m=3000"], true),
    ] {
        let (with, without) = (solve(&sets), paper(&sets));
        let lead = &with.wheelsets[0];
        if clear {
            assert!(!lead.flange_contact);
            for (a, b) in with.wheelsets.iter().zip(&without.wheelsets) {
                assert!((a.lateral_m - b.lateral_m).abs() < 1e-12, "{sets:?}");
                assert!((a.yaw_rad - b.yaw_rad).abs() < 1e-12, "{sets:?}");
            }
        } else {
            assert!(without.wheelsets[0].lateral_m.abs() > 7.5e-3, "{sets:?}");
            assert!(lead.flange_contact, "{sets:?}");
            assert!(
                lead.lateral_m.abs() > 7e-3 && lead.lateral_m.abs() < 7.3e-3,
                "{sets:?}: {}",
                lead.lateral_m
            );
            // Its outer wheel carries the flange's patch at the flank angle (70°).
            let outer = &lead.wheels[1];
            assert!(
                (outer.nadal_limit.unwrap() - 1.1183).abs() < 1e-3,
                "{:?}",
                outer.nadal_limit
            );
        }
    }
}

// ---- Bad input ----

#[test]
fn bad_curves_are_errors() {
    let c = Config::default();
    let m = common::bogie(&c);
    for radius in [0.0, f64::NAN, f64::INFINITY] {
        let e = raildyn::analysis::curving::solve(
            &m,
            &CurveCase {
                radius_m: radius,
                ..raildyn::model::curve_case(&c)
            },
            None,
        )
        .unwrap_err();
        assert!(
            matches!(
                e,
                CurvingError::Invalid(ref i) if i.name == "radius_m"
            ),
            "{e}"
        );
    }
    let e = raildyn::analysis::curving::solve(
        &m,
        &CurveCase {
            speed_m_s: -1.0,
            ..raildyn::model::curve_case(&c)
        },
        None,
    )
    .unwrap_err();
    assert_eq!(e.to_string(), "speed_m_s = -1: must be positive and finite");
    // 200 m/s in a 300 m curve: a_q = 133 m/s², far beyond the tread.
    let e = raildyn::analysis::curving::solve(
        &m,
        &CurveCase {
            radius_m: 300.0,
            speed_m_s: 200.0,
            cant_m: 0.0,
        },
        None,
    )
    .unwrap_err();
    assert!(
        e.to_string()
            .starts_with("no equilibrium on the tread: with a_q = 133.333 m/s²"),
        "{e}"
    );
}

#[test]
fn paper_figure_sweeps_cover_the_paper_ranges() {
    use raildyn::study::paper::curving::{PAPER_BETAS_DEG, SweepParameter, linspace, sweep};
    let betas: Vec<f64> = PAPER_BETAS_DEG.iter().map(|d| d.to_radians()).collect();
    let series = sweep(
        &Config::default(),
        &[],
        SweepParameter::CurveRadius,
        &linspace(200.0, 3000.0, 8),
        &betas,
    );
    assert_eq!(series.len(), 6);
    for s in &series {
        assert_eq!(s.points.len(), 8);
        assert!(s.points.iter().all(|p| p.error.is_none()), "{:?}", s.points);
    }
    // β = 0 is concave (R = 0.344 m); every β from 10° is convex at γe = 0.2 (docs/model.md §3.2).
    use raildyn::contact::TreadShape;
    assert_eq!(series[0].points[0].tread_shape, Some(TreadShape::Concave));
    assert!(
        series[1..]
            .iter()
            .all(|s| s.points[0].tread_shape == Some(TreadShape::Convex))
    );
}

/// S1002 on 60E1 with the textbook's simplifications (given f11 = f22 = 10 MN, no spin, no
/// gravitational stiffness, balanced cant).
/// Curving on S1002/60E1 with the rigid (single-point) contact of the profile table.
fn profiles(extra: &[&str]) -> (Config, Result<CurvingResult, CurvingError>) {
    let mut sets = vec![
        "contact.model=profiles",
        "contact.normal=rigid",
        "secondary.longitudinal_stiffness_n_m=0",
    ];
    sets.extend_from_slice(&common::TEXTBOOK_CREEP);
    sets.extend_from_slice(extra);
    let c = config(&sets);
    let m = common::bogie(&c);
    let mut case = raildyn::model::curve_case(&c);
    case.cant_m = case.balanced_cant_m(m.rail_centre_distance_m);
    let r = raildyn::analysis::curving::solve(&m, &case, None);
    (c, r)
}

#[test]
fn free_wheelsets_on_profiles_roll_purely() {
    // Free wheelsets in a balanced curve roll without longitudinal creep: both wheels'
    // ξ = 0 gives r_L/r_R = (1 − e_L/Rc)/(1 + e_R/Rc) in a left-hand curve (each contact
    // travels on its own radius, e_j from the table), a condition on the geometry alone, solved
    // here by bisection on the table; the wheelsets are radial.
    use raildyn::contact::ContactGeometry;
    for (inc, rc) in [("1:inf", 2000.0), ("1:inf", 5000.0), ("1:20", 600.0)] {
        let (c, r) = profiles(&[
            &format!("track.rail_inclination_rad=\"{inc}\""),
            &format!("track.curve_radius_m={rc}"),
            "primary.longitudinal_stiffness_n_m=0",
            "primary.lateral_stiffness_n_m=0",
        ]);
        let table = raildyn::model::profile_table(&c).unwrap();
        let g = |y: f64| {
            let w = table.evaluate(y, 0.0).unwrap();
            w.left.rolling_radius_m * (1.0 + w.right.lateral_position_m / rc)
                - w.right.rolling_radius_m * (1.0 - w.left.lateral_position_m / rc)
        };
        let r = match r {
            Ok(r) => r,
            // At 1:20 the tread gives Δr of at most ≈0.4 mm before the flange-root jump at
            // 6.04 mm; pure rolling on Rc = 600 m needs 2·e0·r0/Rc = 1.1 mm: at the jump.
            Err(CurvingError::AtContactJumpFrom { jump_m, .. }) if inc == "1:20" => {
                // The jump as raildyn's table locates it (`raildyn contact`, docs/VALIDATION.md;
                // no external reference).
                assert!((jump_m.abs() - 6.0396e-3).abs() < 1e-6, "{jump_m}");
                continue;
            }
            Err(e) => panic!("{inc} Rc {rc}: {e}"),
        };
        let (mut a, mut b) = (-9e-3, 0.0);
        assert!(g(a) < 0.0 && g(b) > 0.0);
        for _ in 0..60 {
            let m = 0.5 * (a + b);
            if g(m) < 0.0 { a = m } else { b = m }
        }
        for w in &r.wheelsets {
            println!(
                "{inc} Rc {rc}: y {:.6} mm, pure rolling {:.6} mm",
                w.lateral_m * 1e3,
                a * 1e3
            );
            assert!((w.lateral_m - a).abs() < 1e-8, "{} vs {a}", w.lateral_m);
            assert!(w.yaw_rad.abs() < 1e-9, "{}", w.yaw_rad);
        }
    }
}

#[test]
fn curving_on_profiles_stops_at_a_contact_jump() {
    // S1002 on 60E1 at 1:40 jumps at y = ±0.226 mm (752 → 742 mm on the wheel): Δr steps
    // there by ≈0.2 mm, more than a curve of a few km asks for, so the equilibrium of the leading
    // wheelset sits at the jump (two-point contact) from Rc ≈ 26 km down. raildyn says so.
    let (_, r) = profiles(&[
        "track.rail_inclination_rad=\"1:40\"",
        "track.curve_radius_m=5000",
    ]);
    match r {
        Err(CurvingError::AtContactJumpFrom {
            wheelset,
            y_m,
            jump_m,
            radius_m,
        }) => {
            assert_eq!(wheelset, 1);
            // raildyn's located jump (docs/VALIDATION.md; no external reference).
            assert!((jump_m + 0.226e-3).abs() < 1e-6, "{jump_m}");
            assert!((y_m - jump_m).abs() < 2e-4, "{y_m}");
            assert!(radius_m > 5000.0 && radius_m < 1e5, "{radius_m}");
        }
        other => panic!("{other:?}"),
    }
    // Where the equilibrium lies between jumps (1:∞, Rc = 2000 m, first jump at 3.7 mm), it is
    // solved, and a right-hand curve mirrors it.
    let (_, l) = profiles(&[
        "track.rail_inclination_rad=\"1:inf\"",
        "track.curve_radius_m=2000",
    ]);
    let (_, m) = profiles(&[
        "track.rail_inclination_rad=\"1:inf\"",
        "track.curve_radius_m=-2000",
    ]);
    let (l, m) = (l.unwrap(), m.unwrap());
    for (a, b) in l.wheelsets.iter().zip(&m.wheelsets) {
        assert!(
            a.lateral_m < 0.0 && a.lateral_m > -3.7e-3,
            "{}",
            a.lateral_m
        );
        assert!(
            (a.lateral_m + b.lateral_m).abs() < 1e-8,
            "{} {}",
            a.lateral_m,
            b.lateral_m
        );
        assert!((a.yaw_rad + b.yaw_rad).abs() < 1e-8);
    }
}

#[test]
fn a_laterally_rigid_primary_converges_at_every_radius() {
    // Issue 14, item 5: a primary of 1e12 N/m laterally with Kx = 5e6 and 5e7 N/m (kψ ≈ 1e7,
    // 1e8 N·m/rad), given coefficients 10 MN, cone γe = 0.15, balanced cant: the spring's force
    // is the difference of terms of 1e9 N, whose round-off (1e-11 of the axle load) kept 5 and
    // 48 of 1,000 radii 200–3,000 m from the 1e-11 tolerance ("the line search stalled"). The
    // convergence test now takes each row's round-off floor into account; all of them converge.
    for kx in ["5e6", "5e7"] {
        let c = config(&[
            "primary.lateral_stiffness_n_m=1e12",
            &format!("primary.longitudinal_stiffness_n_m={kx}"),
            "contact.model=conical",
            "contact.equivalent_conicity=0.15",
            "creep.coefficients=given",
            "creep.f11_n=1e7",
            "creep.f22_n=1e7",
            "creep.f23_n_m=0",
            "creep.f33_n_m2=0",
        ]);
        let m = common::bogie(&c);
        let base = raildyn::model::curve_case(&c);
        for i in 0..1000 {
            let mut case = CurveCase {
                radius_m: 200.0 + 2.8 * i as f64,
                ..base
            };
            case.cant_m = case.balanced_cant_m(m.rail_centre_distance_m);
            let r = raildyn::analysis::curving::solve(&m, &case, None)
                .unwrap_or_else(|e| panic!("Kx {kx}, Rc {}: {e}", case.radius_m));
            // The wheelsets sit on their seats: the rigid spring lets them move by nanometres.
            assert!(r.wheelsets[0].primary_lateral_force_n.is_finite());
        }
    }
}
