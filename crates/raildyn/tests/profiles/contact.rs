//! Profiles in contact: placement on the track, the search against the exact two-arc contact,
//! the contact table and its jumps, asymmetric sides, files in the wrong frame.

use super::*;

#[test]
fn s1002_on_60e1_placement_and_conicity() {
    // profiles.md: at 1:40 the gauge point is 43.03 mm gauge-side of the top; CONTACT places the
    // rail origins at ±760.53 mm with the tape circles at ±750 (offset −10.53 mm).
    use raildyn::contact::conicity::{ConicityMethod, DeltaR};
    use raildyn::profile::track::{centred_offset, gauge_point, s1002_profile, uic60_profile};
    let rail = uic60_profile((1.0f64 / 40.0).atan()).unwrap();
    assert!(
        (gauge_point(&rail).unwrap() + 0.04303).abs() < 2e-5,
        "{:?}",
        gauge_point(&rail)
    );
    let off = centred_offset(&rail, 1.435, 1.360).unwrap();
    assert!((off + 0.01053).abs() < 2e-5, "{off}");
    let wheel = s1002_profile().unwrap();
    for (name, beta) in [
        ("1:20", (1.0f64 / 20.0).atan()),
        ("1:40", (1.0f64 / 40.0).atan()),
        ("1:inf", 0.0),
    ] {
        let rail = uic60_profile(beta).unwrap();
        let (pts, flange_from) = raildyn::contact::rigid_profile::search::no_roll_delta_r(
            &wheel, &rail, 1.435, 1.360, 80, 1e-4,
        )
        .unwrap();
        let d = DeltaR::new(&pts).unwrap();
        let g3 = d.equivalent_conicity(3e-3, ConicityMethod::Integration);
        println!(
            "S1002 on 60E1 at {name}: tan γe(3 mm) = {g3:?}, flange contact from y = {flange_from:?} m"
        );
        assert!(g3.is_some_and(|g| g > 0.0 && g < 1.0), "{name}: {g3:?}");
    }
}

