//! Contact mechanics against `shared/reference/contact-mechanics.md` and `kalker_table.csv`.

// 3.14 below is Kalker's C22 at a/b = 0.5, ν = 0.5, not π.
#![allow(clippy::approx_constant)]

use proptest::prelude::*;
use raildyn::creep::kalker::{TABLE_G_MIN, shear_modulus};
use raildyn::creep::{
    CreepCoefficients, CreepForces, CreepInput, CreepLaw, Fastsim, GridLayout, LinearKalker,
    Polach, ShenHedrickElkins, TractionBound, hertz, kalker_coefficients,
};
use std::f64::consts::PI;

mod common;

#[test]
fn hertz_m_n_match_the_table() {
    // contact-mechanics.md, "m and n versus θ" (computed from the elliptic integrals).
    let table = [
        (10.0, 6.6115, 0.3110),
        (20.0, 3.8160, 0.4121),
        (30.0, 2.7306, 0.4931),
        (40.0, 2.1357, 0.5673),
        (50.0, 1.7541, 0.6407),
        (60.0, 1.4858, 0.7171),
        (70.0, 1.2851, 0.7999),
        (80.0, 1.1278, 0.8927),
        (90.0, 1.0, 1.0),
    ];
    for (theta, m, n) in table {
        let c = f64::to_radians(theta).cos();
        let h = hertz(1.0 - c, 1.0 + c, 1e4, 2.1e11, 0.28).unwrap();
        assert!((h.m - m).abs() < 1e-4, "θ {theta}: m = {}", h.m);
        assert!((h.n - n).abs() < 1e-4, "θ {theta}: n = {}", h.n);
    }
}

#[test]
fn hertz_contact_reference_case() {
    // CONTACT example fastsim.inp: A = 0.8464e-3 /mm, B = 0.2406e-2 /mm, N = 82 kN, G = 82 GPa,
    // ν = 0.28 → a = 8.000 mm (rolling), b = 4.000 mm.
    let e = 2.0 * 82e9 * 1.28;
    let h = hertz(0.8464, 2.406, 82e3, e, 0.28).unwrap();
    assert!((h.a_m - 8.000e-3).abs() < 0.005e-3, "a = {}", h.a_m);
    assert!((h.b_m - 4.000e-3).abs() < 0.005e-3, "b = {}", h.b_m);
    // Swapping the curvatures swaps the axes.
    let s = hertz(2.406, 0.8464, 82e3, e, 0.28).unwrap();
    assert!((s.a_m - h.b_m).abs() < 1e-15 && (s.b_m - h.a_m).abs() < 1e-15);
}

#[test]
fn hertz_approach_by_independent_integration() {
    // δ = u_z(0) of the Hertz pressure = (1/(πE*))∬ p/r dA = p0/(4E*)·∫₀^{2π} dθ/√(cos²θ/a² + sin²θ/b²)
    // (polar coordinates, inner integral π/(4√q)); compared with δ = p0·b·K(k)/E*.
    let (e, nu) = (2.1e11, 0.28);
    let h = hertz(1.1, 4.0, 1e5, e, nu).unwrap();
    let e_star = e / (2.0 * (1.0 - nu * nu));
    let n = 200_000;
    let integral: f64 = (0..n)
        .map(|i| {
            let t = (i as f64 + 0.5) * 2.0 * PI / n as f64;
            1.0 / ((t.cos() / h.a_m).powi(2) + (t.sin() / h.b_m).powi(2)).sqrt()
        })
        .sum::<f64>()
        * 2.0
        * PI
        / n as f64;
    let delta = h.max_pressure_pa / (4.0 * e_star) * integral;
    assert!(
        (h.approach_m - delta).abs() < 1e-9 * delta,
        "{} vs {delta}",
        h.approach_m
    );
    // Sphere on a plane (A = B = 1/(2R)): δ = a²/R.
    let r = 0.5;
    let s = hertz(1.0 / (2.0 * r), 1.0 / (2.0 * r), 1e4, e, nu).unwrap();
    assert!((s.approach_m - s.a_m * s.a_m / r).abs() < 1e-12 * s.approach_m);
    // N ∝ δ^(3/2): the stiffness is 3N/(2δ).
    let h2 = hertz(1.1, 4.0, 2e5, e, nu).unwrap();
    let numeric = (2e5 - 1e5) / (h2.approach_m - h.approach_m);
    assert!(numeric > h.stiffness_n_m && numeric < h2.stiffness_n_m);
}

