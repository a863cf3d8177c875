//! Contact, creep, configuration, help: outputs and errors of the simple commands.

use super::*;

#[test]
fn contact_json_has_the_documented_shape() {
    let o = raildyn(&[
        "contact",
        "--format",
        "json",
        "--y-max-mm",
        "2",
        "--y-step-mm",
        "0.5",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let k = &v["constants"];
    // Paper defaults: γe = 0.2 at δ'0 = δ0 + β = 0.025 + 0.
    assert!((k["equivalent_conicity"].as_f64().unwrap() - 0.2).abs() < 1e-12);
    assert_eq!(k["effective_contact_angle_rad"].as_f64(), Some(0.025));
    assert!(k["roll_coefficient"].as_f64().unwrap() > 0.0);
    assert!(k["wheel_transverse_radius_m"].as_f64().unwrap() > 0.3);
    assert_eq!(k["tread_shape"], "concave");
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 9); // −2 … 2 mm at 0.5 mm
    let centre = &rows[4];
    assert_eq!(centre["y_m"].as_f64(), Some(0.0));
    for key in ["roll_rad", "centre_height_m", "delta_r_m"] {
        assert!(centre[key].is_number(), "{key}");
    }
    for side in ["left", "right"] {
        for key in [
            "rolling_radius_m",
            "contact_angle_rad",
            "lateral_position_m",
        ] {
            assert!(centre[side][key].is_number(), "{side}.{key}");
        }
    }
    // Mirror symmetry of the printed table.
    let (first, last) = (&rows[0], &rows[8]);
    assert_eq!(
        first["left"]["rolling_radius_m"],
        last["right"]["rolling_radius_m"]
    );
}

#[test]
fn contact_csv_and_table() {
    let o = raildyn(&[
        "contact",
        "--format",
        "csv",
        "--set",
        "contact.model=two-arc-exact",
    ]);
    assert!(o.status.success());
    let text = stdout(&o);
    let mut lines = text.lines();
    assert!(
        lines
            .next()
            .unwrap()
            .starts_with("y_m,roll_rad,centre_height_m,delta_r_m,left_rolling_radius_m")
    );
    assert_eq!(lines.count(), 41); // ±10 mm at 0.5 mm
    let o = raildyn(&["contact", "--y-step-mm", "5"]);
    let text = stdout(&o);
    assert!(text.contains("γe = 0.20000"), "{text}");
    assert!(text.contains("y[mm]"));
    assert_eq!(
        text.lines()
            .filter(|l| l.trim_start().starts_with(['-', '0', '5', '1']))
            .count(),
        5
    );
}

#[test]
fn contact_out_file_is_written_whole() {
    let dir = temp_dir("out");
    let path = dir.join("c.json");
    let o = raildyn(&[
        "contact",
        "--format",
        "json",
        "--out",
        path.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).is_empty());
    let text = std::fs::read_to_string(&path).unwrap();
    serde_json::from_str::<serde_json::Value>(&text).unwrap();
    let entries: Vec<_> = std::fs::read_dir(&dir).unwrap().collect();
    assert_eq!(entries.len(), 1, "no temporary file left behind");
    // A write that fails is a failure of the run (exit 1, issue 39 item 9), not a usage error.
    let o = raildyn(&[
        "contact",
        "--out",
        dir.join("missing/x.json").to_str().unwrap(),
    ]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("cannot write") && err.lines().count() == 1,
        "{err}"
    );
}

#[test]
fn bad_arguments_exit_2_with_one_line() {
    assert_eq!(
        usage_error(&["contact", "--y-step-mm", "0"]),
        "error: --y-step-mm 0: must be a positive number of mm"
    );
    assert_eq!(
        usage_error(&["contact", "--yaw-rad", "NaN"]),
        "error: --yaw-rad NaN: must be a finite angle below 0.5 rad"
    );
    let e = usage_error(&["contact", "--y-max-mm", "400"]);
    assert!(
        e.starts_with("error: --y-max-mm 400: no valid contact at y = "),
        "{e}"
    );
    assert_eq!(
        usage_error(&["--set", "wheelset.mass_kg=-3", "contact"]),
        "error: --set wheelset.mass_kg=-3: wheelset.mass_kg = -3: must be positive"
    );
    // clap's own errors are two or more lines; only check the status.
    assert_eq!(
        raildyn(&["contact", "--format", "xml"]).status.code(),
        Some(2)
    );
    assert_eq!(raildyn(&["frobnicate"]).status.code(), Some(2));
}

#[test]
fn config_files_report_file_and_line() {
    let dir = temp_dir("cfg");
    let bad = dir.join("bad.toml");
    std::fs::write(
        &bad,
        "# a model\n[wheelset]\nmass_kg = 1500\nmassa_kg = 3\n",
    )
    .unwrap();
    let e = usage_error(&["config", "check", bad.to_str().unwrap()]);
    assert!(
        e.starts_with(&format!(
            "error: {}:4: unknown key wheelset.massa_kg",
            bad.display()
        )),
        "{e}"
    );
    let e = usage_error(&["--config", bad.to_str().unwrap(), "contact"]);
    assert!(e.contains(":4: unknown key"), "{e}");
    let e = usage_error(&["config", "check", dir.join("none.toml").to_str().unwrap()]);
    assert!(e.contains("none.toml: cannot read"), "{e}");
}

#[test]
fn config_show_round_trips_through_check() {
    let o = raildyn(&["config", "show", "--set", "track.rail_inclination_rad=1:40"]);
    assert!(o.status.success());
    let shown = stdout(&o);
    assert!(shown.contains("rail_inclination_rad = 0.024994"), "{shown}");
    let dir = temp_dir("show");
    let path = dir.join("shown.toml");
    std::fs::write(&path, &shown).unwrap();
    let o = raildyn(&["config", "check", path.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).ends_with(": ok\n"));
    let again = raildyn(&["--config", path.to_str().unwrap(), "config", "show"]);
    assert_eq!(stdout(&again), shown);
    // The creep law unset: the contact model's default, shown as a comment (issue 40 item 9).
    assert!(
        shown.contains(
            "[creep]\n# law = \"linear\": unset, the default on contact.model = \"two-arc-linear\""
        ),
        "{shown}"
    );
    let o = raildyn(&["config", "show", "--set", "contact.model=profiles"]);
    assert!(
        stdout(&o).contains("# law = \"polach\": unset"),
        "{}",
        stdout(&o)
    );
    let o = raildyn(&["config", "show", "--set", "creep.law=linear"]);
    assert!(
        stdout(&o).contains("[creep]\nlaw = \"linear\"\n"),
        "{}",
        stdout(&o)
    );
}

#[test]
fn help_explains_units() {
    let o = raildyn(&["contact", "--help"]);
    let h = stdout(&o);
    assert!(o.status.success());
    for s in [
        "--y-max-mm",
        "mm",
        "--yaw-rad",
        "rad",
        "--format",
        "--set",
        "--config",
    ] {
        assert!(h.contains(s), "help lacks {s}: {h}");
    }
}

/// The help keeps up with the code: every subcommand and what it covers in the top-level help,
/// every stability model in `stability --help` and `sweep --help`, every sweep analysis, the
/// report's PNGs.
#[test]
fn help_names_every_command_model_and_analysis() {
    let help = |args: &[&str]| {
        let o = raildyn(args);
        assert!(o.status.success(), "{args:?}");
        stdout(&o)
    };
    let top = help(&["--help"]);
    for s in [
        "report",
        "contact",
        "creep",
        "curve",
        "stability",
        "sweep",
        "conicity",
        "profile",
        "config",
        "curving",
        "critical speed",
        "17-DOF",
    ] {
        assert!(top.contains(s), "raildyn --help lacks {s}: {top}");
    }
    for cmd in ["stability", "sweep"] {
        let h = help(&[cmd, "--help"]);
        for m in ["free-wheelset", "restrained-wheelset", "bogie", "vehicle"] {
            assert!(h.contains(m), "{cmd} --help lacks {m}: {h}");
        }
    }
    let h = help(&["sweep", "--help"]);
    for a in ["curve", "stability", "contact", "conicity"] {
        assert!(h.contains(a), "sweep --help lacks {a}: {h}");
    }
    assert!(help(&["report", "--help"]).contains("PNG"));
}

#[test]
fn creep_json_has_the_documented_shape() {
    // CONTACT's reference ellipse: A = 0.8464, B = 2.406 1/m, N = 82 kN, G = 82 GPa, ν = 0.28
    // → a = 8.000 mm, b = 4.000 mm (contact-mechanics.md).
    let o = raildyn(&[
        "creep",
        "--a-per-m",
        "0.8464",
        "--b-per-m",
        "2.406",
        "--normal-load-n",
        "82000",
        "--set",
        "creep.youngs_modulus_pa=209.92e9",
        "--creepage",
        "1e-3,0,0",
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert!((v["ellipse"]["a_m"].as_f64().unwrap() - 8.0e-3).abs() < 5e-6);
    assert!((v["ellipse"]["b_m"].as_f64().unwrap() - 4.0e-3).abs() < 5e-6);
    for k in [
        "c11", "c22", "c23", "c33", "f11_n", "f22_n", "f23_n_m", "f33_n_m2",
    ] {
        assert!(v["coefficients"][k].is_number(), "{k}");
    }
    // Linear law (the default): Fx = −f11·ξ.
    let f11 = v["coefficients"]["f11_n"].as_f64().unwrap();
    assert!((v["forces"]["fx_n"].as_f64().unwrap() + f11 * 1e-3).abs() < 1e-6 * f11);
    assert!(v["forces"]["fy_n"].is_number() && v["forces"]["mz_n_m"].is_number());
}

#[test]
fn creep_curve_as_csv_and_laws() {
    let o = raildyn(&[
        "creep",
        "--law",
        "fastsim",
        "--grid",
        "20x20",
        "--bound",
        "elliptic",
        "--sweep",
        "eta=0:0.01:11",
        "--format",
        "csv",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert_eq!(
        text.lines().next().unwrap(),
        "xi,eta,phi_per_m,fx_n,fy_n,mz_n_m,tangential_over_mu_n"
    );
    assert_eq!(text.lines().count(), 12);
    let last: f64 = text
        .lines()
        .last()
        .unwrap()
        .rsplit(',')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!(last > 0.9 && last <= 1.0 + 1e-9, "{last}");
    for law in ["linear", "shen-hedrick-elkins", "polach"] {
        let o = raildyn(&["creep", "--law", law, "--creepage", "0.001,-0.002,0.5"]);
        assert!(o.status.success(), "{law}: {}", stderr(&o));
        assert!(stdout(&o).contains(&format!("law {law}")));
    }
}

#[test]
fn creep_bad_arguments() {
    assert_eq!(
        usage_error(&["creep", "--creepage", "1,2"]),
        "error: --creepage 1,2: expected three numbers ξ,η,φ"
    );
    assert_eq!(
        usage_error(&["creep", "--sweep", "zeta=0:1:5"]),
        "error: --sweep zeta=0:1:5: the component must be xi, eta or phi"
    );
    assert_eq!(
        usage_error(&["creep", "--a-per-m", "1.0"]),
        "error: give both --a-per-m and --b-per-m, or neither"
    );
    assert_eq!(
        usage_error(&["creep", "--a-per-m", "-1", "--b-per-m", "1"]),
        "error: A = -1: the relative curvature must be positive (convex): no Hertz contact otherwise"
    );
    assert_eq!(
        usage_error(&["creep", "--law", "fastsim", "--grid", "0x20"]),
        "error: --grid: 0 cells: must lie in 1 … 10 000"
    );
    assert_eq!(
        usage_error(&["creep", "--set", "wheelset.load_kg=0"]),
        "error: wheelset.load_kg is 0: give --normal-load-n"
    );
    assert_eq!(
        usage_error(&["--set", "creep.polach_ks=1.5", "creep"]),
        "error: --set creep.polach_ks=1.5: creep.polach_ks = 1.5: must lie in (0, kA]: with kS > kA the force can exceed μN"
    );
}