#[test]
fn profile_search_reproduces_the_exact_two_arc_contact() {
    // The two-arc pair of the foundation sampled as profiles: the profile search with roll must
    // give the analytic exact solution (issue 3: 1e-6 m / 1e-5 rad over the tread).
    use raildyn::contact::rigid_profile::wheelset::{ContactTable, ProfileWheelset};
    use raildyn::contact::{ContactGeometry, TwoArc, TwoArcExact};
    let (r0, e0, rp, delta0) = (0.45, 0.75, 0.3, 0.1f64);
    let arc = TwoArc::from_conicity(r0, e0, rp, delta0, 0.2).unwrap();
    let r = arc.wheel_radius();
    let (s, c) = delta0.sin_cos();
    // Wheel in the UIC 519 frame: z_w(S) = r0 − r(S), the tread circle of radius R (centre below
    // the surface, conformal with the rail crown) through S = 0 with slope tan δ0 there.
    let wheel: Vec<(f64, f64)> = (-600..=600)
        .map(|i| {
            let sw = i as f64 * 5e-5;
            (sw, -r * c + (r * r - (sw - r * s).powi(2)).sqrt())
        })
        .collect();
    // Rail crown in its local frame (origin above the crown centre), height −r0 + z_r(s).
    // The contact sits near s = −R'·sin δ0 ≈ −30 mm: sample ±60 mm.
    let rail: Vec<(f64, f64)> = (-1200..=1200)
        .map(|i| {
            let sr = i as f64 * 5e-5;
            (sr, -rp * c + (rp * rp - sr * sr).sqrt())
        })
        .collect();
    let ws = ProfileWheelset::new(
        Profile::new(&wheel).unwrap(),
        Profile::new(&rail).unwrap(),
        r0,
        2.0 * (e0 - 0.070),
        -rp * s,
    );
    let exact = TwoArcExact::new(arc);
    let (c0, _, _) = ws.contact_at(0.0).unwrap();
    let mut worst = (0.0f64, 0.0f64);
    for i in -8..=8 {
        let y = i as f64 * 1e-3;
        let (p, _, _) = ws.contact_at(y).unwrap();
        let e = exact.evaluate(y, 0.0).unwrap();
        for (a, b) in [(p.left, e.left), (p.right, e.right)] {
            worst.0 = worst.0.max((a.rolling_radius_m - b.rolling_radius_m).abs());
            worst.0 = worst
                .0
                .max((a.lateral_position_m - b.lateral_position_m).abs());
            worst.1 = worst
                .1
                .max((a.contact_angle_rad - b.contact_angle_rad).abs());
            // Curvatures: the wheel's −1/R across, the rail's 1/R', the wheel's cos δ_w/r along.
            let (ka, kb) = (a.curvatures.unwrap(), b.curvatures.unwrap());
            for (u, v) in [
                (ka.wheel_lateral_per_m, kb.wheel_lateral_per_m),
                (ka.rail_lateral_per_m, kb.rail_lateral_per_m),
                (ka.wheel_rolling_per_m, kb.wheel_rolling_per_m),
            ] {
                assert!((u - v).abs() < 1e-4 * v.abs(), "y {y}: {u} vs {v}");
            }
        }
        worst.1 = worst.1.max((p.roll_rad - e.roll_rad).abs());
        worst.0 = worst
            .0
            .max((p.centre_height_m - c0.centre_height_m - e.centre_height_m).abs());
    }
    println!(
        "two-arc as profiles: worst length error {:.2e} m, angle error {:.2e} rad",
        worst.0, worst.1
    );
    assert!(worst.0 < 1e-6 && worst.1 < 1e-5, "{worst:?}");
    // Measured 1.3e-12 m / 4.1e-12 rad since the minimum is found on the gap's slope (Newton);
    // the search on the gap's value stalled at its round-off (1.1e-8 m). Held at 1e-9 so that a
    // return to that floor is caught.
    assert!(worst.0 < 1e-9 && worst.1 < 1e-9, "{worst:?}");

    // The tabulated geometry between its nodes (0.5 mm apart) against the exact solution.
    let ys: Vec<f64> = (-16..=16).map(|i| i as f64 * 5e-4).collect();
    let table = ContactTable::new(&ws, &ys).unwrap();
    assert_eq!(table.name(), "profiles");
    for y in [-6.3e-3, -1.25e-3, 0.4e-3, 3.75e-3, 7.1e-3] {
        let (p, e) = (
            table.evaluate(y, 0.0).unwrap(),
            exact.evaluate(y, 0.0).unwrap(),
        );
        for (a, b) in [(p.left, e.left), (p.right, e.right)] {
            assert!(
                (a.rolling_radius_m - b.rolling_radius_m).abs() < 1e-6,
                "y {y}"
            );
            assert!(
                (a.contact_angle_rad - b.contact_angle_rad).abs() < 1e-5,
                "y {y}"
            );
        }
        assert!((p.roll_rad - e.roll_rad).abs() < 1e-5, "y {y}");
    }
    // Outside the table: an error, not an extrapolation.
    assert!(table.evaluate(9e-3, 0.0).is_err());

    // A rail sampled too short (±30 mm, the touch near −32 mm at y = 2 mm) must refuse, not
    // report the profile's end as the contact.
    let short: Vec<(f64, f64)> = rail
        .iter()
        .copied()
        .filter(|p| p.0.abs() <= 0.030 + 1e-12)
        .collect();
    let ws_short = ProfileWheelset::new(
        Profile::new(&wheel).unwrap(),
        Profile::new(&short).unwrap(),
        r0,
        2.0 * (e0 - 0.070),
        -rp * s,
    );
    assert!(ws_short.contact_at(2e-3).is_none());
    assert!(ContactTable::new(&ws_short, &ys).is_err());
}