#[test]
fn hertz_degenerate_inputs_are_errors() {
    let msg = |r: Result<_, raildyn::creep::CreepError>| r.unwrap_err().to_string();
    assert_eq!(
        msg(hertz(-0.1, 1.0, 1e4, 2.1e11, 0.28)),
        "A = -0.1: the relative curvature must be positive (convex): no Hertz contact otherwise"
    );
    assert!(msg(hertz(1.0, 0.0, 1e4, 2.1e11, 0.28)).starts_with("B = 0:"));
    assert_eq!(
        msg(hertz(1.0, 1.0, 0.0, 2.1e11, 0.28)),
        "normal_load_n = 0: must be positive and finite"
    );
    assert!(msg(hertz(1.0, f64::NAN, 1e4, 2.1e11, 0.28)).starts_with("B = NaN"));
    assert!(msg(hertz(1.0, 1.0, 1e4, 2.1e11, 0.5)).starts_with("poisson_ratio = 0.5"));
    // Issue 40: a load whose ellipse is as large as the radii (1e300 N: semi-axes of 1e96 m) is
    // refused by name; it was accepted, and the creep coefficients overflowed to a message about
    // f33.
    assert_eq!(
        msg(hertz(1.1, 3.0, 1e300, 2.1e11, 0.28)),
        "normal_load_n = 1e300: gives a contact ellipse as large as the bodies' radii of curvature: Hertz's theory needs it small against them"
    );
    assert!(hertz(1.1, 3.0, 1e9, 2.1e11, 0.28).is_ok());
}

/// Rows of kalker_table.csv written out (a/b = 0.5 and b/a = 0.3, 0.1), independently of the
/// file.
#[test]
fn kalker_table_nodes_are_reproduced() {
    let nodes = [
        // (a/b, [C11; ν=0,0.25,0.5], [C22], [C23], [C33])
        (
            0.5,
            [2.88, 3.62, 4.83],
            [2.88, 3.01, 3.14],
            [0.827, 0.929, 1.07],
            [1.74, 1.93, 2.22],
        ),
        (
            1.0 / 0.3,
            [5.57, 6.34, 7.34],
            [5.57, 6.40, 7.51],
            [3.79, 4.32, 5.01],
            [0.868, 0.674, 0.446],
        ),
        (
            10.0,
            [10.7, 11.7, 12.9],
            [10.7, 12.8, 16.0],
            [12.2, 14.6, 18.0],
            [0.795, 0.526, 0.228],
        ),
        (
            0.1,
            [2.51, 3.31, 4.85],
            [2.51, 2.52, 2.53],
            [0.334, 0.473, 0.731],
            [6.42, 8.28, 11.7],
        ),
    ];
    for (aob, c11, c22, c23, c33) in nodes {
        for (j, nu) in [0.0, 0.25, 0.49999999999].into_iter().enumerate() {
            let k = kalker_coefficients(aob, nu).unwrap();
            let tol = if j == 2 { 1e-9 } else { 1e-12 };
            for (got, want) in [
                (k.c11, c11[j]),
                (k.c22, c22[j]),
                (k.c23, c23[j]),
                (k.c33, c33[j]),
            ] {
                assert!(
                    (got - want).abs() < tol * want,
                    "a/b {aob} ν {nu}: {got} vs {want}"
                );
            }
        }
    }
}

#[test]
fn kalker_table_matches_the_reference_file() {
    let text = common::data("reference", "kalker_table.csv");
    let mut rows = 0;
    for line in text.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let g: f64 = f[1].parse().unwrap();
        let aob = if f[0] == "a_over_b" { g } else { 1.0 / g };
        let v: Vec<f64> = f[2..].iter().map(|s| s.parse().unwrap()).collect();
        for (j, nu) in [0.0, 0.25].into_iter().enumerate() {
            let k = kalker_coefficients(aob, nu).unwrap();
            let want = [v[j], v[3 + j], v[6 + j], v[9 + j]];
            let got = [k.c11, k.c22, k.c23, k.c33];
            for (a, b) in got.iter().zip(want) {
                assert!((a - b).abs() < 1e-12 * b, "{line}: {a} vs {b}");
            }
        }
        rows += 1;
    }
    assert_eq!(rows, 19);
}

