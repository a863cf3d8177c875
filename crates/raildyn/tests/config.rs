//! Configuration: layering, unit conversion and every validation rule with its exact message.

use raildyn::config::{Config, ConfigError, ContactModel, Location, Param, ParamValue, load};

fn file(text: &str) -> Result<Config, ConfigError> {
    load(Some(text), &[])
}

fn sets(args: &[&str]) -> Result<Config, ConfigError> {
    let owned: Vec<String> = args.iter().map(|s| s.to_string()).collect();
    load(None, &owned)
}

fn file_err(text: &str) -> String {
    file(text).unwrap_err().report(Some("m.toml"))
}

fn set_err(args: &[&str]) -> String {
    sets(args).unwrap_err().report(None)
}

#[test]
fn defaults_are_the_papers_values() {
    // Paper, nomenclature and §2.3: e0 = 0.75 m, K̄x = 1.73e5, Kx = Ky = 5e6 N/m, m = 1500 kg,
    // M = 3020 kg, M̄ = 43 200 kg, Rc = 2000 m, r0 = 0.45 m, R' = 0.3 m, β = 0, γe = 0.2.
    let c = load(None, &[]).unwrap();
    assert_eq!(c, Config::default());
    assert_eq!(c.wheelset.contact_half_distance_m, 0.75);
    assert_eq!(c.secondary.longitudinal_stiffness_n_m, 1.73e5);
    assert_eq!(c.primary.longitudinal_stiffness_n_m, 5e6);
    assert_eq!(c.primary.lateral_stiffness_n_m, 5e6);
    assert_eq!(c.wheelset.mass_kg, 1500.0);
    assert_eq!(c.bogie.mass_kg, 3020.0);
    assert_eq!(c.car_body.mass_kg, 43_200.0);
    assert_eq!(c.track.curve_radius_m, 2000.0);
    assert_eq!(c.wheelset.rolling_radius_m, 0.45);
    assert_eq!(c.contact.rail_transverse_radius_m, 0.3);
    assert_eq!(c.track.rail_inclination_rad.rad(), 0.0);
    assert_eq!(c.contact.equivalent_conicity, Some(0.2));
    assert_eq!(c.contact.model, ContactModel::TwoArcLinear);
    // Table 1, loaded case: W = 17 000 kg.
    assert_eq!(c.wheelset.load_kg, 17_000.0);
}

#[test]
fn shown_config_reloads_identically() {
    let c = sets(&[
        "track.rail_inclination_rad=1:40",
        "contact.model=two-arc-exact",
    ])
    .unwrap();
    let text = toml::to_string(&c).unwrap();
    assert_eq!(file(&text).unwrap(), c);
}

#[test]
fn partial_file_changes_only_what_it_names() {
    let c = file("[wheelset]\nmass_kg = 1600\n").unwrap();
    assert_eq!(c.wheelset.mass_kg, 1600.0);
    assert_eq!(c.wheelset.rolling_radius_m, 0.45);
    assert_eq!(c.contact, Config::default().contact);
}

#[test]
fn inclination_as_ratio_and_lengths_in_mm() {
    let c = file("[track]\nrail_inclination_rad = \"1:40\"\ncant_mm = 150\n").unwrap();
    assert_eq!(c.track.rail_inclination_rad.rad(), (1.0f64 / 40.0).atan());
    assert!((c.track.cant_m - 0.150).abs() < 1e-15);
    let c = sets(&[
        "wheelset.rolling_radius_mm=460",
        "track.rail_inclination_rad=1:20",
    ])
    .unwrap();
    assert!((c.wheelset.rolling_radius_m - 0.46).abs() < 1e-15);
    assert_eq!(c.track.rail_inclination_rad.rad(), (1.0f64 / 20.0).atan());
    assert_eq!(
        file_err("[track]\ncant_mm = 150\ncant_m = 0.1\n"),
        "m.toml:2: track.cant_mm: track.cant_m is given too; give one of the two"
    );
    assert_eq!(
        file_err("[track]\nrail_inclination_rad = \"1:0\"\n"),
        "m.toml:2: track.rail_inclination_rad: inclination \"1:0\": N in \"1:N\" must be a positive number (or inf)"
    );
}