#[test]
fn s1002_on_60e1_table_reports_its_contact_jumps() {
    // S1002 on 60E1 at 1:40, gauge 1435, back-to-back 1360 (config defaults): the flange contact
    // must appear as a jump of the contact point between 5 and 7.5 mm of shift on the wheel the
    // wheelset moves toward (EN 15302 E2, a comparable pair, jumps at 6.7–6.8 mm), mirrored.
    let cfg = raildyn::config::load(None, &["track.rail_inclination_rad=\"1:40\"".into()]).unwrap();
    let table = raildyn::model::profile_table(&cfg).unwrap();
    let jumps = table.jumps();
    let flange = |wheel: &str, sign: f64| {
        jumps.iter().any(|j| {
            j.wheel == wheel
                && sign * j.y_from_m > 0.005
                && sign * j.y_to_m < 0.0075
                && j.position_to_m.min(j.position_from_m) < 0.725
        })
    };
    assert!(flange("left", 1.0) && flange("right", -1.0), "{jumps:?}");
    // And the table refuses a shift beyond its range instead of extrapolating.
    use raildyn::contact::ContactGeometry;
    assert!(table.evaluate(0.0125, 0.0).is_err());
    assert!(table.delta_r_m(0.0125).is_err());
    // Its Δr and its roll and height alone are `evaluate`'s numbers, to the bit (at every 0.01
    // mm and either side of each jump).
    let mut shifts: Vec<f64> = (-1000..=1000).map(|k| k as f64 * 1e-5).collect();
    shifts.extend(
        jumps
            .iter()
            .flat_map(|j| [j.y_from_m - 1e-9, j.y_to_m + 1e-9]),
    );
    for y in shifts {
        let full = table.evaluate(y, 0.0).unwrap();
        assert_eq!(table.delta_r_m(y).unwrap(), full.delta_r_m(), "{y}");
        assert_eq!(
            table.roll_and_height(y, 0.0).unwrap(),
            (full.roll_rad, full.centre_height_m),
            "{y}"
        );
    }

    // Each jump is located to 1 µm, and the table steps there instead of interpolating across:
    // 0.2 µm and 30 µm on either side of the tread jumps (0.23 and 5.0 mm) the table gives the
    // rows computed directly at those shifts to 3e-8 m (measured); a table smeared across the
    // jump would be off by the jump itself (0.5–10 mm of radius). At the flange root (6.27 mm)
    // the contact slides over S1002's 70° flank in a cascade of nearly equal touches: the
    // rows 0.05 mm apart there (plus those the jump location adds) interpolate it to 2.7e-5 m
    // in radius and 3.3e-3 rad in angle (measured).
    let ws = raildyn::model::profile_wheelset(&cfg).unwrap();
    let (mut tread, mut flange_root) = ((0.0f64, 0.0f64), (0.0f64, 0.0f64));
    for j in jumps {
        assert!(j.y_to_m - j.y_from_m <= 1e-6 + 1e-12, "{j:?}");
        assert!((j.position_to_m - j.position_from_m).abs() > 1e-4, "{j:?}");
        for y in [
            j.y_from_m - 2e-7,
            j.y_to_m + 2e-7,
            j.y_from_m - 3e-5,
            j.y_to_m + 3e-5,
        ] {
            let (t, d) = (table.evaluate(y, 0.0).unwrap(), ws.row(y).unwrap());
            let worst = if j.y_from_m.abs() < 6e-3 {
                &mut tread
            } else {
                &mut flange_root
            };
            for (a, b) in [(t.left, d.left.contact), (t.right, d.right.contact)] {
                worst.0 = worst.0.max((a.rolling_radius_m - b.rolling_radius_m).abs());
                worst.1 = worst
                    .1
                    .max((a.contact_angle_rad - b.contact_angle_rad).abs());
            }
        }
    }
    println!(
        "table at the tread jumps: radius within {:.1e} m, angle {:.1e} rad",
        tread.0, tread.1
    );
    println!(
        "at the flange root: radius within {:.1e} m, angle {:.1e} rad",
        flange_root.0, flange_root.1
    );
    assert!(tread.0 < 1e-7 && tread.1 < 1e-5, "{tread:?}");
    assert!(
        flange_root.0 < 1e-4 && flange_root.1 < 2e-2,
        "{flange_root:?}"
    );
}