#[test]
fn kalker_check_value_at_half_and_nu_028() {
    // contact-mechanics.md: a/b = 0.5, ν = 0.28 → C11 = 3.7334, C22 = 3.0255, C23 = 0.9434.
    let k = kalker_coefficients(0.5, 0.28).unwrap();
    // Measured: 3.73350, 3.02563, 0.94350, each about 1e-4 above the printed digits. The
    // quadratic in 1/C over ν (weights −0.0528, 0.9856, 0.0672 at ν = 0.28, by hand) gives ours;
    // the printed last digits could not be reproduced (docs/VALIDATION.md).
    assert!((k.c11 - 3.7334).abs() < 1.5e-4, "{}", k.c11);
    assert!((k.c22 - 3.0255).abs() < 1.5e-4, "{}", k.c22);
    assert!((k.c23 - 0.9434).abs() < 1.5e-4, "{}", k.c23);
    let by_hand = |c: [f64; 3]| 1.0 / (-0.0528 / c[0] + 0.9856 / c[1] + 0.0672 / c[2]);
    assert!((k.c11 - by_hand([2.88, 3.62, 4.83])).abs() < 1e-12);
    assert!((k.c22 - by_hand([2.88, 3.01, 3.14])).abs() < 1e-12);
    assert!((k.c23 - by_hand([0.827, 0.929, 1.07])).abs() < 1e-12);
}

#[test]
fn kalker_junction_with_the_asymptotes() {
    // The table ends at g = 0.1; below it the asymptotes apply. The jump at the junction is a
    // property of the data (docs/VALIDATION.md lists it); measured here at ν = 0.28.
    let below = 1.0 - 1e-9;
    for (side, aob_at, aob_below) in [
        ("a/b", TABLE_G_MIN, TABLE_G_MIN * below),
        ("b/a", 1.0 / TABLE_G_MIN, 1.0 / (TABLE_G_MIN * below)),
    ] {
        let t = kalker_coefficients(aob_at, 0.28).unwrap();
        let s = kalker_coefficients(aob_below, 0.28).unwrap();
        let jump = |x: f64, y: f64| (y - x) / x;
        let (j11, j22, j23) = (jump(t.c11, s.c11), jump(t.c22, s.c22), jump(t.c23, s.c23));
        println!(
            "{side} junction at g = 0.1, ν = 0.28: C11 {j11:+.4}, C22 {j22:+.4}, C23 {j23:+.4}"
        );
        assert!(s.c33_extrapolated && !t.c33_extrapolated);
        // C33 beyond the table continues from its edge (docs/model.md §12.5: g·C33 held where
        // a/b < 0.1, C33 held where b/a < 0.1): continuous at the edge.
        assert!(
            jump(t.c33, s.c33).abs() < 1e-8,
            "{side}: C33 {} {}",
            t.c33,
            s.c33
        );
        // None of the jumps exceeds 6 %.
        for j in [j11, j22, j23] {
            assert!(j.abs() < 0.06, "{side}: {j}");
        }
    }
    // Further out: g·C33 constant on the a/b side, C33 constant on the b/a side (raildyn's
    // extension, no external reference).
    let edge = kalker_coefficients(TABLE_G_MIN, 0.28).unwrap().c33;
    let k = kalker_coefficients(0.05, 0.28).unwrap();
    assert!((k.c33 - 2.0 * edge).abs() < 1e-12 * edge, "{}", k.c33);
    let edge = kalker_coefficients(1.0 / TABLE_G_MIN, 0.28).unwrap().c33;
    let k = kalker_coefficients(20.0, 0.28).unwrap();
    assert!((k.c33 - edge).abs() < 1e-12 * edge, "{}", k.c33);
    let f = raildyn::creep::CreepCoefficients::from_kalker(1e-3, 20e-3, 8e10, &k).unwrap();
    assert!(f.check().is_ok());
}

/// The `tractcurv` case: N = 106.7 kN, μ = 0.33, a = 6.304 mm, b = 12.61 mm, ν = 0.28, G = 82 GPa.
fn tractcurv(xi: f64) -> CreepInput {
    let (a, b, g) = (6.304e-3, 12.61e-3, 82e9);
    let k = kalker_coefficients(a / b, 0.28).unwrap();
    CreepInput {
        xi,
        eta: 0.0,
        phi_per_m: 0.0,
        normal_load_n: 106.7e3,
        a_m: a,
        b_m: b,
        friction: 0.33,
        coefficients: CreepCoefficients::from_kalker(a, b, g, &k).unwrap(),
        speed_m_s: 30.0,
    }
}

