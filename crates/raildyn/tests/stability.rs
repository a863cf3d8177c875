//! Linear stability against `shared/reference/wheelset-dynamics.md` and the paper's Table 1.

use raildyn::analysis::stability::{Instability, LinearSystem, StabilityError};
use raildyn::config::{Config, load};
use raildyn::study::paper::stability::{
    PAPER_CONICITIES, PAPER_LOADS_KG, TABLE1_BETA_RAD, TABLE1_VC_M_S, critical_speed_vs_inclination,
};
use raildyn::vehicle::StabilityModel;

mod common;

fn config(sets: &[&str]) -> Config {
    let owned: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    load(None, &owned).unwrap()
}

/// The check case: m = 1813 kg, I = 1120 kg·m², r0 = 0.46 m, l = 0.75 m, λ = 0.184,
/// f11 = f22 = 10 MN, conical, gravitational stiffness, spin and gyroscopic effects off.
fn textbook(extra: &[&str]) -> Config {
    let mut s = vec![
        "contact.model=conical",
        "contact.equivalent_conicity=0.184",
        "wheelset.rolling_radius_m=0.46",
        "wheelset.contact_half_distance_m=0.75",
        "wheelset.mass_kg=1813",
        "wheelset.yaw_inertia_kg_m2=1120",
    ];
    s.extend_from_slice(&common::TEXTBOOK_CREEP);
    s.extend_from_slice(extra);
    config(&s)
}

#[test]
fn restrained_wheelset_matches_the_closed_form() {
    // wheelset-dynamics.md: ky = 1 MN/m, kψ = 2 MN·m/rad → Vc = 47.5 m/s; Routh–Hurwitz form
    // Vc² = (r0·l/λ)·(f22·kψ + f11·l²·ky)/P / [1 − r0·l·(m·kψ − I·ky)²/(4λ·P²)], P = m·f11·l² + I·f22.
    let c = textbook(&[
        "restraint.lateral_stiffness_n_m=1e6",
        "restraint.yaw_stiffness_n_m_rad=2e6",
    ]);
    let s = common::model(&c)
        .stability_system(StabilityModel::RestrainedWheelset)
        .unwrap();
    let (m, i, r0, l, lam, f, ky, kp) = (1813.0f64, 1120.0, 0.46, 0.75, 0.184, 1e7, 1e6, 2e6);
    let p = m * f * l * l + i * f;
    let closed = ((r0 * l / lam) * (f * kp + f * l * l * ky)
        / p
        / (1.0 - r0 * l * (m * kp - i * ky).powi(2) / (4.0 * lam * p * p)))
        .sqrt();
    assert!((closed - 47.5).abs() < 0.05);
    let vc = s
        .critical_speed(1.0, 300.0, 60)
        .unwrap()
        .critical_speed_m_s
        .unwrap();
    assert!((vc / closed - 1.0).abs() < 1e-3, "{vc} vs {closed}");
    // The largest real part changes sign between 0.98·Vc and 1.02·Vc.
    assert!(s.leading_eigenvalue(0.98 * closed).unwrap().0 < 0.0);
    assert!(s.leading_eigenvalue(1.02 * closed).unwrap().0 > 0.0);
}

#[test]
fn free_wheelset_in_reduced_form_is_always_unstable() {
    // wheelset-dynamics.md: with ky = kψ = 0 the wheelset is unstable at every speed (Vc = 0).
    let s = common::model(&textbook(&[]))
        .stability_system(StabilityModel::FreeWheelset)
        .unwrap();
    let r = s.critical_speed(0.1, 300.0, 50).unwrap();
    assert!(r.unstable_from_start && r.critical_speed_m_s.is_none());
    // The kinematic oscillation grows: an oscillatory instability, named so (issue 14 item 6).
    assert_eq!(r.instability, Some(Instability::Hunting));
    for v in [1.0, 10.0, 100.0] {
        assert!(s.leading_eigenvalue(v).unwrap().0 > 0.0);
    }
}