/// Valid files to mutate: the benchmark files when present, plus small built-in samples.
fn fuzz_seeds() -> Vec<String> {
    let mut seeds = vec![
        "header.begin\n  type = 1\nheader.end\n  mirror.y = 1\n  units.len.f = 0.001\n  point.begin\n0 0\n1 0.1\n2 0.3\n3 0.6\n4 1.0\n  point.end\n".to_string(),
        "y z\n0 0\n1 -0.1\n2 -0.3\n3 -0.6\n4 -1\n".to_string(),
        "XYPoints=5\nXOffset=0\n0,0\n1,0.1\n2,0.3\n3,0.6\n4,1\n".to_string(),
    ];
    for name in ["MBench_S1002_v3.prw", "MBench_UIC60_v3.ban", "RUIC519A.dat"] {
        let t = data(name);
        seeds.push(t.lines().take(120).collect::<Vec<_>>().join("\n"));
    }
    seeds
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    /// Structured mutations of valid files (lines replaced, duplicated, swapped, cut; bytes that
    /// are numbers, signs, separators, flags, non-ASCII): the readers return Ok or Err, never
    /// panic, and what they accept evaluates without panicking.
    #[test]
    fn mutated_profile_files_never_panic(
        seed in 0usize..6,
        edits in proptest::collection::vec(
            (0usize..200, 0u8..4, "[-+0-9.eE ,;=\\tnaifNAIF°é]{0,24}"),
            1..6,
        ),
    ) {
        let seeds = fuzz_seeds();
        let mut lines: Vec<String> =
            seeds[seed % seeds.len()].lines().map(str::to_string).collect();
        for (at, kind, text) in edits {
            if lines.is_empty() {
                lines.push(text);
                continue;
            }
            let i = at % lines.len();
            match kind {
                0 => lines[i] = text,
                1 => {
                    let l = lines[i].clone();
                    lines.insert(i, l);
                }
                2 => {
                    let j = (i + 1) % lines.len();
                    lines.swap(i, j);
                }
                _ => {
                    let l = &lines[i];
                    let half = l.len() / 2;
                    let cut = (0..=half).rev().find(|&c| l.is_char_boundary(c)).unwrap_or(0);
                    lines[i] = format!("{}{text}", &l[..cut]);
                }
            }
        }
        let text = lines.join("\n");
        for p in [read::simpack(&text), read::miniprof(&text), read::plain(&text, 1e-3)]
            .into_iter()
            .flatten()
        {
            let (a, b) = p.range();
            for k in 0..=4 {
                let _ = p.eval(a + (b - a) * k as f64 / 4.0);
            }
        }
    }
}

#[test]
fn different_left_and_right_sides_mirror_into_each_other() {
    // Self-consistency (no external reference exists here): the wheelset with rail A on the left
    // and rail B on the right, shifted by y, is the mirror image of the one with B left and A
    // right shifted by −y — left and right swap, the roll changes sign. A: 60E1 at 1:20 with a
    // 0.5 mm smaller right wheel; B: 60E1 at 1:40. Tolerances are those of the minimum search on
    // nearly conformal treads (the touch point is located to ~1e-8 m there).
    let load = |left: &str, right: &str, r_right: Option<&str>| {
        let mut sets = vec![
            format!("track.rail_inclination_rad=\"{left}\""),
            format!("track.rail_inclination_right_rad=\"{right}\""),
        ];
        if let Some(r) = r_right {
            sets.push(format!("contact.rolling_radius_right_m={r}"));
        }
        raildyn::config::load(None, &sets).unwrap()
    };
    let a = raildyn::model::profile_wheelset(&load("1:20", "1:40", Some("0.4495"))).unwrap();
    // The mirror of A: B = 1:40 left, 1:20 right, and the smaller wheel on the left.
    let mut cb = load("1:40", "1:20", None);
    cb.wheelset.rolling_radius_m = 0.4495;
    cb.contact.rolling_radius_right_m = Some(0.45);
    let b = raildyn::model::profile_wheelset(&cb).unwrap();
    for y in [-4e-3, -1.3e-3, 0.0, 2.2e-3, 5.5e-3] {
        let (p, q) = (a.row(y).unwrap(), b.row(-y).unwrap());
        assert!((p.roll_rad + q.roll_rad).abs() < 1e-9, "y {y}");
        for (u, v) in [(p.left, q.right), (p.right, q.left)] {
            let (u, v) = (u.contact, v.contact);
            assert!(
                (u.rolling_radius_m - v.rolling_radius_m).abs() < 1e-9,
                "y {y}"
            );
            assert!(
                (u.contact_angle_rad - v.contact_angle_rad).abs() < 1e-6,
                "y {y}"
            );
            assert!(
                (u.lateral_position_m - v.lateral_position_m).abs() < 1e-7,
                "y {y}"
            );
        }
    }
    // And the asymmetric pair is not symmetric: at y = 0 the two radii differ.
    let c = a.row(0.0).unwrap();
    assert!((c.left.contact.rolling_radius_m - c.right.contact.rolling_radius_m).abs() > 1e-4);
}