#[test]
fn conicity_and_wheel_radius_are_one_quantity() {
    assert_eq!(
        file_err("[contact]\nequivalent_conicity = 0.2\nwheel_transverse_radius_m = 0.5\n"),
        "m.toml:3: contact: give exactly one of equivalent_conicity and wheel_transverse_radius_m (both are given)"
    );
    assert_eq!(
        file_err("\n[contact]\nmodel = \"two-arc-exact\"\n"),
        "m.toml:2: contact: give exactly one of equivalent_conicity and wheel_transverse_radius_m (neither is given)"
    );
    let c = file("[contact]\nwheel_transverse_radius_m = 0.5\n").unwrap();
    assert_eq!(c.contact.equivalent_conicity, None);
    // On the command line one replaces the other.
    let c = sets(&["contact.wheel_transverse_radius_m=0.5"]).unwrap();
    assert_eq!(
        (
            c.contact.equivalent_conicity,
            c.contact.wheel_transverse_radius_m
        ),
        (None, Some(0.5))
    );
    let owned = vec!["contact.equivalent_conicity=0.1".to_string()];
    let c = load(Some("[contact]\nwheel_transverse_radius_m = 0.5\n"), &owned).unwrap();
    assert_eq!(
        (
            c.contact.equivalent_conicity,
            c.contact.wheel_transverse_radius_m
        ),
        (Some(0.1), None)
    );
}

#[test]
fn non_finite_numbers_are_rejected_everywhere() {
    assert_eq!(
        file_err("[wheelset]\nload_kg = nan\n"),
        "m.toml:2: wheelset.load_kg = NaN: must be a finite number"
    );
    assert_eq!(
        file_err("[primary]\n\nlateral_stiffness_n_m = inf\n"),
        "m.toml:3: primary.lateral_stiffness_n_m = inf: must be a finite number"
    );
    assert_eq!(
        set_err(&["creep.poisson_ratio=-inf"]),
        "--set creep.poisson_ratio=-inf: creep.poisson_ratio = -inf: must be a finite number"
    );
}

#[test]
fn masses_inertias_and_lengths_must_be_positive() {
    for key in [
        "wheelset.mass_kg",
        "wheelset.roll_inertia_kg_m2",
        "wheelset.spin_inertia_kg_m2",
        "wheelset.yaw_inertia_kg_m2",
        "wheelset.rolling_radius_m",
        "wheelset.contact_half_distance_m",
        "contact.rail_transverse_radius_m",
        "bogie.mass_kg",
        "bogie.yaw_inertia_kg_m2",
        "bogie.half_wheelbase_m",
        "car_body.mass_kg",
        "car_body.half_bogie_distance_m",
        "primary.half_lateral_spacing_m",
        "creep.youngs_modulus_pa",
        "creep.friction_coefficient",
        "track.gauge_m",
    ] {
        for v in ["0", "-1"] {
            let arg = format!("{key}={v}");
            assert_eq!(
                set_err(&[&arg]),
                format!("--set {arg}: {key} = {v}: must be positive"),
            );
        }
    }
}

#[test]
fn zero_load_and_zero_stiffness_are_allowed_negative_are_not() {
    // Table 1's unloaded case has W = 0; a free wheelset has no restraint.
    let c = sets(&["wheelset.load_kg=0", "restraint.lateral_stiffness_n_m=0"]).unwrap();
    assert_eq!(c.wheelset.load_kg, 0.0);
    assert_eq!(
        set_err(&["wheelset.load_kg=-1"]),
        "--set wheelset.load_kg=-1: wheelset.load_kg = -1: must not be negative"
    );
    for key in [
        "primary.longitudinal_stiffness_n_m",
        "primary.lateral_stiffness_n_m",
        "secondary.longitudinal_stiffness_n_m",
        "secondary.lateral_stiffness_n_m",
        "restraint.lateral_stiffness_n_m",
        "restraint.yaw_stiffness_n_m_rad",
    ] {
        sets(&[&format!("{key}=0")]).unwrap();
        let arg = format!("{key}=-5");
        assert_eq!(
            set_err(&[&arg]),
            format!("--set {arg}: {key} = -5: must not be negative")
        );
    }
}