#[test]
fn fastsim_reproduces_tractcurv() {
    // contact-mechanics.md, FASTSIM 48×44, parabolic bound: Fx/(μN) = 0.2577, 0.6281, 0.8433, 0.9505,
    // on CONTACT's grid (1.1 × the ellipse, cell-centred); measured here within 1.2e-4.
    let law = Fastsim::new(48, 44, TractionBound::Parabolic, GridLayout::Contact).unwrap();
    for (xi, want) in [
        (4e-4, 0.2577),
        (1.2e-3, 0.6281),
        (2e-3, 0.8433),
        (2.8e-3, 0.9505),
    ] {
        let i = tractcurv(xi);
        let f = law.forces(&i);
        let got = -f.fx_n / (0.33 * 106.7e3);
        println!("tractcurv ξ = {xi}: {got:.5} (CONTACT {want})");
        assert!((got - want).abs() < 0.003, "ξ {xi}: {got} vs {want}");
        assert!((got - want).abs() < 2e-4, "ξ {xi}: {got} vs {want}");
        assert!(f.fy_n.abs() < 1e-9 * f.fx_n.abs());
    }
}

/// CONTACT's `examples/fastsim.inp`: a = 8, b = 4 mm, N = 82 kN, μ = 0.3, G = 82 GPa, ν = 0.28,
/// ξ = 0, η = −6.25e-4, φ = 0.000625 1/mm.
fn contact_spin_case() -> CreepInput {
    let (a, b, g) = (8e-3, 4e-3, 82e9);
    let k = kalker_coefficients(a / b, 0.28).unwrap();
    CreepInput {
        xi: 0.0,
        eta: -6.25e-4,
        phi_per_m: 0.625,
        normal_load_n: 82e3,
        a_m: a,
        b_m: b,
        friction: 0.3,
        coefficients: CreepCoefficients::from_kalker(a, b, g, &k).unwrap(),
        speed_m_s: 30.0,
    }
}

#[test]
fn fastsim_contact_grid_reproduces_contacts_spin_example() {
    // Issue 14 item 3. CONTACT's own FASTSIM output (`examples/fastsim.ref_out`, cases 2, 3, 5):
    // FY/(μN) = −0.6118, MZ = −3.900e4 N·mm (parabolic bound, 44 × 44); −0.6016, −4.829e4
    // (elliptic, 44 × 44); −0.6359, −3.798e4 (parabolic, 200 × 200). Reproduced within 0.5 %
    // with CONTACT's blending of the flexibilities at large creepage (`simpflex`) and its spin
    // term a sixth of a cell toward the leading edge (`facphi`); without them, 7 % above.
    // Measured: −0.61182/−39.001, −0.60104/−48.289, −0.63530/−38.002.
    let i = contact_spin_case();
    for (bound, n, fy_want, mz_want) in [
        (TractionBound::Parabolic, 44, -0.6118, -39.00),
        (TractionBound::Elliptic, 44, -0.6016, -48.29),
        (TractionBound::Parabolic, 200, -0.6359, -37.98),
    ] {
        let f = Fastsim::new(n, n, bound, GridLayout::Contact)
            .unwrap()
            .forces(&i);
        let fy = f.fy_n / (0.3 * 82e3);
        println!(
            "{bound:?} {n}×{n}: FY/(μN) {fy:.5} (CONTACT {fy_want}), MZ {:.3} N·m (CONTACT {mz_want})",
            f.mz_n_m
        );
        assert!(
            ((fy - fy_want) / fy_want).abs() < 0.005,
            "{bound:?} {n}: {fy}"
        );
        assert!(
            ((f.mz_n_m - mz_want) / mz_want).abs() < 0.005,
            "{bound:?} {n}: {}",
            f.mz_n_m
        );
    }
}

#[test]
fn fastsim_strips_converge_to_the_continuum() {
    // The strip layout converges as O(1/n²); the continuum simplified theory for tractcurv at
    // ξ = 4e-4 is 0.25086 (measured at 2000 × 200 cells), 2.7 % below CONTACT's 48 × 44 run.
    let at = |nx, ny| {
        let law = Fastsim::new(nx, ny, TractionBound::Parabolic, GridLayout::Strips).unwrap();
        -law.forces(&tractcurv(4e-4)).fx_n / (0.33 * 106.7e3)
    };
    let fine = at(2000, 200);
    assert!((fine - 0.25086).abs() < 2e-5, "{fine}");
    assert!((at(48, 44) - fine).abs() < 3e-4);
    assert!((at(20, 20) - fine).abs() < 1.5e-3);
    assert!((at(96, 88) - fine).abs() < (at(48, 44) - fine).abs());
}