#[test]
fn benchmark_files_are_placed_as_the_generated_profiles() {
    // SIMPACK's profiles have z down (the wheel file's z is the radius increase), MiniProf's
    // benchmark rail also y toward the gauge side: turned into raildyn's frames, the benchmark
    // wheel gives the generated S1002's contact (they differ by 1.6e-6 mm), and the benchmark
    // rail, in its .prr and .ban copies alike, the generated 60E1 at 1:40's (0.04 mm apart).
    let dir = common::data_path("profiles", "");
    let file = |name: &str| format!("{}", dir.join(name).display());
    let table = |sets: &[String]| {
        let mut all = vec![
            "contact.model=\"profiles\"".to_string(),
            "track.rail_inclination_rad=\"1:40\"".to_string(),
            "contact.profile_table_y_max_m=0.006".to_string(),
            "contact.profile_table_step_m=0.0005".to_string(),
        ];
        all.extend_from_slice(sets);
        raildyn::model::profile_table(&raildyn::config::load(None, &all).unwrap()).unwrap()
    };
    use raildyn::contact::ContactGeometry;
    let generated = table(&[]);
    let wheel = table(&[format!(
        "contact.wheel_profile={:?}",
        file("MBench_S1002_v3.prw")
    )]);
    let prr = table(&[format!(
        "contact.rail_profile={:?}",
        file("MBench_UIC60_v3.prr")
    )]);
    let ban = table(&[format!(
        "contact.rail_profile={:?}",
        file("MBench_UIC60_v3.ban")
    )]);
    let (mut dw, mut dr, mut db) = (0.0f64, 0.0f64, 0.0f64);
    for i in -10..=10 {
        let y = i as f64 * 5e-4;
        let g = generated.evaluate(y, 0.0).unwrap();
        let (w, p, b) = (
            wheel.evaluate(y, 0.0).unwrap(),
            prr.evaluate(y, 0.0).unwrap(),
            ban.evaluate(y, 0.0).unwrap(),
        );
        dw = dw.max((w.delta_r_m() - g.delta_r_m()).abs());
        dr = dr.max((p.delta_r_m() - g.delta_r_m()).abs());
        db = db.max((b.delta_r_m() - p.delta_r_m()).abs());
    }
    println!("Δr over ±5 mm: prw wheel {dw:.1e} m, prr rail {dr:.1e} m, ban vs prr {db:.1e} m");
    // Measured: 9.7e-9 m, 6.3e-5 m, 5.6e-17 m.
    assert!(dw < 5e-8, "{dw}");
    assert!(dr < 1e-4, "{dr}");
    assert!(db < 1e-12, "{db}");
}

