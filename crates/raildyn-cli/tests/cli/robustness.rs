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
    let o = raildyn(&[
        "--set",
        "secondary.lateral_stiffness_n_m=0",
        "curve",
        "--format",
        "json",
    ]);
    let j: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert!(j["car_body_lateral_rel_bogie_m"].is_null(), "{j}");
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