#[test]
fn paper_wheelset_matrices_match_the_printed_terms() {
    // Eq. (19), (22), (23) with T = Γ: b_v = 2C22·χ²/(V cos²δ), c_v1 = −2C22·χ/cos²δ,
    // c_vp1 ⊃ 2C11·γe·e0/r0, c_vp ⊃ 2C23, b_v1 ⊃ −V·Γ·Iy/r0 + 2C23·χ/V,
    // c_v ⊃ −2C23·χ·γe/(R·r0·sin δ) (two-arc, δ = δ'0).
    let c = config(&["track.rail_inclination_rad=0.1"]);
    let m = common::model(&c);
    let f = m.centred_creep_coefficients().unwrap();
    let w = m.wheelset_matrices(&m.centred_contact().unwrap(), &f);
    let arc = raildyn::model::two_arc(&c).unwrap();
    let (d, g, gam, r) = (
        arc.delta0,
        arc.roll_coefficient(),
        arc.equivalent_conicity(),
        arc.wheel_radius(),
    );
    let (cd, sd) = (d.cos(), d.sin());
    let chi = 0.75 * cd / (0.75 * cd - 0.45 * sd);
    let rel = |a: f64, b: f64| ((a - b) / b).abs();
    assert!(rel(w.creep_damping[0][0], 2.0 * f.f22_n * chi * chi / (cd * cd)) < 1e-6);
    assert!(rel(w.stiffness[0][1], -2.0 * f.f22_n * chi / (cd * cd)) < 1e-6);
    assert!(rel(w.creep_damping[0][1], 2.0 * f.f23_n_m * chi) < 1e-6);
    assert!(rel(w.gyroscopic[0][1], -g * 93.0 / 0.45) < 1e-6);
    let spin_yy = -2.0 * f.f23_n_m * chi * gam / (r * 0.45 * sd);
    let grav_yy =
        c.wheelset.load_kg * 9.80665 * common::model(&c).centred_contact().unwrap().height_yy;
    assert!(rel(w.stiffness[0][0], spin_yy + grav_yy) < 1e-5);
    assert!(
        rel(
            w.stiffness[1][0] - 2.0 * f.f33_n_m2 * cd * cd * (-gam / (r * sd)) / 0.45,
            2.0 * f.f11_n * gam * 0.75 / 0.45
        ) < 1e-5
    );
}

#[test]
fn bad_inputs_are_errors() {
    let s = common::model(&Config::default())
        .stability_system(StabilityModel::FreeWheelset)
        .unwrap();
    assert_eq!(
        s.critical_speed(0.0, 300.0, 10).unwrap_err().to_string(),
        "speed_min_m_s = 0: must be positive and finite"
    );
    assert_eq!(
        s.critical_speed(50.0, 50.0, 10).unwrap_err().to_string(),
        "speed_max_m_s = 50: must be finite and above speed_min_m_s"
    );
    assert!(matches!(
        s.eigenvalues(-1.0),
        Err(StabilityError::Invalid { .. })
    ));
    let mut z = LinearSystem::zeros(&["a", "b"]);
    z.add_mass(0, 1.0);
    assert_eq!(
        z.eigenvalues(10.0).unwrap_err().to_string(),
        "the mass matrix is singular (a degree of freedom without inertia: b)"
    );
}

#[test]
fn bogie_is_stable_at_low_speed_and_has_a_critical_speed() {
    let s = common::model(&Config::default())
        .stability_system(StabilityModel::Bogie)
        .unwrap();
    assert_eq!(s.n(), 6);
    assert!(s.leading_eigenvalue(5.0).unwrap().0 < 0.0);
    let r = s.critical_speed(1.0, 300.0, 60).unwrap();
    let vc = r.critical_speed_m_s.unwrap();
    // Measured 50.50 m/s at 5.79 Hz with the defaults (docs/VALIDATION.md).
    assert!((vc - 50.50).abs() < 0.05, "{vc}");
}

#[test]
fn table1_regenerated_with_the_cliff_at_the_straight_cone() {
    // The loaded wheelset loses its critical speed (unstable from the lowest speed) within a
    // few hundredths of a radian past the β where eq. (4) gives a straight cone
    // (docs/model.md §3.2): the "cliff" of Figures 10–11.
    let poles = [0.0041, 0.0316, 0.0822, 0.1420, 0.2066];
    for (k, &g) in PAPER_CONICITIES.iter().enumerate() {
        let betas: Vec<f64> = (0..=12)
            .map(|i| poles[k] - 0.03 + 0.005 * i as f64)
            .filter(|b| *b >= 0.0)
            .collect();
        let curves = critical_speed_vs_inclination(
            &Config::default(),
            &[g],
            &[17_000.0],
            &betas,
            (0.1, 300.0),
        );
        let unstable: Vec<bool> = curves[0]
            .points
            .iter()
            .map(|p| p.critical.is_some_and(|c| c.unstable_from_start))
            .collect();
        let first = unstable.iter().position(|&u| u).unwrap();
        assert!(unstable[first..].iter().all(|&u| u), "γe {g}: {unstable:?}");
        let beta_cliff = betas[first];
        assert!(
            beta_cliff > poles[k] - 0.005 && beta_cliff < poles[k] + 0.045,
            "γe {g}: cliff at {beta_cliff}"
        );
    }
    // Side by side at Table 1's β (printed for docs/VALIDATION.md).
    for (k, &g) in PAPER_CONICITIES.iter().enumerate() {
        let c = critical_speed_vs_inclination(
            &Config::default(),
            &[g],
            &PAPER_LOADS_KG,
            &[TABLE1_BETA_RAD[k]],
            (0.1, 300.0),
        );
        let show = |p: &raildyn::study::paper::stability::StabilityPoint| match p.critical {
            Some(c) if c.unstable_from_start => "unstable from 0.1 m/s".to_string(),
            Some(c) if c.stable_throughout => "stable to 300 m/s".to_string(),
            Some(c) => format!("{:.2} m/s", c.critical_speed_m_s.unwrap_or(f64::NAN)),
            None => p.error.clone().unwrap_or_default(),
        };
        println!(
            "γe {g}, β {}: W = 17000 kg: {} (paper {}); W = 0: {} (paper {})",
            TABLE1_BETA_RAD[k],
            show(&c[1].points[0]),
            TABLE1_VC_M_S[k].0,
            show(&c[0].points[0]),
            TABLE1_VC_M_S[k].1
        );
    }
}

