//! The `raildyn` binary: outputs, exit codes and error lines.

use std::path::PathBuf;
use std::process::{Command, Output};

fn raildyn(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_raildyn"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).unwrap()
}

/// Exit status 2 with exactly one line on stderr, which is returned.
fn usage_error(args: &[&str]) -> String {
    let o = raildyn(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    assert!(!err.contains("panicked"), "{err}");
    err.trim_end().to_string()
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("raildyn-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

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
    let err = usage_error(&[
        "contact",
        "--out",
        dir.join("missing/x.json").to_str().unwrap(),
    ]);
    assert!(err.contains("cannot write"), "{err}");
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
    assert_eq!(
        usage_error(&["curve", "--radius-m", "0"]),
        "error: radius_m = 0: must be finite and non-zero (positive for a left-hand curve)"
    );
    let e = usage_error(&["curve", "--radius-m", "300", "--speed-m-s", "200"]);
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
    // A wheelset without load, Hertz coefficients: no contact ellipse → a clear error.
    let e = usage_error(&["--set", "wheelset.load_kg=0", "stability"]);
    assert!(e.contains("normal_load_n = 0"), "{e}");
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
        "error: speed_min_m_s = 0: must be positive and finite"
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
fn sweep_shards_merge_to_the_unsharded_run_byte_for_byte() {
    let dir = temp_dir("sweep");
    let grid = [
        "--param",
        "track.curve_radius_m=300:1500:100",
        "--param",
        "primary.longitudinal_stiffness_n_m=1e6,5e6,2e7",
    ];
    let full = dir.join("full.csv");
    let mut args = vec!["sweep", "--quiet", "--out", full.to_str().unwrap()];
    args.extend_from_slice(&grid);
    assert!(raildyn(&args).status.success());
    let mut shards = Vec::new();
    for k in ["2/3", "0/3", "1/3"] {
        let p = dir.join(format!("s{}.csv", &k[..1]));
        let mut a = vec![
            "sweep",
            "--quiet",
            "--shard",
            k,
            "--threads",
            "1",
            "--out",
            p.to_str().unwrap(),
        ];
        a.extend_from_slice(&grid);
        assert!(raildyn(&a).status.success());
        shards.push(p);
    }
    let merged = dir.join("merged.csv");
    let mut m = vec!["sweep", "merge", "--out", merged.to_str().unwrap()];
    m.extend(shards.iter().map(|p| p.to_str().unwrap()));
    assert!(raildyn(&m).status.success());
    let (a, b) = (
        std::fs::read(&full).unwrap(),
        std::fs::read(&merged).unwrap(),
    );
    assert_eq!(a, b);
    let text = String::from_utf8(a).unwrap();
    assert_eq!(text.lines().count(), 1 + 13 * 3);
    assert!(text.starts_with("case,track.curve_radius_m,primary.longitudinal_stiffness_n_m,"));
}

#[test]
fn sweep_keeps_failed_cases_as_rows_and_checks_its_arguments() {
    let o = raildyn(&[
        "sweep",
        "--param",
        "track.curve_radius_m=0,500",
        "--output",
        "wheelsets.0.lateral_m",
    ]);
    assert!(o.status.success());
    let text = stdout(&o);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        lines[0],
        "case,track.curve_radius_m,wheelsets.0.lateral_m,error"
    );
    assert!(
        lines[1].starts_with(
            "0,0,,\"--set track.curve_radius_m=0: track.curve_radius_m = 0: must be non-zero"
        ),
        "{}",
        lines[1]
    );
    assert!(lines[2].starts_with("1,500,-0.0061"), "{}", lines[2]);
    assert!(lines[2].ends_with(','));
    assert_eq!(
        usage_error(&[
            "sweep",
            "--param",
            "track.curve_radius_m=500",
            "--output",
            "nosuch"
        ]),
        "error: --output nosuch: no such field in the curve result"
    );
    assert_eq!(
        usage_error(&["sweep", "--param", "track.curve_radius_m=1:2:0"]),
        "error: --param track.curve_radius_m=1:2:0: the step must be non-zero and lead from start to stop"
    );
    assert_eq!(
        usage_error(&["sweep", "--shard", "3/3"]),
        "error: --shard 3/3: expected k/n with 0 ≤ k < n, e.g. 0/4"
    );
    // Threads do not change a single byte.
    let a = raildyn(&[
        "sweep",
        "--param",
        "contact.equivalent_conicity=0.1:0.4:0.05",
        "--threads",
        "1",
    ]);
    let b = raildyn(&[
        "sweep",
        "--param",
        "contact.equivalent_conicity=0.1:0.4:0.05",
        "--threads",
        "2",
    ]);
    assert_eq!(a.stdout, b.stdout);
}

/// Every opening tag closed in order (void and self-closed tags aside): the page parses.
fn html_is_balanced(text: &str) -> Result<(), String> {
    let void = ["meta", "br", "hr", "img", "link", "input", "!DOCTYPE"];
    let mut stack: Vec<String> = Vec::new();
    let mut rest = text;
    while let Some(open) = rest.find('<') {
        rest = &rest[open + 1..];
        let close = rest.find('>').ok_or("unclosed tag")?;
        let tag = &rest[..close];
        rest = &rest[close + 1..];
        if tag.ends_with('/') || tag.starts_with('!') {
            continue;
        }
        let name: String = tag
            .trim_start_matches('/')
            .chars()
            .take_while(|c| c.is_alphanumeric())
            .collect();
        if void.contains(&name.as_str()) {
            continue;
        }
        if tag.starts_with('/') {
            match stack.pop() {
                Some(top) if top == name => {}
                other => return Err(format!("</{name}> closes {other:?}")),
            }
        } else {
            stack.push(name);
        }
    }
    if stack.is_empty() {
        Ok(())
    } else {
        Err(format!("unclosed: {stack:?}"))
    }
}

#[test]
fn report_writes_every_file_with_consistent_verdicts() {
    let dir = temp_dir("report");
    let o = raildyn(&["report", "--out", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let summary = stdout(&o);
    assert!(summary.lines().count() < 25, "one screen: {summary}");
    for f in ["index.html", "report.md", "contact.csv", "table1.csv"] {
        assert!(dir.join(f).exists(), "{f}");
    }
    // Figure data: series × points per figure (6 β × 29 radii, 6 × 31 Kx, 6 × 31 γe, …).
    let rows = |f: &str| {
        std::fs::read_to_string(dir.join(f))
            .unwrap()
            .lines()
            .count()
            - 1
    };
    for (fig, n) in [
        ("fig5", 2 * 6 * 29),
        ("fig6", 6 * 31),
        ("fig7", 6 * 31),
        ("fig8", 6 * 31),
        ("fig9", 2 * 6 * 29),
        ("fig10", 5 * 61),
        ("fig11", 5 * 61),
        ("locus", 2 * 40),
        ("profiles", 2 * 201),
    ] {
        assert!(dir.join(format!("{fig}.svg")).exists(), "{fig}.svg");
        let png = std::fs::read(dir.join(format!("{fig}.png"))).unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "{fig}.png is a PNG");
        assert_eq!(rows(&format!("{fig}.csv")), n, "{fig}");
    }
    assert_eq!(rows("table1.csv"), 5);
    // The measured-profile section: tan γe at 3 mm for the three inclinations, with numbers.
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    for name in ["| 1:20 | 0.", "| 1:40 | 0.", "| 1:∞ | 0."] {
        assert!(md.contains(name), "{name} missing from report.md");
    }
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>"));
    html_is_balanced(&html).unwrap();
    // Only local files that exist are referenced.
    for part in html.split("href=\"").skip(1) {
        let target = &part[..part.find('"').unwrap()];
        assert!(
            dir.join(target).exists(),
            "index.html links to missing {target}"
        );
    }
    // The verdicts are those the curving and stability tests assert (tests/curving.rs,
    // tests/stability.rs).
    for (fig, verdict) in [
        ("Fig. 5 ", "holds"),
        ("Fig. 6 ", "holds"),
        ("Fig. 7 ", "holds"),
        ("Fig. 5–7", "contradicted"),
        ("Fig. 8–9", "holds for α12 only"),
        ("Fig. 10–11", "holds"),
        ("Fig. Table 1", "contradicted"),
    ] {
        assert!(
            summary
                .lines()
                .any(|l| l.trim_start().starts_with(fig.trim_end()) && l.contains(verdict)),
            "{fig} {verdict}: {summary}"
        );
    }
    // Rerunning into the same folder replaces the files and leaves no temporary ones.
    assert!(
        raildyn(&["report", "--out", dir.to_str().unwrap()])
            .status
            .success()
    );
    assert!(
        std::fs::read_dir(&dir).unwrap().all(|e| !e
            .unwrap()
            .file_name()
            .to_string_lossy()
            .ends_with(".tmp"))
    );
}

#[test]
fn conicity_from_a_file_and_from_the_geometry() {
    let dir = temp_dir("conicity");
    // Δr = 2·0.15·y (mm): tan γe = 0.15 at every amplitude it covers (Klingel).
    let mut table = String::from("y_mm,delta_r_mm\n# a cone\n");
    for i in -50..=50 {
        let y = i as f64 * 0.1;
        table.push_str(&format!("{y},{}\n", 0.3 * y));
    }
    let f = dir.join("dr.csv");
    std::fs::write(&f, table).unwrap();
    let o = raildyn(&[
        "conicity",
        "--delta-r",
        f.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 41); // 1.0 … 5.0 mm covered
    for r in rows {
        assert!((r["equivalent_conicity"].as_f64().unwrap() - 0.15).abs() < 1e-6);
        assert!(r["amplitude_m"].is_number());
    }
    assert_eq!(v["not_covered_m"].as_array().unwrap().len(), 25); // 5.1 … 7.5 mm left out
    // The paper's two-arc geometry: γe = 0.2 at small amplitude.
    let o = raildyn(&["conicity", "--amplitudes-mm", "1:1:1", "--format", "csv"]);
    let line = stdout(&o).lines().nth(1).unwrap().to_string();
    let g: f64 = line.split(',').nth(1).unwrap().parse().unwrap();
    assert!((g - 0.2).abs() < 1e-4, "{line}");
    std::fs::write(&f, "y,dr\n0,0\n1,1\nx,2\n").unwrap();
    let e = usage_error(&["conicity", "--delta-r", f.to_str().unwrap()]);
    assert!(e.ends_with("dr.csv:4: expected two numbers y, Δr"), "{e}");
}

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
    assert!(
        e.ends_with("p.txt: line 4: a coordinate is not finite"),
        "{e}"
    );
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
    // Curving where a wheelset would need two-point contact: one line naming the jump.
    let o = raildyn(&[
        "curve",
        "--set",
        "contact.model=profiles",
        "--set",
        "track.rail_inclination_rad=\"1:40\"",
        "--set",
        "track.curve_radius_m=2000",
    ]);
    assert_eq!(o.status.code(), Some(2));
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
