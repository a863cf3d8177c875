//! Issue 14's outside test (items 7, 8, 12): what no vehicle is is refused naming the key, and no
//! NaN or infinity is printed as a result.

use super::*;

#[test]
fn out_of_range_keys_are_refused_naming_key_and_line() {
    let d = temp_dir("ranges");
    for (text, key, line) in [
        (
            "[contact]\nequivalent_conicity = 0.2\nflangeway_clearance_m = 1e-12\n",
            "contact.flangeway_clearance_m",
            3,
        ),
        (
            "[wheelset]\ncontact_half_distance_m = 1e12\n",
            "wheelset.contact_half_distance_m",
            2,
        ),
        (
            "[primary]\nvertical_stiffness_n_m = -5.0\n",
            "primary.vertical_stiffness_n_m",
            2,
        ),
        ("\n[wheelset]\nload_kg = 1e300\n", "wheelset.load_kg", 3),
    ] {
        let f = d.join("c.toml");
        std::fs::write(&f, text).unwrap();
        let err = usage_error(&["config", "check", f.to_str().unwrap()]);
        assert!(err.contains(key), "{err}");
        assert!(err.contains(&format!("c.toml:{line}")), "{err}");
        assert!(err.contains(": must"), "{err}");
    }
    // Huge values print in exponent form, not hundreds of digits.
    let err = usage_error(&["--set", "wheelset.load_kg=1e300", "curve"]);
    assert!(err.contains("1e300") && err.len() < 200, "{err}");
}

#[test]
fn an_unloaded_wheelset_with_hertz_coefficients_names_the_load() {
    let err = usage_error(&["--set", "wheelset.load_kg=0", "curve"]);
    assert!(err.contains("wheelset.load_kg"), "{err}");
}

#[test]
fn creep_refuses_absurd_creepage_and_a_negative_speed() {
    for law in ["polach", "fastsim", "linear", "shen-hedrick-elkins"] {
        let err = usage_error(&["creep", "--law", law, "--creepage", "1e300,0,0"]);
        assert!(err.contains("xi = 1e300") && err.contains("±10"), "{err}");
    }
    let err = usage_error(&["creep", "--speed-m-s", "-20"]);
    assert!(err.contains("--speed-m-s"), "{err}");
}