#[test]
fn vehicle_has_17_dofs_no_rigid_body_mode_and_is_stable_at_low_speed() {
    let s = common::model(&Config::default())
        .stability_system(StabilityModel::Vehicle)
        .unwrap();
    assert_eq!(s.n(), 17);
    let ev = s.eigenvalues(5.0).unwrap();
    assert_eq!(ev.len(), 34);
    // The track holds every DOF (creep and suspension): no zero eigenvalue.
    assert!(ev.iter().all(|(re, im)| re.hypot(*im) > 1e-3), "{ev:?}");
    assert!(
        ev[0].0 < 0.0,
        "stable at 5 m/s with the dampers: {:?}",
        ev[0]
    );
    // Car-body modes in the usual band: lateral, yaw and roll between 0.3 and 1.5 Hz.
    let modes = s.modes(10.0).unwrap();
    for dof in ["body lateral", "body yaw", "body roll"] {
        let m = modes
            .iter()
            .find(|m| {
                m.shape
                    .iter()
                    .max_by(|a, b| a.magnitude.total_cmp(&b.magnitude))
                    .unwrap()
                    .dof
                    == dof
            })
            .unwrap();
        assert!(
            (0.3..1.5).contains(&m.frequency_hz),
            "{dof}: {} Hz",
            m.frequency_hz
        );
    }
    // Measured: Vc = 50.66 m/s for the defaults, next to the bogie's 50.50 m/s.
    let vc = s
        .critical_speed(1.0, 300.0, 40)
        .unwrap()
        .critical_speed_m_s
        .unwrap();
    assert!((vc - 50.66).abs() < 0.05, "{vc}");
}

#[test]
fn vehicle_with_rigid_primary_approaches_the_rigid_bogie() {
    // With the primary yaw and lateral coupling made stiff the wheelsets lock into their frame;
    // the vehicle's hunting tends to that of the bogie model with the same rigid frame (the heavy
    // body on soft secondary springs barely takes part). Measured: 37.46 vs 38.09 m/s at 1e10,
    // 37.05 vs 37.70 m/s at 1e12 N/m.
    let vc = |model, k: &str| {
        let lat = format!("primary.lateral_stiffness_n_m={k}");
        let lon = format!("primary.longitudinal_stiffness_n_m={k}");
        common::model(&config(&[&lat, &lon]))
            .stability_system(model)
            .unwrap()
            .critical_speed(1.0, 300.0, 40)
            .unwrap()
            .critical_speed_m_s
            .unwrap()
    };
    let (v10, b10) = (
        vc(StabilityModel::Vehicle, "1e10"),
        vc(StabilityModel::Bogie, "1e10"),
    );
    let (v12, b12) = (
        vc(StabilityModel::Vehicle, "1e12"),
        vc(StabilityModel::Bogie, "1e12"),
    );
    assert!((v12 / b12 - 1.0).abs() < 0.03, "{v12} vs {b12}");
    assert!((v12 / v10 - 1.0).abs() < 0.02 && (b12 / b10 - 1.0).abs() < 0.02);
}