#[test]
fn given_creep_coefficients() {
    let given = [
        "creep.coefficients=given",
        "creep.f11_n=1e7",
        "creep.f22_n=1e7",
        "creep.f23_n_m=0",
        "creep.f33_n_m2=0",
    ];
    let c = sets(&given).unwrap();
    assert_eq!(c.creep.f11_n, Some(1e7));
    assert_eq!(
        set_err(&[given[0], given[1], given[2], given[3], "creep.f33_n_m2=-2"]),
        "--set creep.f33_n_m2=-2: creep.f33_n_m2 = -2: must not be negative"
    );
    assert_eq!(
        set_err(&given[..4]),
        "creep.f33_n_m2: required when creep.coefficients = \"given\""
    );
    assert_eq!(
        set_err(&["creep.f11_n=1e7"]),
        "--set creep.f11_n=1e7: creep.f11_n = 10000000: is only used when creep.coefficients = \"given\" (it is \"hertz\")"
    );
    assert_eq!(
        set_err(&["contact.model=conical"]),
        "creep.coefficients: \"hertz\" needs a contact curvature, and the conical model's knife-edge rails have none; use coefficients = \"given\" with f11_n, f22_n, f23_n_m, f33_n_m2"
    );
    let mut conical = given.to_vec();
    conical.push("contact.model=conical");
    sets(&conical).unwrap();
    conical.push("contact.wheel_transverse_radius_m=0.5");
    assert_eq!(
        set_err(&conical),
        "--set contact.wheel_transverse_radius_m=0.5: contact.wheel_transverse_radius_m: the conical model takes contact.equivalent_conicity, not a wheel radius"
    );
}

#[test]
fn material_and_track_rules() {
    assert_eq!(
        set_err(&["creep.poisson_ratio=0.5"]),
        "--set creep.poisson_ratio=0.5: creep.poisson_ratio = 0.5: must lie in [0, 0.5)"
    );
    assert_eq!(
        set_err(&["track.curve_radius_m=0"]),
        "--set track.curve_radius_m=0: track.curve_radius_m = 0: must be non-zero (positive for a left-hand curve, negative for a right-hand one)"
    );
    sets(&["track.curve_radius_m=-500"]).unwrap();
    assert_eq!(
        set_err(&["track.cant_m=1.5"]),
        "--set track.cant_m=1.5: track.cant_m = 1.5: must be smaller in magnitude than track.gauge_m = 1.435"
    );
}

#[test]
fn wheel_arc_tighter_than_rail_crown_is_rejected() {
    assert_eq!(
        set_err(&["contact.wheel_transverse_radius_m=0.3"]),
        "--set contact.wheel_transverse_radius_m=0.3: contact.wheel_transverse_radius_m = 0.3: a concave wheel arc must be wider than the rail crown (R > R' = 0.3 m); with 0 < R <= R' there is no single contact point"
    );
    assert_eq!(
        file_err("[contact]\nwheel_transverse_radius_m = 0\n"),
        "m.toml:2: contact.wheel_transverse_radius_m = 0: must be non-zero (negative for a convex tread)"
    );
    // A convex tread (R < 0) is allowed.
    sets(&["contact.wheel_transverse_radius_m=-0.5"]).unwrap();
}

#[test]
fn contact_angle_rules() {
    // e0·cos δ'0 − r0·sin δ'0 ≤ 0 ⇔ tan δ'0 ≥ e0/r0 = 5/3, δ'0 ≥ 1.0304 rad.
    let msg = set_err(&["track.rail_inclination_rad=1.1"]);
    assert!(
        msg.starts_with(
            "--set track.rail_inclination_rad=1.1: track.rail_inclination_rad = 1.1: e0·cos δ'0 − r0·sin δ'0 = "
        ),
        "{msg}"
    );
    assert!(
        msg.ends_with("m must be positive (δ'0 = δ0 + β = 1.125 rad; Γ and γe have a pole there)")
    );
    assert_eq!(
        set_err(&["contact.central_contact_angle_rad=-0.025"]),
        "--set contact.central_contact_angle_rad=-0.025: contact.central_contact_angle_rad = -0.025: δ'0 = δ0 + β = -0.025 rad must lie in (0, π/2)"
    );
    assert_eq!(
        set_err(&["contact.equivalent_conicity=0"]),
        "--set contact.equivalent_conicity=0: contact.equivalent_conicity = 0: must be positive"
    );
}