#[test]
fn laws_against_contacts_exact_curve() {
    // CONTACT's exact theory for the tractcurv case (contact-mechanics.md). Printed for
    // docs/VALIDATION.md; the bounds are the ones measured there, rounded up.
    let exact = [
        (4e-4, 0.2588),
        (8e-4, 0.4742),
        (1.2e-3, 0.6482),
        (1.6e-3, 0.7831),
        (2e-3, 0.8816),
        (2.4e-3, 0.9467),
        (2.8e-3, 0.9832),
        (3.2e-3, 0.9976),
    ];
    let laws: [(&str, Box<dyn CreepLaw>, f64); 5] = [
        (
            "fastsim 48x44 parabolic strips",
            Box::new(Fastsim::default()),
            0.06,
        ),
        (
            "fastsim 48x44 parabolic contact-grid",
            Box::new(Fastsim::new(48, 44, TractionBound::Parabolic, GridLayout::Contact).unwrap()),
            0.06,
        ),
        (
            "fastsim 48x44 elliptic strips",
            Box::new(Fastsim::new(48, 44, TractionBound::Elliptic, GridLayout::Strips).unwrap()),
            0.07,
        ),
        ("polach", Box::new(Polach::default()), 0.07),
        ("shen-hedrick-elkins", Box::new(ShenHedrickElkins), 0.05),
    ];
    for (name, law, bound) in laws {
        let mut worst: f64 = 0.0;
        let mut line = format!("{name}:");
        for (xi, want) in exact {
            let got = -law.forces(&tractcurv(xi)).fx_n / (0.33 * 106.7e3);
            let rel = (got - want) / want;
            line.push_str(&format!(" {rel:+.4}"));
            worst = worst.max(rel.abs());
        }
        println!("{line}");
        assert!(worst < bound, "{name}: worst {worst}");
    }
}

fn small_input() -> CreepInput {
    // A wheel of r = 0.46 m on a 60E1-like crown, 60 kN.
    let h = hertz(1.087, 1.5, 60e3, 2.1e11, 0.28).unwrap();
    let k = kalker_coefficients(h.a_m / h.b_m, 0.28).unwrap();
    CreepInput {
        xi: 0.0,
        eta: 0.0,
        phi_per_m: 0.0,
        normal_load_n: 60e3,
        a_m: h.a_m,
        b_m: h.b_m,
        friction: 0.4,
        coefficients: CreepCoefficients::from_kalker(h.a_m, h.b_m, shear_modulus(2.1e11, 0.28), &k)
            .unwrap(),
        speed_m_s: 30.0,
    }
}

fn all_laws() -> Vec<Box<dyn CreepLaw>> {
    vec![
        Box::new(LinearKalker),
        Box::new(ShenHedrickElkins),
        Box::new(Polach::default()),
        Box::new(Fastsim::default()),
        Box::new(Fastsim::new(48, 44, TractionBound::Elliptic, GridLayout::Strips).unwrap()),
    ]
}

#[test]
fn every_law_tends_to_linear_kalker() {
    // Pure creepages of 1e-6 (spin 1e-6 1/m): relative error of the force below 1e-3.
    let base = small_input();
    let lin = |i: &CreepInput| LinearKalker.forces(i);
    for law in all_laws() {
        for (xi, eta, phi) in [(1e-6, 0.0, 0.0), (0.0, 1e-6, 0.0), (0.0, 0.0, 1e-6)] {
            let i = CreepInput {
                xi,
                eta,
                phi_per_m: phi,
                ..base
            };
            let (f, l): (CreepForces, CreepForces) = (law.forces(&i), lin(&i));
            let rel = |a: f64, b: f64| ((a - b) / b).abs();
            if xi != 0.0 {
                assert!(
                    rel(f.fx_n, l.fx_n) < 1e-3,
                    "{} ξ: {} vs {}",
                    law.name(),
                    f.fx_n,
                    l.fx_n
                );
            } else {
                assert!(
                    rel(f.fy_n, l.fy_n) < 1e-3,
                    "{} η/φ: {} vs {}",
                    law.name(),
                    f.fy_n,
                    l.fy_n
                );
            }
        }
    }
}