#[test]
fn harmonic_linearisation_of_the_cone_is_its_slope() {
    // r_j = r0 ± γe·y is linear: the gain of its fundamental is γe at every amplitude.
    use raildyn::vehicle::linear::CentredContact;
    let c = textbook(&[]);
    let g = raildyn::model::contact_geometry(&c).unwrap();
    let centre = CentredContact::from_geometry(g.as_ref()).unwrap();
    for a in [1e-3, 3e-3, 8e-3] {
        let h = CentredContact::harmonic(g.as_ref(), a).unwrap();
        assert!((h.conicity - 0.184).abs() < 1e-12, "{a}: {}", h.conicity);
        assert!((h.conicity - centre.conicity).abs() < 1e-9);
        assert_eq!(h.rolling_radius_m, centre.rolling_radius_m);
    }
    assert!(CentredContact::harmonic(g.as_ref(), 0.0).is_err());
    assert!(CentredContact::harmonic(g.as_ref(), f64::NAN).is_err());
}

#[test]
fn harmonic_linearisation_tends_to_the_centred_slopes() {
    // Exact two-arc contact (R = 0.45 from γe = 0.2, R' = 0.3): smooth at the centre, so the
    // describing-function gains approach the derivatives there as A → 0, the error O(A²).
    use raildyn::vehicle::linear::CentredContact;
    let c = config(&["contact.model=two-arc-exact"]);
    let g = raildyn::model::contact_geometry(&c).unwrap();
    let d = CentredContact::from_geometry(g.as_ref()).unwrap();
    let err = |a: f64| {
        let h = CentredContact::harmonic(g.as_ref(), a).unwrap();
        [
            (h.conicity / d.conicity - 1.0).abs(),
            (h.roll_coefficient / d.roll_coefficient - 1.0).abs(),
            (h.contact_angle_slope / d.contact_angle_slope - 1.0).abs(),
            (h.height_yy / d.height_yy - 1.0).abs(),
        ]
    };
    let (e1, e2) = (err(4e-4), err(2e-4));
    for k in 0..4 {
        assert!(e2[k] < 1e-3, "{k}: {e2:?}");
        // Halving A quarters the error (to within the centred differences' own 1e-5 step).
        assert!(e2[k] < 0.3 * e1[k] + 1e-6, "{k}: {e1:?} → {e2:?}");
    }
}

#[test]
fn profiles_restrained_wheelset_matches_the_closed_form_at_the_harmonic_conicity() {
    // S1002 on 60E1 at 1:40 has contact jumps (0.23, 5.0 mm), so its linear models use the
    // harmonic linearisation at 3 mm. With the load, spin and gyroscopic terms off and given
    // creep coefficients, the restrained wheelset is the textbook one of
    // `restrained_wheelset_matches_the_closed_form` with λ the harmonic conicity, except for
    // the roll coupling χ = 1 + r0·Γ on the lateral creep force and m' = m + Ix·Γ²; scaling
    // y by χ turns it into that form with m'/χ², ky/χ² and λ/χ. λ and Γ are taken here from
    // EN 15302's harmonic linearisation (`DeltaR`, Annex C, 2000 points, Δr linear between the
    // table's nodes) of the table's Δr and 2ψ: independent of `CentredContact::harmonic`.
    use raildyn::contact::ContactGeometry;
    use raildyn::contact::conicity::{ConicityMethod, DeltaR};
    let mut sets = vec![
        "contact.model=profiles",
        "track.rail_inclination_rad=\"1:40\"",
        "wheelset.load_kg=0",
        "restraint.lateral_stiffness_n_m=1e6",
        "restraint.yaw_stiffness_n_m_rad=2e6",
    ];
    sets.extend_from_slice(&common::TEXTBOOK_CREEP);
    let c = config(&sets);
    let table = raildyn::model::profile_table(&c).unwrap();
    let mut dr = Vec::new();
    let mut roll = Vec::new();
    for &y in table.shifts() {
        let w = table.evaluate(y, 0.0).unwrap();
        dr.push((y, w.delta_r_m()));
        roll.push((y, 2.0 * w.roll_rad));
    }
    let a = 3e-3;
    let lam = DeltaR::new(&dr)
        .unwrap()
        .equivalent_conicity(a, ConicityMethod::Harmonic)
        .unwrap();
    let gamma = DeltaR::new(&roll)
        .unwrap()
        .equivalent_conicity(a, ConicityMethod::Harmonic)
        .unwrap();
    let k = common::model(&c).centred_contact().unwrap();
    println!(
        "harmonic at 3 mm: γe {:.6} (DeltaR {lam:.6}), Γ {:.6} (DeltaR {gamma:.6}) rad/m",
        k.conicity, k.roll_coefficient
    );
    assert!(
        (k.conicity - lam).abs() < 2e-4 * lam,
        "{} vs {lam}",
        k.conicity
    );
    assert!((k.roll_coefficient - gamma).abs() < 2e-3 * gamma.abs());

    let (r0, l) = (k.rolling_radius_m, k.lateral_position_m);
    let chi = 1.0 + r0 * gamma;
    let m = (c.wheelset.mass_kg + c.wheelset.roll_inertia_kg_m2 * gamma * gamma) / (chi * chi);
    let (i, f, ky, kp) = (c.wheelset.yaw_inertia_kg_m2, 1e7, 1e6 / (chi * chi), 2e6);
    let lam = lam / chi;
    let p = m * f * l * l + i * f;
    let closed = ((r0 * l / lam) * (f * kp + f * l * l * ky)
        / p
        / (1.0 - r0 * l * (m * kp - i * ky).powi(2) / (4.0 * lam * p * p)))
        .sqrt();
    let vc = common::model(&c)
        .stability_system(StabilityModel::RestrainedWheelset)
        .unwrap()
        .critical_speed(1.0, 300.0, 60)
        .unwrap()
        .critical_speed_m_s
        .unwrap();
    println!("restrained wheelset on profiles: Vc {vc:.4} m/s, closed form {closed:.4} m/s");
    assert!((vc / closed - 1.0).abs() < 1e-3, "{vc} vs {closed}");
}