#[test]
fn unknown_keys_types_and_syntax() {
    assert_eq!(
        file_err("[wheelset]\nmass_kg = 1500\nmassa_kg = 3\n"),
        "m.toml:3: unknown key wheelset.massa_kg; expected one of mass_kg, roll_inertia_kg_m2, spin_inertia_kg_m2, yaw_inertia_kg_m2, rolling_radius_m, contact_half_distance_m, load_kg"
    );
    assert_eq!(
        file_err("[whelset]\nmass_kg = 5\n"),
        "m.toml:1: unknown key whelset; expected one of wheelset, contact, track, bogie, car_body, primary, secondary, creep, restraint, effects, operation, vehicle"
    );
    assert_eq!(
        file_err("[wheelset]\nmass_kg = \"heavy\"\n"),
        "m.toml:2: wheelset.mass_kg: invalid type: string \"heavy\", expected f64"
    );
    assert_eq!(
        file_err("[contact]\nmodel = \"two-arc\"\nequivalent_conicity = 0.1\n"),
        "m.toml:2: contact.model: unknown variant `two-arc`, expected one of `two-arc-linear`, `two-arc-exact`, `conical`, `profiles`"
    );
    let e = file("[wheelset\nmass_kg = 5\n").unwrap_err();
    assert_eq!(e.location(), Location::Line(1));
    assert!(e.to_string().starts_with("TOML syntax: "), "{e}");
    assert_eq!(
        set_err(&["wheelset=3"]),
        "--set wheelset=3: the key must be section.key (track.curve_radius_m) or vehicle.<name>.<key> for a described vehicle's body, wheelset or element (vehicle.primary1.lateral_stiffness_n_m)"
    );
    assert_eq!(
        set_err(&["wheelset.mass_kg"]),
        "--set wheelset.mass_kg: expected section.key=value, e.g. track.curve_radius_m=500"
    );
    assert_eq!(
        set_err(&["wheelset.mass_kg="]),
        "--set wheelset.mass_kg=: the value is empty"
    );
}

#[test]
fn creep_law_parameters() {
    let c = sets(&[
        "creep.law=fastsim",
        "creep.fastsim_cells_x=20",
        "creep.fastsim_cells_y=20",
    ])
    .unwrap();
    assert_eq!(raildyn::model::creep_law(&c).unwrap().name(), "fastsim");
    assert_eq!(
        set_err(&["creep.fastsim_cells_y=0"]),
        "--set creep.fastsim_cells_y=0: creep.fastsim_cells_y = 0: must lie in 1 … 10 000"
    );
    assert_eq!(
        set_err(&["creep.polach_ka=0"]),
        "--set creep.polach_ka=0: creep.polach_ka = 0: must lie in (0, 1]"
    );
    assert_eq!(
        set_err(&["creep.polach_friction_ratio=1.5"]),
        "--set creep.polach_friction_ratio=1.5: creep.polach_friction_ratio = 1.5: must lie in (0, 1]"
    );
    assert_eq!(
        set_err(&["creep.law=kalker"]),
        "--set creep.law=kalker: creep.law: unknown variant `kalker`, expected one of `linear`, `shen-hedrick-elkins`, `polach`, `fastsim`"
    );
    // Hertz coefficients from the paper's centred contact (two-arc, γe = 0.2) under 80 kN.
    let c = Config::default();
    let k = raildyn::model::contact_geometry(&c)
        .unwrap()
        .evaluate(0.0, 0.0)
        .unwrap()
        .left
        .curvatures
        .unwrap();
    let m = raildyn::model::contact_mechanics(&c, k.a_per_m(), k.b_per_m(), 80e3).unwrap();
    assert!(
        m.ellipse.b_m > m.ellipse.a_m,
        "B < A: the ellipse is long across"
    );
    let kal = m.kalker.unwrap();
    let g = 2.1e11 / (2.0 * 1.28);
    let ab = m.ellipse.a_m * m.ellipse.b_m;
    assert!((m.coefficients.f11_n - g * ab * kal.c11).abs() < 1e-6 * m.coefficients.f11_n);
}

#[test]
fn a_profile_config_file_needs_no_conicity() {
    // `model = "profiles"` takes its geometry from the profiles: the two-arc pair
    // (equivalent_conicity | wheel_transverse_radius_m) may be left out of the file's [contact].
    let text = "[contact]\nmodel = \"profiles\"\nwheel_profile = \"s1002\"\nrail_profile = \"60e1\"\nback_to_back_mm = 1360\n\n[track]\nrail_inclination_rad = \"1:40\"\n";
    let c = raildyn::config::load(Some(text), &[]).unwrap();
    assert_eq!(c.contact.model, raildyn::config::ContactModel::Profiles);
    assert!((c.contact.back_to_back_m - 1.36).abs() < 1e-12);
    // Other models still need exactly one of the pair.
    let e = raildyn::config::load(Some("[contact]\nmodel = \"two-arc-exact\"\n"), &[]).unwrap_err();
    assert!(e.to_string().contains("exactly one of"), "{e}");
}

