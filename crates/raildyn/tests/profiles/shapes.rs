//! The profiles themselves: S1002 and 60E1 against their definitions and the benchmark files, the
//! readers against malformed input.

use super::*;

#[test]
fn s1002_check_values() {
    // profiles.md: F(0) = 0, F(60) = −2.63568, F(−70) = 9.51926, F(−55) = 28.000.
    for (s, f) in [
        (0.0, 0.0),
        (60.0, -2.63568),
        (-70.0, 9.51926),
        (-55.0, 28.000),
    ] {
        let got = s1002::radius_increase_mm(s).unwrap();
        assert!((got - f).abs() < 5e-5, "F({s}) = {got}");
    }
    assert!(s1002::radius_increase_mm(61.0).is_none());
}

#[test]
fn s1002_matches_the_benchmark_file() {
    // profiles.md: against MBench_S1002_v3.prw (S = −y_file, F = +z_file) the largest deviation
    // over its 399 points is 1.6e-6 mm; the issue asks 1e-4 mm.
    let text = data("MBench_S1002_v3.prw");
    let p = read::simpack(&text).unwrap();
    let mut worst: f64 = 0.0;
    let mut n = 0;
    // The file is mirrored in y (mirror.y = 1) and reversed; after the reader applies the flags,
    // its y is S.
    for (y, z) in p.points() {
        let (s, f) = (y * 1e3, z * 1e3);
        if let Some(g) = s1002::radius_increase_mm(s) {
            worst = worst.max((g - f).abs());
            n += 1;
        }
    }
    println!("S1002: {n} points, worst deviation {worst:.2e} mm");
    assert_eq!(n, p.points().count());
    assert!(worst < 1e-4);
}

#[test]
fn uic60_arcs_and_cant() {
    // profiles.md: c2 = (7.50053, 80.12790), c3 = (23.01603, 14.94915); R3 ends at
    // (36.000, 14.304); at 1:40 the top lies 7.497 mm field-side of the centreline.
    let [_, c2, c3] = uic60::centres();
    assert!((c2.0 - 7.50053).abs() < 1e-5 && (c2.1 - 80.12790).abs() < 1e-5);
    assert!((c3.0 - 23.01603).abs() < 1e-5 && (c3.1 - 14.94915).abs() < 1e-5);
    assert!((uic60::depth_mm(36.0).unwrap() - 14.304).abs() < 1e-3);
    let beta = (1.0f64 / 40.0).atan();
    let (sb, cb) = beta.sin_cos();
    // The new top is where the canted slope vanishes: y_top on the uncanted arc R1 with
    // sin φ = sin β, i.e. y = 300·sin β; its canted lateral position relative to the centreline.
    let y_top = 300.0 * sb;
    let z_top = uic60::depth_mm(y_top).unwrap();
    let lateral = y_top * cb + z_top * sb;
    assert!((lateral - 7.497).abs() < 1e-3, "{lateral}");
}

#[test]
fn uic60_at_1_40_matches_the_benchmark_file() {
    // profiles.md: against MBench_UIC60_v3.prr (canted 1:40; y < 0 gauge side, z down, origin at
    // the top) the largest deviation is 0.040 mm; the issue asks 0.05 mm over the head.
    let text = data("MBench_UIC60_v3.prr");
    let file = read::simpack(&text).unwrap();
    let ours = Profile::new(
        &uic60::head_points_mm((1.0f64 / 40.0).atan(), 0.05)
            .iter()
            .map(|(y, z)| (y * 1e-3, z * 1e-3))
            .collect::<Vec<_>>(),
    )
    .unwrap();
    let (a, b) = ours.range();
    let mut worst: f64 = 0.0;
    let mut n = 0;
    for (y, z) in file.points() {
        if y > a && y < b && z < 0.0143 {
            // Distance normal to the profile: on the steep gauge corner a vertical difference
            // overstates it by √(1 + z'²).
            let (zo, dz, _) = ours.eval(y).unwrap();
            worst = worst.max((zo - z).abs() / (1.0 + dz * dz).sqrt());
            n += 1;
        }
    }
    println!(
        "60E1 at 1:40: {n} points on the head, worst normal deviation {:.4} mm",
        worst * 1e3
    );
    assert!(n > 100);
    assert!(worst < 0.05e-3, "{worst}");
    // The MiniProf copy of the same rail reads to the same points.
    let ban = data("MBench_UIC60_v3.ban");
    let m = read::miniprof(&ban).unwrap();
    assert!(m.points().count() > 400);
}

#[test]
fn readers_refuse_bad_files_with_the_line() {
    let simpack = |pts: &str| {
        format!(
            "header.begin\n  type = 1\nheader.end\n  mirror.y = 0\n  point.begin\n{pts}  point.end\n"
        )
    };
    assert_eq!(
        read::simpack(&simpack("0 0\n1 nan\n"))
            .unwrap_err()
            .to_string(),
        "line 7: a coordinate is not finite"
    );
    assert_eq!(
        read::simpack(&simpack("0 0\n1 1\n2 x\n"))
            .unwrap_err()
            .to_string(),
        "line 8: expected two numbers y z, found \"2 x\""
    );
    assert_eq!(
        read::simpack(&simpack("0 0\n")).unwrap_err().to_string(),
        "a profile needs at least 4 points, got 1"
    );
    assert_eq!(
        read::simpack(&simpack("0 0\n1 1\n3 0\n2 1\n"))
            .unwrap_err()
            .to_string(),
        "point 3: y = 0.002 m breaks the monotone order of y (a duplicate or a fold)"
    );
    assert_eq!(
        read::simpack("  mirror.y = 2\n  point.begin\n0 0\n  point.end\n")
            .unwrap_err()
            .to_string(),
        "line 1: mirror.y = 2: expected 0 or 1"
    );
    assert!(
        read::simpack("nothing here\n")
            .unwrap_err()
            .to_string()
            .ends_with("no point.begin … point.end block")
    );
    assert_eq!(
        read::miniprof("XYPoints=5\n0 0\n1 1\n2 2\n3 3\n")
            .unwrap_err()
            .to_string(),
        "line 5: XYPoints = 5 but 4 points follow"
    );
    assert!(matches!(
        read::plain("y z\n0 0\n1 1\n", 1e-3),
        Err(read::ReadError::Profile(ProfileError::TooFew(2)))
    ));
    // Flags: mirror.y and inversion.
    let p = read::simpack("  mirror.y = 1\n  inversion = 1\n  units.len.f = 1000\n  point.begin\n0 0\n1 0.5\n2 2\n3 4.5\n  point.end\n").unwrap();
    let first = p.points().next().unwrap();
    assert_eq!(first, (-0.003, 0.0045));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn readers_never_panic(text in "\\PC{0,400}") {
        let _ = read::simpack(&text);
        let _ = read::miniprof(&text);
        let _ = read::plain(&text, 1e-3);
        let wrapped = format!("point.begin\n{text}\npoint.end\n");
        let _ = read::simpack(&wrapped);
    }
}