/// Issue 40, item 10: a car body without lateral support in an unbalanced curve: the bogie
/// model carries its centrifugal force to the bogie as bump stops would, and now says so (it
/// printed `null` for the car body without a word); no NaN, and none of it at the balancing
/// cant.
#[test]
fn a_car_body_free_of_the_bogie_prints_no_nan() {
    let o = raildyn(&["--set", "secondary.lateral_stiffness_n_m=0", "curve"]);
    let out = stdout(&o);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        !out.to_lowercase().contains("nan") && !out.contains("inf"),
        "{out}"
    );
    assert!(out.contains("laterally free of the bogie"), "{out}");
    let e = stderr(&o);
    assert!(
        e.contains("warning: the car body has no lateral stiffness") && e.contains("bump stops"),
        "{e}"
    );
    let o = raildyn(&[
        "--set",
        "secondary.lateral_stiffness_n_m=0",
        "curve",
        "--format",
        "json",
    ]);
    let j: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert!(j["car_body_lateral_rel_bogie_m"].is_null(), "{j}");
    assert!(j["warnings"].to_string().contains("bump stops"), "{j}");
    let o = raildyn(&[
        "--set",
        "secondary.lateral_stiffness_n_m=0",
        "curve",
        "--balanced",
    ]);
    assert!(
        o.status.success() && !stderr(&o).contains("warning"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn a_profile_point_beyond_a_metre_is_refused_at_its_line() {
    let d = temp_dir("huge-profile");
    let f = d.join("w.txt");
    std::fs::write(&f, "0 0\n1 0.1\n2 1e300\n3 0.3\n").unwrap();
    let err = usage_error(&["profile", "show", f.to_str().unwrap()]);
    assert!(err.contains("w.txt:3"), "{err}");
    assert!(err.contains("1e300"), "{err}");
}

#[test]
fn a_millimetre_spelling_of_a_key_that_is_no_length_is_named_as_written() {
    let err = usage_error(&["--set", "wheelset.mass_kg_mm=1", "curve"]);
    assert!(err.contains("unknown key wheelset.mass_kg_mm"), "{err}");
    let d = temp_dir("mm-key");
    let f = d.join("c.toml");
    std::fs::write(&f, "[wheelset]\nmass_kg_mm = 3\n").unwrap();
    let err = usage_error(&["--config", f.to_str().unwrap(), "curve"]);
    assert!(
        err.contains("c.toml:2") && err.contains("wheelset.mass_kg_mm"),
        "{err}"
    );
    // An unknown key given by --set is blamed on the --set, not the file.
    std::fs::write(&f, "[track]\ncurve_radius_m = 500\n").unwrap();
    let err = usage_error(&[
        "--config",
        f.to_str().unwrap(),
        "--set",
        "foo.bar=1",
        "curve",
    ]);
    assert!(
        err.contains("--set foo.bar=1") && !err.contains("c.toml"),
        "{err}"
    );
}

#[test]
fn config_keys_lists_every_key_with_its_rule() {
    let o = raildyn(&["config", "keys"]);
    let out = stdout(&o);
    assert!(o.status.success());
    assert!(out.contains("contact.flangeway_clearance_m") && out.contains("[0.001, 0.05] m"));
    assert!(out.lines().count() > 80, "{out}");
}

#[test]
fn devices_fifos_and_directories_are_refused_as_inputs() {
    let d = temp_dir("special-files");
    let fifo = d.join("pipe.prw");
    let made = Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .map(|s| s.success());
    assert_eq!(made.ok(), Some(true), "mkfifo is needed for this test");
    for path in ["/dev/zero", fifo.to_str().unwrap(), d.to_str().unwrap()] {
        for args in [
            vec!["profile", "show", path],
            vec!["--config", path, "curve"],
            vec!["conicity", "--delta-r", path],
            vec![
                "--set",
                &format!("contact.wheel_profile={path}"),
                "--set",
                "contact.model=profiles",
                "contact",
            ],
        ] {
            let err = usage_error(&args);
            assert!(err.contains(path), "{args:?}: {err}");
            assert!(
                err.contains("regular file") || err.contains("directory"),
                "{args:?}: {err}"
            );
        }
    }
}

#[test]
fn conicity_refuses_a_falling_delta_r_and_centres_an_asymmetric_one() {
    let d = temp_dir("conicity-tables");
    let falling = d.join("falling.csv");
    let text: String = (-50..=50)
        .map(|i| format!("{},{}\n", i as f64 * 0.1, -0.3 * i as f64 * 0.1))
        .collect();
    std::fs::write(&falling, text).unwrap();
    let err = usage_error(&["conicity", "--delta-r", falling.to_str().unwrap()]);
    assert!(
        err.contains("falling.csv") && err.contains("nowhere rises through zero"),
        "{err}"
    );
    // A cone of γ = 0.15 with wheels 2 mm apart in diameter (Δr(0) = 1 mm): the centre lies at
    // −1/0.3 mm and tan γe = 0.15 about it (Klingel).
    let shifted = d.join("shifted.csv");
    let text: String = (-100..=100)
        .map(|i| format!("{},{}\n", i as f64 * 0.1, 0.3 * i as f64 * 0.1 + 1.0))
        .collect();
    std::fs::write(&shifted, text).unwrap();
    let o = raildyn(&[
        "conicity",
        "--delta-r",
        shifted.to_str().unwrap(),
        "--amplitudes-mm",
        "1,3,6",
        "--format",
        "json",
    ]);
    let j: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert!(
        (j["centre_m"].as_f64().unwrap() + 1e-3 / 0.3).abs() < 1e-12,
        "{j}"
    );
    let rows = j["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 3, "{j}");
    for r in rows {
        assert!(
            (r["equivalent_conicity"].as_f64().unwrap() - 0.15).abs() < 1e-9,
            "{j}"
        );
    }
}

#[test]
fn out_writes_through_symlinks_and_refuses_devices_and_directories() {
    let d = temp_dir("out-targets");
    let target = d.join("result.txt");
    std::fs::write(&target, "old\n").unwrap();
    let link = d.join("link.txt");
    std::os::unix::fs::symlink("result.txt", &link).unwrap();
    let o = raildyn(&["curve", "--out", link.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert!(
        std::fs::read_to_string(&target)
            .unwrap()
            .contains("steady curving")
    );
    for bad in ["/dev/null", "/dev/full", d.to_str().unwrap()] {
        let err = usage_error(&["curve", "--out", bad]);
        assert!(err.contains(bad) && err.contains("regular file"), "{err}");
    }
    // The devices are still devices.
    use std::os::unix::fs::FileTypeExt;
    assert!(
        std::fs::metadata("/dev/null")
            .unwrap()
            .file_type()
            .is_char_device()
    );
}

/// Issue 39, item 2: a linearisation amplitude below a micrometre is refused with the range
/// (its gains lost their digits: 1e-15 m gave Vc 27.3 m/s, 1e-20 m γe = 2 698).
#[test]
fn issue_39_a_tiny_linearisation_amplitude_is_refused() {
    for a in ["1e-15", "1e-20", "5e-7"] {
        let set = format!("contact.linearisation_amplitude_m={a}");
        let err = usage_error(&["--set", &set, "stability"]);
        assert!(
            err.contains("contact.linearisation_amplitude_m") && err.contains("[1e-6, 0.02]"),
            "{err}"
        );
    }
    let o = raildyn(&[
        "--set",
        "contact.linearisation_amplitude_m=1e-6",
        "stability",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stdout(&o).contains("critical speed 18.89"),
        "{}",
        stdout(&o)
    );
}

/// Issue 39, item 4: a bisection tolerance below what the speeds' floats resolve is refused at
/// once (it ran for ever, its list of runs growing).
#[test]
fn issue_39_an_unreachable_bisection_tolerance_is_refused() {
    let err = usage_error(&[
        "critical-speed",
        "--method",
        "disturbance",
        "--speed-from-m-s",
        "55",
        "--speed-to-m-s",
        "45",
        "--tolerance-m-s",
        "1e-15",
        "--duration-s",
        "0.5",
    ]);
    assert!(
        err.contains("tolerance") && err.contains("resolve"),
        "{err}"
    );
}

/// Issue 40, item 11: a profile's name is text whatever it looks like (`60e1` was read as
/// 600); inclinations written `1:N` sweep as a list and alone; an unquoted `1:40` in TOML is
/// refused with the advice to quote it.
#[test]
fn issue_40_inputs_as_a_user_types_them() {
    let o = raildyn(&[
        "--set",
        "contact.rail_profile=60e1",
        "--set",
        "contact.model=profiles",
        "contact",
        "--y-max-mm",
        "2",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = raildyn(&[
        "sweep",
        "--param",
        "track.rail_inclination_rad=1:20,1:40",
        "--param",
        "track.curve_radius_m=500",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(
        out.contains("\n0,1:20,500,") && out.contains("\n1,1:40,500,"),
        "{out}"
    );
    let o = raildyn(&["sweep", "--param", "track.rail_inclination_rad=1:40"]);
    assert!(
        o.status.success() && stdout(&o).contains("\n0,1:40,"),
        "{}",
        stderr(&o)
    );
    let d = temp_dir("unquoted");
    let f = d.join("t.toml");
    std::fs::write(&f, "[track]\nrail_inclination_rad = 1:40\n").unwrap();
    let err = usage_error(&["--config", f.to_str().unwrap(), "curve"]);
    assert!(
        err.contains("t.toml:2") && err.contains("quote it"),
        "{err}"
    );
}

/// Issue 39, item 3: `contact --at-y-mm` reports an equilibrium or refuses: a wheel load of
/// 1e-300 N gave no patch and Y/Q NaN with exit 0, a spin of 1e21 rad/s a vertical force of
/// 18,146 N for 83,357 N asked. Every reported wheel carries its load (to 1e-6).
#[test]
fn issue_39_a_loaded_contact_is_balanced_or_refused() {
    let pose = [
        "--set",
        "contact.model=profiles",
        "--set",
        "creep.law=fastsim",
        "contact",
        "--at-y-mm",
        "-6.5",
        "--yaw-rad",
        "-0.0156",
        "--speed-m-s",
        "2",
    ];
    for (opt, v, says) in [
        ("--wheel-load-n", "1e-300", "1 … 1e6 N"),
        ("--wheel-load-n", "1e7", "1 … 1e6 N"),
        ("--spin-rad-s", "1e21", "within 10 % of V/r0"),
        ("--spin-rad-s", "3.9", "within 10 % of V/r0"),
    ] {
        let err = usage_error(&[&pose[..], &[opt, v]].concat());
        assert!(err.contains(opt) && err.contains(says), "{opt} {v}: {err}");
    }
    // At the ends of the ranges each wheel carries its load: V/r0 = 4.444 rad/s at r0 = 0.45 m.
    for extra in [
        ["--wheel-load-n", "1"],
        ["--wheel-load-n", "1e6"],
        ["--spin-rad-s", "4.8"],
        ["--spin-rad-s", "4.05"],
    ] {
        let args = [&pose[..], &extra, &["--format", "json"]].concat();
        let o = raildyn(&args);
        if !o.status.success() {
            // No equilibrium is a failure of the run, said as such.
            assert_eq!(o.status.code(), Some(1), "{extra:?}: {}", stderr(&o));
            assert!(stderr(&o).contains("no approach"), "{}", stderr(&o));
            continue;
        }
        let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
        let load = v["wheel_load_n"].as_f64().unwrap();
        for w in v["wheels"].as_array().unwrap() {
            let z = w["total_force_on_rail_n"]["z"].as_f64().unwrap();
            assert!((z + load).abs() <= 1e-6 * load, "{extra:?}: {z} for {load}");
            assert!(w["y_over_q"].as_f64().is_some_and(f64::is_finite), "{w}");
        }
    }
}

/// Issue 40, item 9 (in part): `contact --at-y-mm` with the linear law printed 76 kN of creep
/// force on a 4.3 kN patch without a word; it warns as `curve` does, naming the wheel and the
/// cause, and a saturating law does not.
#[test]
fn issue_40_a_loaded_contact_beyond_friction_warns() {
    let pose = |law: &str| {
        raildyn(&[
            "--set",
            "contact.model=profiles",
            "--set",
            &format!("creep.law={law}"),
            "contact",
            "--at-y-mm",
            "-6.5",
            "--yaw-rad",
            "-0.0156",
            "--speed-m-s",
            "2",
        ])
    };
    let o = pose("linear");
    assert!(o.status.success(), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("warning: right wheel: creep forces") && e.contains("does not saturate"),
        "{e}"
    );
    let o = pose("fastsim");
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!stderr(&o).contains("warning"), "{}", stderr(&o));
}

/// Issue 39, item 9 (in part): an input's junk line is quoted in part (a 64 MiB header line of
/// an irregularity file gave a 134 MB message): at most 80 characters and how many more.
#[test]
fn issue_39_a_junk_line_is_quoted_in_part() {
    let d = temp_dir("junk-line");
    let f = d.join("junk.csv");
    std::fs::write(&f, format!("{}\n0,0\n", "x".repeat(1 << 20))).unwrap();
    let err = usage_error(&[
        "simulate",
        "--irregularities",
        f.to_str().unwrap(),
        "--duration-s",
        "0.1",
    ]);
    assert!(
        err.len() < 400 && err.contains("more characters"),
        "{} bytes: {}",
        err.len(),
        &err[..err.len().min(400)]
    );
    let p = d.join("junk.txt");
    std::fs::write(&p, format!("0 0\n{}\n", "y".repeat(1 << 20))).unwrap();
    let err = usage_error(&["profile", "show", p.to_str().unwrap()]);
    assert!(err.len() < 400, "{} bytes", err.len());
}

/// Issue 39, item 8: SIGINT, SIGTERM and SIGHUP during a sweep left its 31–33 MB hidden
/// `.NAME.PID.tmp`; the process now removes its temporary files on each and ends as the signal
/// says.
#[cfg(unix)]
#[test]
fn issue_39_an_interrupted_sweep_leaves_no_temporary_file() {
    use std::os::unix::process::ExitStatusExt;
    for (name, number) in [("INT", 2), ("TERM", 15), ("HUP", 1)] {
        let d = temp_dir(&format!("signal-{name}"));
        let out = d.join("sweep.csv");
        let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_raildyn"))
            .args([
                "sweep",
                "--param",
                "track.curve_radius_m=200:5000:0.1",
                "--threads",
                "1",
                "--out",
                out.to_str().unwrap(),
            ])
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        let entries = || -> Vec<String> {
            std::fs::read_dir(&d)
                .unwrap()
                .filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        };
        // The temporary file appears as the sweep starts to write.
        let started = std::time::Instant::now();
        while !entries().iter().any(|n| n.ends_with(".tmp")) {
            assert!(started.elapsed().as_secs() < 30, "no temporary file");
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        let kill = std::process::Command::new("kill")
            .args([format!("-{name}"), child.id().to_string()])
            .status()
            .unwrap();
        assert!(kill.success());
        let status = child.wait().unwrap();
        assert_eq!(status.signal(), Some(number), "{name}: {status:?}");
        assert!(entries().is_empty(), "{name}: {:?}", entries());
    }
}

/// Issue 40, item 7: a wheel above Nadal's limit (at the flank angle) is flagged in the table
/// (`!`), the CSV (`above_nadal`) and a warning: R = 100 m, μ = 0.5, FASTSIM on S1002/60E1 1:40
/// (the leading outer wheel's Y/Q 0.963, raildyn's own output, against Nadal's 0.947 at a 70°
/// flank; `tests/curving_elastic.rs`).
#[test]
fn issue_40_a_wheel_above_nadal_is_flagged() {
    let args = [
        "--set",
        "contact.model=profiles",
        "--set",
        "creep.law=fastsim",
        "--set",
        "creep.friction_coefficient=0.5",
        "curve",
        "--radius-m",
        "100",
    ];
    let o = raildyn(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains(" !"), "{}", stdout(&o));
    assert!(stderr(&o).contains("above Nadal's limit"), "{}", stderr(&o));
    let o = raildyn(&[&args[..], &["--format", "csv"]].concat());
    let csv = stdout(&o);
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = header.iter().position(|h| *h == "above_nadal").unwrap();
    let flagged: Vec<&str> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(col).unwrap())
        .collect();
    assert_eq!(flagged, ["false", "true", "false", "false"], "{csv}");
}

/// Issue 39, item 9: `raildyn config check` means what the analyses will accept: it passed
/// `wheelset.load_kg = 0` (with Hertz coefficients) and a missing profile file, which every
/// analysis then refused. Both refused, the value's origin said.
#[test]
fn issue_39_config_check_refuses_what_the_analyses_refuse() {
    let d = temp_dir("config-check");
    let f = d.join("c.toml");
    std::fs::write(&f, "[wheelset]\nload_kg = 0\n").unwrap();
    let err = usage_error(&["config", "check", f.to_str().unwrap()]);
    assert!(
        err.contains("c.toml: wheelset.load_kg = 0") && err.contains("no Hertz contact"),
        "{err}"
    );
    std::fs::write(&f, "[contact]\nmodel = \"profiles\"\n").unwrap();
    let err = usage_error(&[
        "--set",
        "contact.wheel_profile=/nonexistent/worn.prw",
        "config",
        "check",
        f.to_str().unwrap(),
    ]);
    assert!(
        err.contains("with the options given")
            && err.contains("contact.wheel_profile")
            && err.contains("no such file"),
        "{err}"
    );
    std::fs::write(&f, "").unwrap();
    let o = raildyn(&["config", "check", f.to_str().unwrap()]);
    assert!(
        o.status.success() && stdout(&o).ends_with("c.toml: ok\n"),
        "{}",
        stderr(&o)
    );
}

/// Issue 39, item 9 (in part): `curve --radius-m 1e300` printed a radius of three hundred
/// digits and `--speed-m-s 1e300` an infinite residual; the options are the keys' values for the
/// run, checked by the keys' ranges (the one place a range lives).
#[test]
fn issue_39_curve_options_are_checked_by_their_keys_ranges() {
    let err = usage_error(&["curve", "--radius-m", "1e300"]);
    assert!(
        err.contains("--radius-m 1e300") && err.contains("track.curve_radius_m") && err.len() < 200,
        "{err}"
    );
    let err = usage_error(&["curve", "--speed-m-s", "1e300"]);
    assert!(
        err.contains("--speed-m-s 1e300") && err.contains("operation.speed_m_s"),
        "{err}"
    );
}

/// Issue 39 item 9: every option that gives a speed is checked by `operation.speed_m_s`'s range
/// (`stability --speed-m-s 1e300` printed three hundred digits, `simulate` ran to an infinite
/// state).
#[test]
fn issue_39_every_speed_option_is_checked_by_the_key_s_range() {
    for args in [
        &["stability", "--speed-m-s", "1e300"][..],
        &["stability", "--speed-max-m-s", "1e300"],
        &["simulate", "--speed-m-s", "1e300"],
        &[
            "simulate",
            "--speed-from-m-s",
            "10",
            "--speed-to-m-s",
            "1e300",
        ],
        &[
            "critical-speed",
            "--method",
            "ramp",
            "--speed-from-m-s",
            "1e300",
        ],
        &[
            "critical-speed",
            "--method",
            "bifurcation",
            "--speeds",
            "10,1e300",
        ],
        &["creep", "--speed-m-s", "1e300"],
        &[
            "contact",
            "--set",
            "contact.model=profiles",
            "--at-y-mm",
            "1",
            "--speed-m-s",
            "1e300",
        ],
    ] {
        let err = usage_error(args);
        assert!(
            err.contains("operation.speed_m_s")
                && err.contains("must lie in (0, 300]")
                && err.len() < 200,
            "{args:?}: {err}"
        );
    }
}

/// Issue 39 item 9: an option's refusal quotes its number as a number, not three hundred digits.
#[test]
fn issue_39_refused_options_quote_their_numbers_short() {
    for args in [
        &["contact", "--yaw-rad", "1e300"][..],
        &["contact", "--y-step-mm", "1e-300"],
        &[
            "contact",
            "--set",
            "contact.model=profiles",
            "--at-y-mm",
            "1",
            "--roll-rad",
            "1e300",
        ],
        &["simulate", "--rtol", "1e-300"],
    ] {
        let err = usage_error(args);
        assert!(err.len() < 200 && err.contains("e"), "{args:?}: {err}");
    }
}

/// Issue 39 item 7: a stiff damper (1e10 N·s/m, inside its range) and a crawling speed held the
/// default integrator to microsecond steps (50 s of CPU for 0.3 s at 1e9 N·s/m, past 60 s at
/// 1e10); the default hands such a run to BDF after 1 ms of it, finishes within 10,000 steps and
/// says so.
/// Counted in steps, not timed.
#[test]
fn issue_39_stiff_inputs_finish_by_handing_the_run_to_bdf() {
    for args in [
        &[
            "--set",
            "secondary.lateral_damping_n_s_m=1e10",
            "simulate",
            "--model",
            "vehicle",
        ][..],
        &[
            "--set",
            "primary.lateral_damping_n_s_m=1e10",
            "simulate",
            "--model",
            "bogie",
        ],
        &["simulate", "--model", "vehicle", "--speed-m-s", "0.001"],
    ] {
        let mut all = args.to_vec();
        all.extend(["--duration-s", "0.3", "--quiet"]);
        let o = raildyn(&all);
        assert!(o.status.success(), "{args:?}: {}", stderr(&o));
        let out = stdout(&o);
        let line = out
            .lines()
            .find(|l| l.starts_with("solver:"))
            .unwrap_or_else(|| panic!("{out}"));
        assert!(
            line.contains("BDF (diffsol): the run turned stiff"),
            "{line}"
        );
        let steps: usize = line
            .split(": ")
            .last()
            .and_then(|s| s.split(' ').next())
            .and_then(|n| n.parse().ok())
            .unwrap_or_else(|| panic!("{line}"));
        assert!(steps < 20_000, "{args:?}: {line}");
    }
    // The paper's bogie at its defaults is not stiff by that test: Dormand–Prince throughout.
    let o = raildyn(&[
        "simulate",
        "--model",
        "bogie",
        "--duration-s",
        "1",
        "--quiet",
    ]);
    let out = stdout(&o);
    assert!(out.contains("solver: Dormand–Prince 5(4), rtol"), "{out}");
}

/// A reader that closes the pipe after the first line ends the run quietly (SIGPIPE's default
/// action, as other tools), not with a panic of the standard library's print (exit 101).
#[cfg(unix)]
#[test]
fn a_closed_pipe_ends_the_run_quietly() {
    use std::io::{BufRead, BufReader};
    use std::os::unix::process::ExitStatusExt;
    use std::process::{Command, Stdio};
    let mut child = Command::new(env!("CARGO_BIN_EXE_raildyn"))
        .args(["sweep", "--param", "track.curve_radius_m=100:5000:5"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    assert!(first.starts_with("case,"), "{first}");
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
    assert_ne!(out.status.code(), Some(101), "{err}");
    assert!(
        out.status.success() || out.status.signal() == Some(13),
        "{:?}: {err}",
        out.status
    );
}