#[test]
fn profiles_in_the_wrong_frame_are_refused() {
    let dir = common::data_path("profiles", "");
    let err = |key: &str, name: &str| {
        raildyn::config::load(
            None,
            &[
                "contact.model=\"profiles\"".into(),
                format!(
                    "contact.{key}={:?}",
                    format!("{}", dir.join(name).display())
                ),
            ],
        )
        .map(|c| {
            raildyn::model::profile_wheelset(&c)
                .unwrap_err()
                .to_string()
        })
        .unwrap()
    };
    // A wheel given as the rail, a rail given as the wheel.
    let e = err("rail_profile", "RUIC519A.dat");
    assert!(
        e.starts_with("contact.rail_profile: ") && e.contains("not a rail head"),
        "{e}"
    );
    let e = err("wheel_profile", "MBench_UIC60_v3.prr");
    assert!(
        e.starts_with("contact.wheel_profile: ") && e.contains("not a wheel"),
        "{e}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// The segmented table answers any shift with a contact or an error, never a panic or a
    /// NaN inside its range; smoothing any finite profile returns a profile or an error.
    #[test]
    fn table_and_smoothing_never_panic(
        y in prop_oneof![-0.02f64..0.02, Just(f64::NAN), Just(f64::INFINITY), Just(0.0)],
        yaw in -0.01f64..0.01,
        pts in proptest::collection::vec((-50.0f64..50.0, -30.0f64..30.0), 0..40),
        rms in prop_oneof![0.0f64..1e-3, Just(-1.0), Just(f64::NAN)],
    ) {
        use raildyn::contact::ContactGeometry;
        use std::sync::OnceLock;
        static TABLE: OnceLock<raildyn::contact::rigid_profile::wheelset::ContactTable> = OnceLock::new();
        let table = TABLE.get_or_init(|| {
            let c = raildyn::config::load(None, &["contact.model=\"profiles\"".into(), "track.rail_inclination_rad=\"1:40\"".into()]).unwrap();
            raildyn::model::profile_table(&c).unwrap()
        });
        if let Ok(c) = table.evaluate(y, yaw) {
            prop_assert!(c.left.rolling_radius_m.is_finite() && c.right.contact_angle_rad.is_finite());
        }
        let mut pts: Vec<(f64, f64)> = pts.into_iter().map(|(a, b)| (a * 1e-3, b * 1e-3)).collect();
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        pts.dedup_by(|a, b| a.0 == b.0);
        if let Ok(p) = raildyn::profile::Profile::new(&pts) {
            if let Ok(s) = p.smoothed(rms) {
                prop_assert_eq!(s.points().count(), p.points().count());
            }
        }
    }
}

#[test]
fn shipped_profiles_by_name_are_the_files() {
    // `contact.wheel_profile = "mbench-s1002"` is the file `data/profiles/MBench_S1002_v3.prw`
    // (and so for every name of `BUILT_IN_FILES`): the same profile, point for point.
    use raildyn::profile::source::{BUILT_IN_FILES, load};
    let files = [
        "MBench_S1002_v3.prw",
        "MBench_UIC60_v3.prr",
        "MBench_UIC60_v3.ban",
        "RUIC519A.dat",
        "RUIC519B.dat",
        "RUIC519H.dat",
        "RUIC519I.dat",
        "SUIC519A.dat",
    ];
    for ((name, _, _), file) in BUILT_IN_FILES.iter().zip(files) {
        let path = common::data_path("profiles", file);
        let by_name = load(name, 0.0).unwrap();
        let by_path = load(path.to_str().unwrap(), 0.0).unwrap();
        assert!(by_name.points().eq(by_path.points()), "{name}");
        assert!(load(&name.to_uppercase(), 0.0).is_ok());
    }
    // An unknown name says which names there are.
    let e = load("mbench-s1003", 0.0).unwrap_err();
    assert!(
        e.contains("not a built-in profile either (s1002, 60e1, mbench-s1002,"),
        "{e}"
    );
    // The shipped benchmark pair in a config.
    let c = raildyn::config::load(
        None,
        &[
            "contact.model=\"profiles\"".into(),
            "contact.wheel_profile=\"mbench-s1002\"".into(),
            "contact.rail_profile=\"mbench-uic60\"".into(),
        ],
    )
    .unwrap();
    assert!(raildyn::model::profile_table(&c).is_ok());
}