#[test]
fn polach_reduction_factors_scale_the_initial_slope() {
    // With kA, kS the slope at zero creepage is (kA + kS)/2 of Kalker's (Polach 2005).
    let i = CreepInput {
        xi: 1e-7,
        ..small_input()
    };
    let p = Polach::new(1.0, 0.4, 1.0, 0.0).unwrap().forces(&i);
    let l = LinearKalker.forces(&i);
    assert!((p.fx_n / l.fx_n - 0.7).abs() < 1e-4, "{}", p.fx_n / l.fx_n);
    // Falling friction: at large slip the force tends to μ0·A·N.
    let fast = CreepInput {
        xi: 0.5,
        speed_m_s: 50.0,
        ..small_input()
    };
    let p = Polach::new(1.0, 1.0, 0.4, 0.6).unwrap().forces(&fast);
    assert!(
        (p.fx_n.abs() / (0.4 * 60e3) - 0.4).abs() < 0.02,
        "{}",
        p.fx_n
    );
    assert_eq!(
        Polach::new(1.0, 1.2, 1.0, 0.0).unwrap_err().to_string(),
        "polach_ks = 1.2: must lie in (0, kA]: with kS > kA the force can exceed μN"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn saturating_laws_respect_friction_and_oppose_creepage(
        xi in -0.05f64..0.05, eta in -0.05f64..0.05, phi in -5.0f64..5.0,
        load in 1e3f64..2e5, mu in 0.05f64..0.8, ratio in 0.1f64..10.0,
    ) {
        let (a, b) = (5e-3 * ratio.sqrt(), 5e-3 / ratio.sqrt());
        let k = kalker_coefficients(a / b, 0.28).unwrap();
        let coefficients = CreepCoefficients::from_kalker(a, b, 8.2e10, &k).unwrap();
        let input = CreepInput {
            xi, eta, phi_per_m: phi, normal_load_n: load, a_m: a, b_m: b, friction: mu,
            coefficients, speed_m_s: 30.0,
        };
        for law in all_laws().into_iter().skip(1) {
            let f = law.forces(&input);
            prop_assert!(f.fx_n.is_finite() && f.fy_n.is_finite() && f.mz_n_m.is_finite());
            prop_assert!(f.tangential_n() <= mu * load * (1.0 + 1e-9),
                "{}: |F| = {} > μN = {}", law.name(), f.tangential_n(), mu * load);
            // Without spin the force opposes the creepage.
            let no_spin = CreepInput { phi_per_m: 0.0, ..input };
            let g = law.forces(&no_spin);
            prop_assert!(g.fx_n * xi + g.fy_n * eta <= 0.0, "{}", law.name());
            prop_assert!(g.fx_n * xi <= 1e-12 * g.fx_n.abs(), "{}: Fx {} for ξ {}", law.name(), g.fx_n, xi);
        }
    }
}

/// Issue 40, item 3: in full sliding FASTSIM's force opposes the slip and is μN, whatever the
/// ratio of Kalker's coefficients (a/b = 0.5: f11/f22 = 1.23): with the blended flexibilities
/// (the default) its direction is the slip's to 1e-3 rad; with Kalker's constant ones it turns
/// toward (ξ/L1, η/L2), here by more than 0.03 rad. Without spin, exact by the blending's
/// construction (one flexibility in full slip); the tolerance is the grid's.
#[test]
fn issue_40_fastsim_in_full_slip_opposes_the_slip() {
    use raildyn::creep::{Flexibility, GridLayout, TractionBound};
    let mut i = tractcurv(0.0);
    for (xi, eta) in [(0.02, 0.02), (0.03, -0.01), (-0.01, 0.04)] {
        (i.xi, i.eta) = (xi, eta);
        let slip = eta.atan2(xi);
        for (flexibility, close) in [(Flexibility::Blended, true), (Flexibility::Constant, false)] {
            let law = Fastsim::new(48, 44, TractionBound::Parabolic, GridLayout::Strips)
                .unwrap()
                .with_flexibility(flexibility);
            let f = law.forces(&i);
            let force = (-f.fy_n).atan2(-f.fx_n);
            let turned = (force - slip).abs();
            let mu_n = i.friction * i.normal_load_n;
            assert!(((f.fx_n.hypot(f.fy_n)) / mu_n - 1.0).abs() < 1e-3, "{f:?}");
            if close {
                assert!(turned < 1e-3, "{flexibility:?} ({xi}, {eta}): {turned} rad");
            } else {
                assert!(turned > 0.03, "{flexibility:?} ({xi}, {eta}): {turned} rad");
            }
        }
    }
}
