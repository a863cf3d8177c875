//! Real profiles on the command line.

use super::*;

#[test]
fn profile_show_builtin_files_and_errors() {
    let o = raildyn(&[
        "profile", "show", "s1002", "--format", "json", "--every", "100",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let pts = v["points"].as_array().unwrap();
    // S1002, profiles.md: F(−70) = 9.51926 mm at the flange back (z = −F).
    assert!((pts[0]["z_m"].as_f64().unwrap() + 9.51926e-3).abs() < 1e-7);
    let dir = temp_dir("profile");
    let f = dir.join("p.txt");
    std::fs::write(&f, "y z\n0 0\n1 1\n2 nan\n3 1\n").unwrap();
    let e = usage_error(&["profile", "show", f.to_str().unwrap()]);
    assert!(e.ends_with("p.txt:4: a coordinate is not finite"), "{e}");
    let s = dir.join("rail.svg");
    assert!(
        raildyn(&[
            "profile",
            "show",
            "60e1",
            "--inclination",
            "1:20",
            "--svg",
            s.to_str().unwrap()
        ])
        .status
        .success()
    );
    assert!(std::fs::read_to_string(&s).unwrap().contains("<svg"));
    assert!(
        usage_error(&["profile", "show", "60e1", "--inclination", "2:40"])
            .contains("--inclination 2:40")
    );
}

#[test]
fn contact_on_profiles_finds_the_flange_and_names_bad_files() {
    // S1002 on 60E1 at 1:40, gauge 1435, back-to-back 1360 (the config defaults).
    let o = raildyn(&[
        "contact",
        "--set",
        "contact.model=profiles",
        "--set",
        "track.rail_inclination_rad=\"1:40\"",
        "--y-max-mm",
        "8",
        "--y-step-mm",
        "1",
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["model"], "profiles");
    let rows = v["rows"].as_array().unwrap();
    let at = |i: usize, k: &str| rows[i][k].as_f64().unwrap();
    // Δr is odd in y for a symmetric pair, to the contact search's tolerance (the touch point
    // is located to ~1e-12 m by Newton on the gap's slope; 0.1 µm here).
    assert!(at(8, "delta_r_m").abs() < 1e-7);
    assert!((at(1, "delta_r_m") + at(15, "delta_r_m")).abs() < 1e-7);
    // At y = 8 mm the left wheel runs on its flange: S1002's steepest part, section E, has slope
    // BE = 2.747477 (profiles.md; atan = 1.2217 rad = 70°), plus a roll of a few mrad.
    let flange = rows[16]["left"]["contact_angle_rad"].as_f64().unwrap();
    assert!(flange > 0.9 && flange < 1.2217 + 0.02, "{flange}");
    let tread = rows[9]["left"]["contact_angle_rad"].as_f64().unwrap();
    assert!(tread < 0.2, "{tread}");

    // The CSV is computed at each shift, with positions, curvatures and two-point flags.
    let o = raildyn(&[
        "contact",
        "--set",
        "contact.model=profiles",
        "--set",
        "track.rail_inclination_rad=\"1:40\"",
        "--y-max-mm",
        "0",
        "--format",
        "csv",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let row: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(head.len(), 22);
    assert_eq!(head[21], "right_two_point");
    let col = |name: &str| {
        let i = head.iter().position(|h| *h == name).unwrap();
        row[i].parse::<f64>().unwrap()
    };
    // Centred, the contact lies on 60E1's crown arc R1 = 300 mm (profiles.md).
    assert!((col("left_rail_lateral_curvature_per_m") - 1.0 / 0.3).abs() < 1e-3);
    let e = usage_error(&[
        "contact",
        "--set",
        "contact.model=profiles",
        "--set",
        "contact.wheel_profile=\"/nonexistent/w.prw\"",
    ]);
    assert!(
        e.contains("contact.wheel_profile") && e.contains("/nonexistent/w.prw"),
        "{e}"
    );
    let dir = temp_dir("profiles-contact");
    let f = dir.join("rail.txt");
    std::fs::write(&f, "y z\n0 0\n1 -1\n2 x\n").unwrap();
    let set = format!("contact.rail_profile=\"{}\"", f.display());
    let e = usage_error(&["contact", "--set", "contact.model=profiles", "--set", &set]);
    assert!(
        e.contains("contact.rail_profile") && e.contains("rail.txt:4: expected two numbers"),
        "{e}"
    );
}

#[test]
fn stability_and_curving_run_on_profiles() {
    // Stability: the harmonic linearisation at 3 mm is used and reported.
    let o = raildyn(&[
        "stability",
        "--set",
        "contact.model=profiles",
        "--set",
        "track.rail_inclination_rad=\"1:40\"",
        "--model",
        "bogie",
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["linearisation"]["amplitude_m"].as_f64(), Some(0.003));
    let g = v["linearisation"]["equivalent_conicity"].as_f64().unwrap();
    // 0.178567, checked against EN 15302 Annex C on the table's Δr (0.178555) in
    // tests/stability.rs of the library.
    assert!((g - 0.1786).abs() < 1e-3, "{g}");
    assert!(v["critical_speed_m_s"].as_f64().unwrap() > 10.0);
    // Curving where a wheelset would need two-point contact: the rigid contact says so in one
    // line naming the jump.
    let o = raildyn(&[
        "curve",
        "--set",
        "contact.model=profiles",
        "--set",
        "contact.normal=rigid",
        "--set",
        "track.rail_inclination_rad=\"1:40\"",
        "--set",
        "track.curve_radius_m=2000",
    ]);
    // No equilibrium of the rigid contact: a failure of the run (exit 1).
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(
        e.contains("jump at y = -0.226 mm") && e.contains("two-point contact"),
        "{e}"
    );
    assert_eq!(e.lines().count(), 1, "{e}");
    // And where the equilibrium lies between jumps, a result.
    let o = raildyn(&[
        "curve",
        "--set",
        "contact.model=profiles",
        "--set",
        "track.rail_inclination_rad=\"1:inf\"",
        "--set",
        "track.curve_radius_m=2000",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    // An amplitude outside the table is refused naming the key.
    let o = raildyn(&[
        "stability",
        "--set",
        "contact.model=profiles",
        "--set",
        "contact.linearisation_amplitude_m=0.012",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("contact.linearisation_amplitude_m"));
}

#[test]
fn profile_contact_with_yaw_says_it_is_first_order() {
    // The profile search has no yaw: the CSV (computed per shift) refuses it, the table says
    // what the yaw does in it.
    let base = [
        "contact",
        "--set",
        "contact.model=profiles",
        "--yaw-rad",
        "0.005",
    ];
    let o = raildyn(&[&base[..], &["--format", "csv"]].concat());
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("no yaw"), "{}", stderr(&o));
    let o = raildyn(&[&base[..], &["--y-max-mm", "1"]].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("yaw to first order only"));
}

#[test]
fn shipped_profiles_are_usable_by_name() {
    // The Manchester benchmark pair that ships in crates/raildyn/data, by name.
    let o = raildyn(&["profile", "show", "mbench-s1002", "--every", "100"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).lines().count() > 3);
    let o = raildyn(&[
        "--set",
        "contact.model=profiles",
        "--set",
        "contact.wheel_profile=mbench-s1002",
        "--set",
        "contact.rail_profile=mbench-uic60",
        "contact",
        "--y-max-mm",
        "2",
        "--y-step-mm",
        "1",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("wheel mbench-s1002 on rail mbench-uic60"));
}

#[test]
fn one_pose_under_load_reports_each_wheel_s_patches() {
    // The benchmark's form: one pose, 10 kN on each wheel. JSON: wheels[].side, patches[],
    // total_force_on_rail_n {x, y, z}; each wheel carries its load (force on the rail downward).
    let base = [
        "--set",
        "contact.model=profiles",
        "--set",
        "creep.law=fastsim",
        "contact",
        "--at-y-mm",
        "-6.5",
        "--yaw-rad",
        "-0.0156",
        "--roll-rad",
        "-4.376e-3",
        "--wheel-load-n",
        "10000",
        "--speed-m-s",
        "2",
    ];
    let o = raildyn(&[&base[..], &["--format", "json"]].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["roll_rad"].as_f64(), Some(-4.376e-3));
    for (i, side) in ["left", "right"].iter().enumerate() {
        let w = &v["wheels"][i];
        assert_eq!(w["side"], *side);
        let patches = w["patches"].as_array().unwrap();
        assert!(!patches.is_empty());
        for key in [
            "wheel_position_m",
            "rail_position_m",
            "contact",
            "interpenetration_m",
            "semi_axes_m",
            "normal_force_n",
            "creepage",
            "creep_forces",
        ] {
            assert!(!patches[0][key].is_null(), "{key}");
        }
        let t = &w["total_force_on_rail_n"];
        assert!((t["z"].as_f64().unwrap() + 1e4).abs() < 1e-3, "{t}");
        assert!(t["x"].is_f64() && t["y"].is_f64());
    }
    // The right wheel is on its flange (the benchmark's 6.5 mm, docs/VALIDATION.md).
    let delta = v["wheels"][1]["patches"][0]["contact"]["contact_angle_rad"]
        .as_f64()
        .unwrap();
    assert!(delta > 1.0, "{delta}");
    // The table names the pose and both wheels; a negative value in exponent form is a value.
    let o = raildyn(&base);
    assert!(o.status.success(), "{}", stderr(&o));
    let t = stdout(&o);
    assert!(
        t.contains("roll -4.3760 mrad (given)") && t.contains("right wheel: 1 patch"),
        "{t}"
    );
    // Without the elastic contact the mode says what it needs.
    let e = usage_error(&["contact", "--at-y-mm", "1"]);
    assert!(e.contains("--at-y-mm needs the elastic contact"), "{e}");
    let e = usage_error(&[
        "--set",
        "contact.model=profiles",
        "contact",
        "--at-y-mm",
        "1",
        "--wheel-load-n",
        "-5",
    ]);
    assert!(e.contains("--wheel-load-n -5"), "{e}");
    // The pose options need the pose.
    let o = raildyn(&["contact", "--roll-rad", "0.001"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn curving_on_profiles_lists_the_patches() {
    let o = raildyn(&[
        "--set",
        "contact.model=profiles",
        "--set",
        "creep.law=polach",
        "curve",
        "--radius-m",
        "150",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let t = stdout(&o);
    assert!(
        t.contains("contact patches (elastic contact") && t.contains("Prud'homme"),
        "{t}"
    );
    // The leading outer wheel's Nadal limit (flange contact) is printed.
    let limits = t
        .lines()
        .find(|l| l.trim_start().starts_with("leading ") && l.contains("65571"));
    assert!(limits.is_some_and(|l| !l.trim_end().ends_with('—')), "{t}");
}

/// docs/model.md §5.7: on real profiles the pure-rolling offset y0 is the root of the rigid
/// contact's Δr(y) = 2·r0·e0/Rc, not eq. (10)'s r0·e0/(γe·Rc) with the centre's γe. S1002/60E1
/// at 1:20 has γe = 0.009 at the centre, which put y0 at −372 mm and y* at −366 mm on a 100 m
/// curve (raildyn before 2026-12-17); y0 now lies at the contact-point jump at 6.379 mm
/// (`raildyn contact` lists it), and y* within a millimetre of it (where Δr stays short of the
/// curve's there is none: the unit tests of `analysis::curving`).
#[test]
fn the_pure_rolling_offset_on_profiles_lies_on_the_profiles() {
    let json = |radius: &str| {
        let o = raildyn(&[
            "curve",
            "--set",
            "contact.model=profiles",
            "--set",
            "track.rail_inclination_rad=\"1:20\"",
            "--set",
            "creep.law=linear",
            "--radius-m",
            radius,
            "--format",
            "json",
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        serde_json::from_str::<serde_json::Value>(&stdout(&o)).unwrap()
    };
    let v = json("100");
    let y0 = v["pure_rolling_offset_m"].as_f64().unwrap();
    assert!((y0 + 6.379e-3).abs() < 1e-6, "{y0}");
    assert!((v["pure_rolling_delta_r_m"].as_f64().unwrap() + 6.75e-3).abs() < 1e-12);
    for w in v["wheelsets"].as_array().unwrap() {
        let rel = w["lateral_rel_pure_rolling_outward_m"].as_f64().unwrap();
        assert!(rel.abs() < 1e-3, "{rel}");
    }
}

/// Issue 40, item 8: one JSON shape for a patch. `raildyn curve` nested a patch's angle under
/// `contact` and its creepages as an object, `contact --at-y-mm` put the angle at the top and the
/// creepages in an array; both now write the same keys (the loaded contact adds the patch's
/// force on the rail), with the same nested shapes.
#[test]
fn issue_40_a_patch_has_one_shape_in_curve_and_contact() {
    let profiles = [
        "--set",
        "contact.model=profiles",
        "--set",
        "creep.law=fastsim",
    ];
    let o = raildyn(
        &[
            &profiles[..],
            &["curve", "--radius-m", "300", "--format", "json"],
        ]
        .concat(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let curve: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let o = raildyn(
        &[
            &profiles[..],
            &[
                "contact",
                "--at-y-mm",
                "-6.5",
                "--yaw-rad",
                "-0.0156",
                "--format",
                "json",
            ],
        ]
        .concat(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let loaded: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let keys = |p: &serde_json::Value| -> Vec<String> {
        let mut k: Vec<String> = p.as_object().unwrap().keys().cloned().collect();
        k.sort();
        k
    };
    let a = &curve["wheelsets"][0]["wheels"][0]["patches"][0];
    let b = &loaded["wheels"][0]["patches"][0];
    let mut want = keys(a);
    want.push("force_on_rail_n".into());
    want.sort();
    assert_eq!(keys(b), want, "{a}\n{b}");
    for nested in ["contact", "creepage", "creep_forces"] {
        assert_eq!(keys(&a[nested]), keys(&b[nested]), "{nested}");
    }
}