#[test]
fn a_wide_spread_of_inertias_gives_eigenvalues_that_agree_with_the_hurwitz_criterion() {
    // Issue 14 item 6: with a yaw inertia of 1e-12 kg·m² the state matrix carries rows of 1e19
    // beside rows of 1; unbalanced, faer's QR gave a real +3.0 at 10 m/s where the quartic
    // det(Mλ² + Cλ + K) has the pair −0.081990 ± 7.610706i (its roots to 60 digits, mpmath
    // `polyroots` on the same matrices), and "hunting at 0.000 Hz" at the Hurwitz critical speed.
    let c = Config::default()
        .with(raildyn::config::Param::WheelsetYawInertiaKgM2, 1e-12)
        .unwrap();
    let s = common::model(&c)
        .stability_system(StabilityModel::FreeWheelset)
        .unwrap();
    let (re, im) = s.leading_eigenvalue(10.0).unwrap();
    assert!(
        (re + 0.081990).abs() < 1e-5 && (im - 7.610706).abs() < 1e-5,
        "{re} {im}"
    );
    let r = s.critical_speed(1.0, 100.0, 50).unwrap();
    let v = r.critical_speed_m_s.unwrap();
    // mpmath: re = −0.00109 at 26 m/s, +0.0191 at 27 m/s, ω = 19.79–20.55 rad/s.
    assert!(v > 26.0 && v < 27.0, "{v}");
    assert_eq!(r.instability, Some(Instability::Hunting));
    let f = r.hunting_frequency_hz.unwrap();
    assert!(
        f > 19.7 / std::f64::consts::TAU && f < 20.6 / std::f64::consts::TAU,
        "{f}"
    );
}

#[test]
fn a_car_body_without_lateral_springs_is_neutral_not_unstable() {
    // Issue 14 item 6: with secondary.lateral_stiffness_n_m = 0 the car body's lateral motion
    // has λ = 0 at every speed; its round-off must not decide stability. The critical speed is
    // that of a hunting pair, confirmed by the eigenvalues on either side.
    let c = Config::default()
        .with(raildyn::config::Param::SecondaryLateralStiffnessNM, 0.0)
        .unwrap();
    let s = common::model(&c)
        .stability_system(StabilityModel::Vehicle)
        .unwrap();
    let r = s.critical_speed(1.0, 150.0, 60).unwrap();
    let v = r.critical_speed_m_s.unwrap();
    assert_eq!(r.instability, Some(Instability::Hunting));
    assert!(r.hunting_frequency_hz.unwrap() > 1.0, "{r:?}");
    assert!(s.leading_eigenvalue(0.999 * v).unwrap().0 <= 0.0);
    assert!(s.leading_eigenvalue(1.001 * v).unwrap().0 > 0.0);
}

#[test]
fn a_negative_stiffness_is_a_divergence_from_the_start() {
    // m·ẍ + c·ẋ − k·x = 0: a real root √(k/m)-ish above zero at every speed, no oscillation.
    let mut s = LinearSystem::zeros(&["x", "z"]);
    s.mass = vec![1.0, 0.0, 0.0, 1.0];
    s.stiffness = vec![-4.0, 0.0, 0.0, 9.0];
    s.damping = vec![1.0, 0.0, 0.0, 1.0];
    let r = s.critical_speed(1.0, 100.0, 20).unwrap();
    assert!(r.unstable_from_start);
    assert_eq!(r.instability, Some(Instability::Divergence));
}
