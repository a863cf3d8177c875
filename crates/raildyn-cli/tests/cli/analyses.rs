//! Curving and stability: JSON shapes, options and errors.

use super::*;

#[test]
fn curve_json_has_the_documented_shape() {
    let o = raildyn(&["curve", "--radius-m", "500", "--format", "json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["converged"], true);
    assert!(v["iterations"].as_u64().unwrap() > 0);
    assert!(v["residual"].as_f64().unwrap() < 1e-10);
    // y0 = e0·r0/(γe·Rc) = 0.75·0.45/(0.2·500) = 3.375 mm, outward (−y in a left-hand curve).
    assert!((v["pure_rolling_offset_m"].as_f64().unwrap() + 3.375e-3).abs() < 1e-9);
    let ws = v["wheelsets"].as_array().unwrap();
    assert_eq!(ws.len(), 2);
    for w in ws {
        for k in [
            "lateral_m",
            "lateral_rel_pure_rolling_m",
            "yaw_rad",
            "angle_of_attack_rad",
        ] {
            assert!(w[k].is_number(), "{k}");
        }
        assert!(w["flange_contact"].is_boolean());
        assert_eq!(w["wheels"].as_array().unwrap().len(), 2);
        let wheel = &w["wheels"][0];
        for k in ["normal_force_n", "y_over_q", "t_gamma_n"] {
            assert!(wheel[k].is_number(), "{k}");
        }
    }
    assert!(v["bogie"]["yaw_rad"].is_number() && v["bogie"]["lateral_m"].is_number());
    // Leading first: the leading wheelset is further outward than the trailing one.
    assert!(ws[0]["lateral_m"].as_f64() < ws[1]["lateral_m"].as_f64());
}

#[test]
fn curve_balanced_and_errors() {
    let o = raildyn(&["curve", "--balanced", "--format", "json"]);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert!(v["uncompensated_acceleration_m_s2"].as_f64().unwrap().abs() < 1e-12);
    // The option checked by its key's rule (issue 39 item 9).
    assert_eq!(
        usage_error(&["curve", "--radius-m", "0"]),
        "error: --radius-m 0: track.curve_radius_m = 0: must be non-zero (positive for a \
         left-hand curve, negative for a right-hand one)"
    );
    // No equilibrium is a failure of the run (exit 1), not of its input.
    let o = raildyn(&["curve", "--radius-m", "300", "--speed-m-s", "200"]);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(
        e.starts_with("error: no equilibrium on the tread: with a_q = 133.333 m/s²"),
        "{e}"
    );
    let o = raildyn(&["curve", "--format", "csv"]);
    assert!(o.status.success());
    assert_eq!(stdout(&o).lines().count(), 5);
}

#[test]
fn stability_json_has_the_documented_shape() {
    let o = raildyn(&["stability", "--model", "free-wheelset", "--format", "json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["model"], "free-wheelset");
    // The paper's defaults (W = 17 000 kg, γe = 0.2, β = 0): 18.90 m/s (docs/VALIDATION.md).
    assert!((v["critical_speed_m_s"].as_f64().unwrap() - 18.895).abs() < 0.01);
    assert!(v["hunting_frequency_hz"].as_f64().unwrap() > 0.0);
    assert_eq!(v["stable_throughout"], false);
    let ev = v["eigenvalues"].as_array().unwrap();
    assert_eq!(ev.len(), 4);
    assert_eq!(ev[0].as_array().unwrap().len(), 2);
    let o = raildyn(&[
        "stability",
        "--model",
        "bogie",
        "--format",
        "json",
        "--speed-m-s",
        "30",
    ]);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["eigenvalues"].as_array().unwrap().len(), 12);
    assert!(
        v["modes"][0]["shape"]
            .as_array()
            .unwrap()
            .iter()
            .any(|c| c["dof"] == "bogie yaw")
    );
    // A wheelset without load, Hertz coefficients: no contact ellipse → a clear error naming
    // the key.
    let e = usage_error(&["--set", "wheelset.load_kg=0", "stability"]);
    assert!(
        e.contains("wheelset.load_kg = 0: an unloaded wheelset has no Hertz contact"),
        "{e}"
    );
}

#[test]
fn stability_root_locus_and_errors() {
    let o = raildyn(&[
        "stability",
        "--root-locus",
        "5",
        "--speed-min-m-s",
        "1",
        "--speed-max-m-s",
        "100",
    ]);
    assert!(o.status.success());
    assert_eq!(stdout(&o).lines().count(), 1 + 5 * 4);
    assert_eq!(
        usage_error(&["stability", "--speed-min-m-s", "0"]),
        "error: --speed-min-m-s 0: operation.speed_m_s = 0: must be positive"
    );
    assert_eq!(
        usage_error(&[
            "stability",
            "--speed-min-m-s",
            "50",
            "--speed-max-m-s",
            "10"
        ]),
        "error: speed_max_m_s = 10: must be finite and above speed_min_m_s"
    );
    let o = raildyn(&["stability", "--model", "vehicle", "--format", "json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["eigenvalues"].as_array().unwrap().len(), 34);
}

#[test]
fn csv_carries_the_json_data_in_shortest_numbers() {
    // Issue 15 item 5: the stability CSV has the critical speed and the hunting frequency, the
    // curve CSV the bogie, the car body and the convergence; numbers read back exactly, and no
    // negative zero.
    let csv_rows = |args: &[&str]| -> Vec<std::collections::HashMap<String, String>> {
        let o = raildyn(&[args, &["--format", "csv"]].concat());
        let text = stdout(&o);
        let mut lines = text.lines();
        let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
        lines
            .map(|l| {
                header
                    .iter()
                    .cloned()
                    .zip(l.split(',').map(String::from))
                    .collect()
            })
            .collect()
    };
    let json = |args: &[&str]| -> serde_json::Value {
        serde_json::from_str(&stdout(&raildyn(&[args, &["--format", "json"]].concat()))).unwrap()
    };
    let (s, j) = (csv_rows(&["stability"]), json(&["stability"]));
    // serde_json's reader may land one ulp off the printed digits (no float_roundtrip).
    let same = |a: f64, b: f64| (a - b).abs() <= 4e-16 * a.abs().max(b.abs());
    for key in ["critical_speed_m_s", "hunting_frequency_hz"] {
        let v: f64 = s[0][key].parse().unwrap();
        assert!(same(v, j[key].as_f64().unwrap()), "{key}");
    }
    assert_eq!(s[0]["instability"], "hunting");
    let (c, j) = (csv_rows(&["curve"]), json(&["curve"]));
    assert_eq!(c.len(), 4);
    for (key, want) in [
        ("bogie_lateral_m", &j["bogie"]["lateral_m"]),
        ("bogie_yaw_rad", &j["bogie"]["yaw_rad"]),
        (
            "car_body_lateral_rel_bogie_m",
            &j["car_body_lateral_rel_bogie_m"],
        ),
        ("residual", &j["residual"]),
    ] {
        let v: f64 = c[0][key].parse().unwrap();
        assert!(same(v, want.as_f64().unwrap()), "{key}: {v} {want}");
    }
    assert_eq!(c[0]["iterations"], j["iterations"].to_string());
    for row in s.iter().chain(&c) {
        for v in row.values() {
            assert!(v != "-0" && !v.starts_with("-0e"), "{v}");
        }
    }
}

#[test]
fn simulate_prints_a_summary_a_series_and_refuses_bad_runs() {
    // Issue 13's first floor. Above its linear critical speed (18.89 m/s) the paper's free
    // wheelset's motion grows; at 50 m/s it runs into a limit cycle on the flange (7 mm
    // clearance): raildyn's own output.
    let o = raildyn(&["simulate", "--speed-m-s", "25", "--duration-s", "4"]);
    let out = stdout(&o);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        out.contains("the motion grows") && out.contains("Dormand–Prince"),
        "{out}"
    );
    let o = raildyn(&[
        "simulate",
        "--speed-m-s",
        "50",
        "--duration-s",
        "20",
        "--initial-lateral-mm",
        "0.1",
        "--format",
        "json",
    ]);
    let j: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(j["summary"]["motion"], "steady", "{}", j["summary"]);
    let max = j["summary"]["max_abs_lateral_m"].as_f64().unwrap();
    assert!(max > 0.007 && max < 0.0075, "the flange holds it: {max}");
    assert!(j["statistics"]["steps"].as_u64().unwrap() > 100);
    let o = raildyn(&[
        "simulate",
        "--duration-s",
        "0.1",
        "--output-step-s",
        "0.01",
        "--format",
        "csv",
    ]);
    let csv = stdout(&o);
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "time_s,distance_m,speed_m_s,wheelset1.lateral_m,wheelset1.yaw_rad,wheelset1.lateral_velocity_m_s,wheelset1.yaw_rate_rad_s,\
wheelset1.left_y_over_q,wheelset1.right_y_over_q,wheelset1.left_delta_q_over_q,wheelset1.right_delta_q_over_q,wheelset1.sum_y_n,\
wheelset1.left_lateral_force_n,wheelset1.left_vertical_force_n,wheelset1.left_t_gamma_n,wheelset1.left_contact_angle_rad,\
wheelset1.right_lateral_force_n,wheelset1.right_vertical_force_n,wheelset1.right_t_gamma_n,wheelset1.right_contact_angle_rad,\
wheelset1.left_patch1_normal_n,wheelset1.left_patch1_contact_angle_rad,wheelset1.left_patch2_normal_n,wheelset1.left_patch2_contact_angle_rad,\
wheelset1.left_patch3_normal_n,wheelset1.left_patch3_contact_angle_rad,wheelset1.right_patch1_normal_n,wheelset1.right_patch1_contact_angle_rad,\
wheelset1.right_patch2_normal_n,wheelset1.right_patch2_contact_angle_rad,wheelset1.right_patch3_normal_n,wheelset1.right_patch3_contact_angle_rad"
    );
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 11);
    let cells: Vec<f64> = rows[0].split(',').map(|c| c.parse().unwrap()).collect();
    // At rest 1 mm to the left the rails push the wheelset back: its force on the track ΣY is
    // positive, of the order of the gravitational stiffness (6.2e5 N/m in the linear model)
    // times 1 mm (raildyn's own output: 584 N).
    let sum_y = cells[11];
    assert!(sum_y > 400.0 && sum_y < 800.0, "{sum_y}");
    // The wheels' forces are the quotients' terms: Y/Q = −σ·Y/Q (σ = +1 left, −1 right; Y
    // toward the field side), ΣY = −(Y_left + Y_right). At rest 1 mm off centre each wheel
    // creeps longitudinally by its radius change, ξ = γe·y/r0 (Klingel's kinematics), so
    // Tγ = f11·ξ² = 3.70 N with the centred f11 = 1.874e7 N (raildyn creep's own output).
    let (yl, ql, tl, yr, qr, tr) = (
        cells[12], cells[13], cells[14], cells[16], cells[17], cells[18],
    );
    // On the tread of the paper's two arcs 1 mm off centre: contact angles about δ'0 = 0.025 rad
    // (rail inclination 0, the paper's default) ± 0.023 (raildyn's own output: 0.0483 and
    // 0.0017 rad), far from the flange's 70°.
    let (al, ar) = (cells[15], cells[19]);
    assert!(al > 0.0 && al < 0.1 && ar > 0.0 && ar < 0.1, "{al} {ar}");
    assert!((cells[7] + yl / ql).abs() < 1e-12 && (cells[8] - yr / qr).abs() < 1e-12);
    assert!((sum_y + yl + yr).abs() < 1e-9 * ql);
    let expected = 1.8739394e7 * (0.2 * 1e-3 / 0.45_f64).powi(2);
    for t in [tl, tr] {
        assert!((t - expected).abs() < 0.03 * expected, "{t} vs {expected}");
    }
    for bad in [
        vec!["simulate", "--speed-m-s", "-3"],
        vec!["simulate", "--duration-s", "0"],
        vec!["simulate", "--initial-lateral-mm", "100"],
        vec!["simulate", "--rtol", "2"],
    ] {
        let err = usage_error(&bad);
        assert!(err.contains("--"), "{err}");
    }
}

#[test]
fn simulate_takes_the_initial_displacement_in_metres_as_the_issue_names_it() {
    // `--initial-lateral-m` (issue 13's name) is `--initial-lateral-mm` in metres: the same
    // run to the byte; both at once is a usage error, and an out-of-range value names the
    // option the user gave.
    let run = |y: &[&str]| {
        let o = raildyn(&[&["simulate", "--duration-s", "0.5", "--format", "csv"], y].concat());
        assert!(o.status.success(), "{}", stderr(&o));
        stdout(&o)
    };
    assert_eq!(
        run(&["--initial-lateral-m", "0.002"]),
        run(&["--initial-lateral-mm", "2"])
    );
    let err = usage_error(&[
        "simulate",
        "--initial-lateral-m",
        "0.001",
        "--initial-lateral-mm",
        "1",
    ]);
    assert!(err.contains("cannot be used with"), "{err}");
    let err = usage_error(&["simulate", "--initial-lateral-m", "0.2"]);
    assert!(err.contains("--initial-lateral-m = 0.2"), "{err}");
}

#[test]
fn simulate_runs_the_bogie_and_the_vehicle_with_named_columns() {
    let o = raildyn(&[
        "simulate",
        "--model",
        "vehicle",
        "--duration-s",
        "0.02",
        "--output-step-s",
        "0.01",
        "--format",
        "csv",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = stdout(&o);
    let header = csv.lines().next().unwrap();
    for col in [
        "car_body.roll_rad",
        "bogie2.yaw_rad",
        "wheelset4.lateral_m",
        "wheelset1.yaw_rate_rad_s",
    ] {
        assert!(header.split(',').any(|c| c == col), "{col} in {header}");
    }
    // 17 positions and velocities, then 13 wheel-force and 12 patch columns per wheelset.
    assert_eq!(header.split(',').count(), 3 + 34 + 4 * 25);
    assert!(
        header.ends_with("wheelset4.right_patch3_contact_angle_rad"),
        "{header}"
    );
    assert_eq!(csv.lines().count(), 1 + 3);
    // The bogie above its linear critical speed (50.5 m/s) runs into a limit cycle on the
    // flange (raildyn's own output).
    let o = raildyn(&[
        "simulate",
        "--model",
        "bogie",
        "--speed-m-s",
        "60",
        "--duration-s",
        "5",
        "--format",
        "json",
    ]);
    let j: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(j["summary"]["motion"], "steady", "{}", j["summary"]);
    assert!(j["summary"]["max_abs_lateral_m"].as_f64().unwrap() > 0.007);
}

#[test]
fn critical_speed_by_disturbance_and_a_simulated_ramp() {
    let o = raildyn(&[
        "critical-speed",
        "--method",
        "disturbance",
        "--initial-lateral-mm",
        "0.1",
        "--speed-to-m-s",
        "45",
        "--speed-from-m-s",
        "55",
        "--tolerance-m-s",
        "1",
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let linear = v["linear_critical_speed_m_s"].as_f64().unwrap();
    let nonlinear = v["nonlinear_critical_speed_m_s"].as_f64().unwrap();
    // The linear bogie's Vc (raildyn stability --model bogie) within the 1 m/s bracket.
    assert!((nonlinear - linear).abs() < 1.0, "{nonlinear} vs {linear}");
    let err = usage_error(&[
        "critical-speed",
        "--speed-from-m-s",
        "40",
        "--speed-to-m-s",
        "50",
    ]);
    assert!(err.contains("--speed-to-m-s = 50: must lie below"), "{err}");
    // A ramp in `raildyn simulate`: speed_m_s and distance_m follow V0 + (V1 − V0)·t/T.
    let o = raildyn(&[
        "simulate",
        "--speed-from-m-s",
        "30",
        "--speed-to-m-s",
        "20",
        "--duration-s",
        "1",
        "--output-step-s",
        "0.5",
        "--format",
        "csv",
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').take(3).map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 3);
    assert_eq!(rows[1], vec![0.5, 30.0 * 0.5 - 10.0 * 0.25 / 2.0, 25.0]);
    assert_eq!(rows[2], vec![1.0, 25.0, 20.0]);
}

#[test]
fn simulate_on_an_alignment_file_and_its_refusals() {
    let dir = temp_dir("align");
    let good = dir.join("align.csv");
    std::fs::write(&good, "s_m,lateral_m\n-10,0\n0,0\n5,0.001\n10,0\n100,0\n").unwrap();
    let o = raildyn(&[
        "simulate",
        "--model",
        "bogie",
        "--duration-s",
        "1",
        "--initial-lateral-mm",
        "0",
        "--irregularities",
        good.to_str().unwrap(),
        "--format",
        "json",
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    // Started centred at rest, the bogie moves only because the track does.
    let peak = v["summary"]["max_abs_lateral_m"].as_f64().unwrap();
    assert!(peak > 1e-4 && peak < 3e-3, "{peak}");
    let bad = dir.join("bad.csv");
    std::fs::write(&bad, "s_m,lateral_m,vertical_m\n0,0,0\n1,0,0.07\n").unwrap();
    let err = usage_error(&["simulate", "--irregularities", bad.to_str().unwrap()]);
    assert!(
        err.contains("bad.csv: line 3: vertical_m = 0.07 lies outside ±50 mm"),
        "{err}"
    );
    // A gauge irregularity needs the elastic contact: the default two arcs refuse it.
    let gauge = dir.join("gauge.csv");
    std::fs::write(&gauge, "s_m,lateral_m,gauge_m\n0,0,0\n1,0,0.003\n").unwrap();
    let err = usage_error(&["simulate", "--irregularities", gauge.to_str().unwrap()]);
    assert!(
        err.contains("gauge_m") && err.contains("elastic contact"),
        "{err}"
    );
}

#[test]
fn simulate_runs_a_curve_entry_onto_the_steady_curving_offsets() {
    // The bogie through 20 m of tangent and a 60 m clothoid into the default 2 000 m curve, 400
    // m at 20 m/s: it ends where `raildyn curve` puts it (tests/curve_entry.rs compares the
    // two in the library; here the CLI's summary and the flags' errors).
    let o = raildyn(&[
        "simulate",
        "--model",
        "bogie",
        "--scenario",
        "curve",
        "--distance-m",
        "400",
        "--initial-lateral-mm",
        "0",
        "--speed-m-s",
        "20",
    ]);
    let out = stdout(&o);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        out.contains("for 20 s") && out.contains("at the end (400.0 m)"),
        "{out}"
    );
    let steady = raildyn(&["curve", "--format", "json"]);
    let j: serde_json::Value = serde_json::from_str(&stdout(&steady)).unwrap();
    let y = j["wheelsets"][0]["lateral_m"].as_f64().unwrap() * 1e3;
    let line = out.lines().find(|l| l.starts_with("at the end")).unwrap();
    let simulated: f64 = line
        .split("y = ")
        .nth(1)
        .and_then(|s| s.split(' ').next())
        .and_then(|s| s.parse().ok())
        .unwrap();
    assert!(
        (simulated - y).abs() < 0.05,
        "{simulated} mm vs {y} mm: {out}"
    );
    // The implicit integrator: the same end, its name in the solver line.
    let o = raildyn(&[
        "simulate",
        "--model",
        "bogie",
        "--scenario",
        "curve",
        "--distance-m",
        "400",
        "--initial-lateral-mm",
        "0",
        "--integrator",
        "bdf",
    ]);
    let bdf = stdout(&o);
    assert!(bdf.contains("solver: BDF (diffsol)"), "{bdf}");
    assert!(
        bdf.contains(&format!("y = {simulated:.4} mm")),
        "{bdf} vs {out}"
    );
    for (bad, key) in [
        (
            vec!["simulate", "--scenario", "curve", "--transition-m", "0"],
            "--transition-m",
        ),
        (
            vec!["simulate", "--scenario", "curve", "--tangent-m", "-1"],
            "--tangent-m",
        ),
        (vec!["simulate", "--scenario", "file"], "--irregularities"),
        (
            vec![
                "--set",
                "track.curve_radius_m=30",
                "simulate",
                "--scenario",
                "curve",
            ],
            "track.curve_radius_m",
        ),
    ] {
        let err = usage_error(&bad);
        assert!(err.contains(key), "{bad:?}: {err}");
    }
}

#[test]
fn simulate_on_an_alignment_generated_from_ore_b176() {
    let run = |seed: &str| {
        let o = raildyn(&[
            "simulate",
            "--model",
            "bogie",
            "--duration-s",
            "1",
            "--initial-lateral-mm",
            "0",
            "--spectrum",
            "ore-b176-high",
            "--seed",
            seed,
            "--format",
            "json",
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
        v["summary"]["max_abs_lateral_m"].as_f64().unwrap()
    };
    // Started centred at rest, the bogie moves only because the track does; the same seed
    // gives the same run, another seed another one.
    let (a, b, c) = (run("5"), run("5"), run("6"));
    assert!(a > 1e-4 && a < 0.02, "{a}");
    assert_eq!(a, b);
    assert_ne!(a, c);
    let err = usage_error(&[
        "simulate",
        "--spectrum",
        "ore-b176-high",
        "--wavelength-min-m",
        "10",
        "--wavelength-max-m",
        "5",
    ]);
    assert!(err.contains("--wavelength-min-m"), "{err}");
    let err = usage_error(&["simulate", "--seed", "3"]);
    assert!(err.contains("--spectrum"), "{err}");
}

#[test]
fn a_run_that_stops_writes_its_samples_before_the_stop_and_fails() {
    // The bogie on S1002/60E1 1:40 with Polach at 66 m/s from 5 mm grows onto its flange and
    // its right wheel climbs it at about 1.432 s (raildyn's own output, docs/model.md §13.4):
    // the CSV holds the samples up to the stop (the last at 1.430 s: a sample whose balance
    // fails from the last sample's start takes the integrator's), none with a NaN, and the
    // command fails saying so, and why.
    let dir = temp_dir("stopped");
    let out = dir.join("run.csv");
    let run = [
        "simulate",
        "--model",
        "bogie",
        "--set",
        "contact.model=profiles",
        "--set",
        "track.rail_inclination_rad=1:40",
        "--set",
        "creep.law=polach",
        "--speed-m-s",
        "66",
        "--initial-lateral-mm",
        "5",
        "--duration-s",
        "2",
        "--quiet",
    ];
    let o = raildyn(
        &[
            &run[..],
            &["--format", "csv", "--out", out.to_str().unwrap()],
        ]
        .concat(),
    );
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("the integration stopped"), "{err}");
    assert!(
        err.contains("flange climb: the right wheel runs up its flange"),
        "{err}"
    );
    assert!(err.contains("are written to"), "{err}");
    let csv = std::fs::read_to_string(&out).unwrap();
    assert!(!csv.contains("NaN"), "a NaN in the samples");
    let last: f64 = csv
        .lines()
        .last()
        .and_then(|l| l.split(',').next())
        .and_then(|t| t.parse().ok())
        .unwrap();
    assert!(last > 1.42 && last < 1.44, "{last}");
    assert_eq!(csv.lines().count(), 2 + (last / 0.005).round() as usize);
    // The JSON says where and why.
    let o = raildyn(&[&run[..], &["--format", "json"]].concat());
    assert_eq!(o.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let at = v["stopped"]["time_s"].as_f64().unwrap();
    assert!((at - last).abs() < 1e-9, "{at} vs {last}");
    assert!(
        v["stopped"]["reason"]
            .as_str()
            .unwrap()
            .contains("at t = 1.43")
    );
}

#[test]
fn critical_speed_says_which_linearisation_its_linear_vc_is() {
    // With contact.linearisation = "elastic" the linear Vc beside the runs is the elastic
    // contact's (S1002/60E1 1:40, Polach: 61.133 m/s, raildyn stability on the strip grid of
    // 2026-12-17, docs/model.md §12.2 and §13.6).
    let args = [
        "critical-speed",
        "--set",
        "contact.model=profiles",
        "--set",
        "contact.linearisation=elastic",
        "--set",
        "track.rail_inclination_rad=1:40",
        "--set",
        "creep.law=polach",
        "--method",
        "disturbance",
        "--speed-from-m-s",
        "62",
        "--speed-to-m-s",
        "60",
        "--tolerance-m-s",
        "1",
        "--duration-s",
        "1",
    ];
    let o = raildyn(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let first = stdout(&o).lines().next().unwrap_or_default().to_string();
    assert!(
        first.contains("61.133 m/s (elastic linearisation"),
        "{first}"
    );
    let o = raildyn(&[&args[..], &["--format", "json"]].concat());
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["elastic_linearisation"], serde_json::Value::Bool(true));
}

#[test]
fn simulate_on_a_vertical_level_adds_bounce_and_pitch_and_unloads_the_wheels() {
    let dir = temp_dir("level");
    let level = dir.join("level.csv");
    let mut text = String::from("s_m,lateral_m,vertical_m\n");
    for i in 0..=400 {
        let s = i as f64 * 0.1;
        let v = 0.002 * (2.0 * std::f64::consts::PI * s / 5.0).sin();
        text.push_str(&format!("{s},0,{v}\n"));
    }
    std::fs::write(&level, text).unwrap();
    let o = raildyn(&[
        "simulate",
        "--model",
        "bogie",
        "--irregularities",
        level.to_str().unwrap(),
        "--speed-m-s",
        "20",
        "--duration-s",
        "1",
        "--initial-lateral-mm",
        "0",
        "--format",
        "csv",
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    let header: Vec<&str> = out.lines().next().unwrap().split(',').collect();
    for c in [
        "bogie1.bounce_m",
        "bogie1.pitch_rad",
        "bogie1.pitch_rate_rad_s",
    ] {
        assert!(header.contains(&c), "{header:?}");
    }
    // 2 mm at 4 Hz, the axles in antiphase (a 5 m wave, 2a = 2.5 m): the steady harmonic
    // solution of tests/vertical_level.rs's pitch equation gives ΔQ/Q = 0.0183 on each wheel
    // (hand-computed); the start's transient adds to it within the run's 1 s.
    let dq = header
        .iter()
        .position(|c| *c == "wheelset1.left_delta_q_over_q")
        .unwrap();
    let peak = out
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(dq).unwrap().parse::<f64>().unwrap().abs())
        .fold(0.0, f64::max);
    assert!(peak > 0.01 && peak < 0.5, "{peak}");
}

/// Issue 40, item 6: a wheel in flange contact (the paper's two arcs at 100 m: the outer wheels
/// on the analytic flange) shows the sums of its patches' creep forces and Tγ, and its tread's
/// creepages (the flange is frictionless); its patches are listed, each with its own values.
/// It showed the frictionless flange's zeros beside the tread's Tγ.
#[test]
fn issue_40_a_flanging_wheel_shows_its_treads_creepage_and_its_patches_sums() {
    let o = raildyn(&["curve", "--radius-m", "100", "--format", "json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let j: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let mut flanging = 0;
    for ws in j["wheelsets"].as_array().unwrap() {
        for w in ws["wheels"].as_array().unwrap() {
            let Some(patches) = w["patches"].as_array() else {
                continue;
            };
            flanging += 1;
            assert_eq!(patches.len(), 2, "{w}");
            let sum = |k: &str| {
                patches
                    .iter()
                    .map(|p| p["creep_forces"][k].as_f64().unwrap())
                    .sum::<f64>()
            };
            for k in ["fx_n", "fy_n", "mz_n_m"] {
                assert!(
                    (w["creep_forces"][k].as_f64().unwrap() - sum(k)).abs() < 1e-9,
                    "{k}: {w}"
                );
            }
            let tg: f64 = patches
                .iter()
                .map(|p| p["t_gamma_n"].as_f64().unwrap())
                .sum();
            assert!((w["t_gamma_n"].as_f64().unwrap() - tg).abs() < 1e-9);
            // The tread (patch 1) carries the creep; the wheel's creepage is its own.
            assert_ne!(w["creepage"]["xi"].as_f64().unwrap(), 0.0);
            assert_eq!(w["creepage"], patches[0]["creepage"]);
            assert_eq!(patches[1]["creep_forces"]["fy_n"].as_f64(), Some(0.0));
            assert!(
                patches[0].get("width_m").is_none(),
                "the rigid tread has no width"
            );
        }
    }
    assert_eq!(flanging, 2, "both outer wheels on the flange");
}