/// A pool of values for every key: valid ones and ones that break a rule or the type.
fn values_for(p: Param) -> Vec<ParamValue> {
    let mut v: Vec<ParamValue> = [-1.0, 0.0, 0.003, 0.5, 1.0, 48.0, 1e6, 2e11]
        .into_iter()
        .map(ParamValue::Number)
        .collect();
    v.extend([true, false].map(ParamValue::Bool));
    for t in [
        "1:40", "profiles", "conical", "fastsim", "given", "elliptic", "contact", "s1002", "",
        "nonsense",
    ] {
        v.push(ParamValue::Text(t.into()));
    }
    let _ = p;
    v
}

/// The text of a value as `--set` takes it (a whole number as an integer, as a user writes it).
fn text(v: &ParamValue) -> String {
    match v {
        ParamValue::Number(x) if x.fract() == 0.0 => format!("{}", *x as i64),
        ParamValue::Number(x) => format!("{x:?}"),
        ParamValue::Bool(b) => b.to_string(),
        ParamValue::Text(t) => format!("{t:?}"),
    }
}

/// `Config::with` validates exactly as loading does: for every key and a pool of values (valid,
/// breaking a rule, of the wrong type), the typed change and `--set key=value` both succeed with
/// the same config, or both fail with the same message.
/// Checked against the loader itself, not against a stored output.
#[test]
fn config_with_validates_exactly_as_loading_does() {
    let base = Config::default();
    let mut checked = 0;
    for &p in Param::ALL {
        for v in values_for(p) {
            let arg = format!("{}={}", p.key(), text(&v));
            // A text key reads `--set key=-1` as the text "-1" (a profile named 60e1).
            let typed = match (&v, p.is_text()) {
                (ParamValue::Number(_) | ParamValue::Bool(_), true) => {
                    base.with(p, ParamValue::Text(text(&v)))
                }
                _ => base.with(p, v.clone()),
            };
            let loaded = load(None, std::slice::from_ref(&arg));
            match (&typed, &loaded) {
                (Ok(a), Ok(b)) => assert_eq!(a, b, "{arg}"),
                (Err(a), Err(b)) => assert_eq!(a.to_string(), b.to_string(), "{arg}"),
                _ => panic!("{arg}: with {typed:?}, load {loaded:?}"),
            }
            checked += 1;
        }
    }
    assert_eq!(checked, Param::ALL.len() * 20);
    // Several changes validated once: the first broken rule of the whole, as for a file.
    let e = base
        .with_all([
            (Param::TrackCurveRadiusM, 0.0),
            (Param::WheelsetMassKg, -1.0),
        ])
        .unwrap_err();
    assert_eq!(e.to_string(), "wheelset.mass_kg = -1: must be positive");
}

/// Issue 39 item 9: the rules `raildyn config keys` lists are the rules validation enforces.
/// Six differed (the back-to-back, the linearisation amplitude, the right wheel's rolling radius
/// with ends the table included and validation refused, zero radii the table allowed, the
/// profile table's step): every value inside a key's listed range is accepted and every value
/// outside refused, on the paper's model and on real profiles, unless the key's rule names what
/// else it depends on (`ranges::depends`).
#[test]
fn config_keys_rules_are_the_rules_validation_enforces() {
    use raildyn::config::{Config, Param, ranges};
    let base = Config::default();
    let profiles = base.with(Param::ContactModel, "profiles").unwrap();
    for cfg in [&base, &profiles] {
        for &p in Param::ALL {
            let Some(r) = ranges::range(p) else { continue };
            if ranges::depends(p).is_some() {
                continue;
            }
            let span = r.max - r.min;
            let inside = [
                if r.min_included {
                    r.min
                } else {
                    r.min + 1e-9 * span
                },
                r.min + 1e-3 * span,
                r.min + 0.5 * span,
                if r.max_included {
                    r.max
                } else {
                    r.max - 1e-9 * span
                },
            ];
            for v in inside.into_iter().filter(|&v| !(r.nonzero && v == 0.0)) {
                if let Err(e) = cfg.with(p, v) {
                    panic!(
                        "{} = {v:e} lies in {}: {}",
                        p.key(),
                        ranges::rule(p),
                        e.report(None)
                    );
                }
            }
            let outside = [r.min - 1e-6 * span.max(1.0), r.max + 1e-6 * span.max(1.0)];
            for v in outside.into_iter().chain(r.nonzero.then_some(0.0)) {
                assert!(
                    cfg.with(p, v).is_err(),
                    "{} = {v:e} lies outside {} and was accepted",
                    p.key(),
                    ranges::rule(p)
                );
            }
        }
    }
}
