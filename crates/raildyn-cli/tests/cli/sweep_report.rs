//! Sweeps (shards, failed cases, threads), the report and conicity.

use super::*;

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
    // Staged and renamed into place (issue 39 item 8): no staging folder or temporary file left.
    let hidden: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with('.'))
        .collect();
    assert!(hidden.is_empty(), "{hidden:?}");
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
        // The real part and the frequency, each with the critical speed's line (two points).
        ("locus", 40 + 2),
        ("locus_frequency", 40 + 2),
        ("profiles", 2 * 201),
    ] {
        assert!(dir.join(format!("{fig}.svg")).exists(), "{fig}.svg");
        let png = std::fs::read(dir.join(format!("{fig}.png"))).unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "{fig}.png is a PNG");
        assert_eq!(rows(&format!("{fig}.csv")), n, "{fig}");
    }
    // Figures 10 and 11 have their 5 × 61 points and a cross for each β where a conicity is unstable at
    // any speed (a gap in its curve).
    for fig in ["fig10", "fig11"] {
        let text = std::fs::read_to_string(dir.join(format!("{fig}.csv"))).unwrap();
        assert!(rows(&format!("{fig}.csv")) > 5 * 61, "{fig}");
        assert!(text.contains("unstable at any speed"), "{fig}");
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
    // Only local files that exist and sections that exist are referenced.
    for part in html.split("href=\"").skip(1) {
        let target = &part[..part.find('"').unwrap()];
        match target.strip_prefix('#') {
            Some(id) => assert!(
                html.contains(&format!("id=\"{id}\"")),
                "no section {target}"
            ),
            None => assert!(
                dir.join(target).exists(),
                "index.html links to missing {target}"
            ),
        }
    }
    // What an engineer attaching it to a review needs: a viewport, the stamp, a table of
    // contents with every section.
    assert!(html.contains("name=\"viewport\""));
    assert!(html.contains("class=\"stamp\">raildyn ") && html.contains(", configuration "));
    assert!(md.contains("(commit "));
    let sections = html.matches("<h2 id=").count();
    assert!(sections >= 15 && html.matches("<li><a href=\"#").count() == sections);
    // A partly confirmed claim has its own colour.
    assert!(html.contains("class=\"partial text\">holds for α12 only"));
    // Figure text at least 12 px.
    for size in html.split("font-size=\"").skip(1) {
        let px: f64 = size[..size.find('"').unwrap()].parse().unwrap();
        assert!(px >= 12.0, "font-size {px}");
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
fn sweep_merge_refuses_missing_truncated_foreign_and_garbage_shards() {
    // Issue 14 item 11: each shard names its sweep and its stretch; merge checks both.
    let dir = temp_dir("merge-checks");
    let shard = |k: u32, grid: &str| {
        let f = dir.join(format!("{grid}-{k}.csv"));
        let o = raildyn(&[
            "sweep",
            "--quiet",
            "--param",
            &format!("track.curve_radius_m={grid}"),
            "--shard",
            &format!("{k}/3"),
            "--out",
            f.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        f
    };
    let s: Vec<PathBuf> = (0..3).map(|k| shard(k, "300:1200:100")).collect();
    let p = |f: &PathBuf| f.to_str().unwrap().to_string();
    let merge = |files: &[String]| {
        let mut a = vec!["sweep".to_string(), "merge".into()];
        a.extend_from_slice(files);
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        let o = raildyn(&a);
        assert!(o.stdout.is_empty(), "a refused merge writes nothing");
        usage_error(&a)
    };
    let err = merge(&[p(&s[0]), p(&s[2])]);
    assert!(
        err.contains("lacks shard(s) 1/3") && err.contains("3 of its 10 cases"),
        "{err}"
    );
    // Cut mid-row, and cut at a row's end.
    let text = std::fs::read_to_string(&s[1]).unwrap();
    let cut = dir.join("cut.csv");
    std::fs::write(&cut, &text[..text.len() - 20]).unwrap();
    let err = merge(&[p(&s[0]), p(&cut), p(&s[2])]);
    assert!(
        err.contains("cut.csv:") && err.contains("cut short"),
        "{err}"
    );
    let short = dir.join("short.csv");
    let keep: String = text.lines().take(6).map(|l| format!("{l}\n")).collect();
    std::fs::write(&short, keep).unwrap();
    let err = merge(&[p(&s[0]), p(&short), p(&s[2])]);
    assert!(
        err.contains("short.csv") && err.contains("1 case(s) missing"),
        "{err}"
    );
    // A shard of another grid, a garbage file, a shard given twice.
    let other = shard(1, "300:1300:100");
    let err = merge(&[p(&s[0]), p(&other), p(&s[2])]);
    assert!(
        err.contains("300:1300:100-1.csv:1") && err.contains("another sweep"),
        "{err}"
    );
    let garbage = dir.join("garbage.csv");
    std::fs::write(&garbage, "case,x\n0,1\n").unwrap();
    let err = merge(&[p(&s[0]), p(&garbage), p(&s[2])]);
    assert!(
        err.contains("garbage.csv:1") && err.contains("not a shard"),
        "{err}"
    );
    let err = merge(&[p(&s[0]), p(&s[0]), p(&s[2])]);
    assert!(err.contains("given twice"), "{err}");
}

#[test]
fn sweep_shard_auto_takes_the_batch_systems_index() {
    let grid = ["--param", "track.curve_radius_m=300:1500:100"];
    let run = |env: &[(&str, &str)], shard: &[&str]| {
        let mut c = Command::new(env!("CARGO_BIN_EXE_raildyn"));
        c.args(["sweep", "--quiet"]).args(shard).args(grid);
        for v in [
            "SLURM_ARRAY_TASK_ID",
            "SLURM_ARRAY_TASK_MIN",
            "SLURM_ARRAY_TASK_STEP",
            "SLURM_ARRAY_TASK_COUNT",
            "JOB_COMPLETION_INDEX",
        ] {
            c.env_remove(v);
        }
        c.envs(env.iter().copied())
            .output()
            .expect("the binary runs")
    };
    let given = run(&[], &["--shard", "1/3"]);
    assert!(given.status.success());
    // A Slurm array `--array=1-5:2` (tasks 1, 3, 5): task 3 is shard 1 of 3.
    let slurm = run(
        &[
            ("SLURM_ARRAY_TASK_ID", "3"),
            ("SLURM_ARRAY_TASK_MIN", "1"),
            ("SLURM_ARRAY_TASK_STEP", "2"),
            ("SLURM_ARRAY_TASK_COUNT", "3"),
        ],
        &["--shard", "auto"],
    );
    assert_eq!(stdout(&slurm), stdout(&given), "{}", stderr(&slurm));
    let k8s = run(
        &[("JOB_COMPLETION_INDEX", "1")],
        &["--shard", "auto", "--shard-count", "3"],
    );
    assert_eq!(stdout(&k8s), stdout(&given), "{}", stderr(&k8s));
    let none = run(&[], &["--shard", "auto"]);
    assert_eq!(none.status.code(), Some(2));
    assert!(
        stderr(&none).contains("SLURM_ARRAY_TASK_ID"),
        "{}",
        stderr(&none)
    );
    let no_count = run(&[("JOB_COMPLETION_INDEX", "1")], &["--shard", "auto"]);
    assert!(
        stderr(&no_count).contains("--shard-count"),
        "{}",
        stderr(&no_count)
    );
}

/// Issue 39, item 5: a shard whose cells were changed after raildyn wrote it (a `nan`, `inf` or
/// `abc` in a result, a radius the grid does not hold, one digit) is refused naming the file and
/// line; of random single-byte changes, none merges into anything but the true merge.
#[test]
fn issue_39_sweep_merge_refuses_changed_cells() {
    let dir = temp_dir("merge-cells");
    let shards: Vec<PathBuf> = (0..2)
        .map(|k| {
            let f = dir.join(format!("s{k}.csv"));
            let o = raildyn(&[
                "sweep",
                "--quiet",
                "--param",
                "track.curve_radius_m=400:700:100",
                "--shard",
                &format!("{k}/2"),
                "--out",
                f.to_str().unwrap(),
            ]);
            assert!(o.status.success(), "{}", stderr(&o));
            f
        })
        .collect();
    let merge_of = |second: &str| {
        let f = dir.join("changed.csv");
        std::fs::write(&f, second).unwrap();
        raildyn(&[
            "sweep",
            "merge",
            shards[0].to_str().unwrap(),
            f.to_str().unwrap(),
        ])
    };
    let text = std::fs::read_to_string(&shards[1]).unwrap();
    let truth = merge_of(&text);
    assert!(truth.status.success(), "{}", stderr(&truth));
    // Row 5 of the file is case 2: 600 m.
    let row: Vec<&str> = text.lines().nth(4).unwrap().split(',').collect();
    assert_eq!(row[1], "600.0", "{text}");
    let with = |i: usize, cell: &str| {
        let mut r = row.clone();
        r[i] = cell;
        text.replacen(text.lines().nth(4).unwrap(), &r.join(","), 1)
    };
    // One digit of a result changed: still a number as raildyn prints one.
    let digit = {
        let mut c: Vec<char> = row[2].chars().collect();
        c[5] = if c[5] == '1' { '2' } else { '1' };
        c.into_iter().collect::<String>()
    };
    for (changed, why) in [
        (with(2, "nan"), "not a number"),
        (with(2, "inf"), "not a number"),
        (with(3, "abc"), "not a number"),
        (with(1, "inf"), "the grid gives 600.0"),
        (with(1, "650.0"), "the grid gives 600.0"),
        (with(6, "1e5"), "not a number"),
        (with(2, &digit), "checksum"),
        (
            with(7, "no equilibrium"),
            "holds a value in a case that failed",
        ),
    ] {
        let o = merge_of(&changed);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{changed}\n{err}");
        assert!(o.stdout.is_empty(), "a refused merge writes nothing");
        assert!(
            err.contains("changed.csv:") && err.contains(why),
            "{why}: {err}"
        );
    }
    // Random single-byte changes (a fixed linear congruential sequence): refused, or the same
    // merge (a change that cancels, or one in the identity's shard number that another
    // check catches, is refused too).
    let bytes = text.as_bytes();
    let mut state: u64 = 0x2545_f491_4f6c_dd1d;
    let mut next = || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1);
        (state >> 33) as usize
    };
    for _ in 0..120 {
        let mut b = bytes.to_vec();
        let at = next() % b.len();
        match next() % 3 {
            0 => b[at] = b"0123456789.,-e:abn\n"[next() % 19],
            1 => {
                b.remove(at);
            }
            _ => b.insert(at, b"0123456789.,-e"[next() % 14]),
        }
        let Ok(changed) = String::from_utf8(b) else {
            continue;
        };
        let o = merge_of(&changed);
        if o.status.success() {
            assert_eq!(
                o.stdout, truth.stdout,
                "a changed shard merged into another output:\n{changed}"
            );
        } else {
            assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        }
    }
}

/// Issue 39, item 9: a key swept twice (also once in mm and once in m) and an absurd thread
/// count are refused.
#[test]
fn issue_39_sweep_refuses_a_key_swept_twice_and_too_many_threads() {
    let err = usage_error(&[
        "sweep",
        "--param",
        "track.curve_radius_m=300,400",
        "--param",
        "track.curve_radius_m=500,600",
    ]);
    assert!(err.contains("swept twice"), "{err}");
    let err = usage_error(&[
        "sweep",
        "--param",
        "track.gauge_mm=1435,1440",
        "--param",
        "track.gauge_m=1.45",
    ]);
    assert!(err.contains("swept twice"), "{err}");
    let err = usage_error(&[
        "sweep",
        "--param",
        "track.curve_radius_m=300",
        "--threads",
        "100000",
    ]);
    assert!(err.contains("--threads 100000: at most 1024"), "{err}");
}
