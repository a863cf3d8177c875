//! A profile named in a config or on the command line: a built-in (`s1002`, `60e1`) or a file
//! (SIMPACK `.prw`/`.prr`, MiniProf `.ban`, otherwise two columns `y z` in mm), turned into
//! raildyn's frames:
//!
//! - wheel: the UIC 519 frame, S from the tape circle toward the field side, z up
//!   (`r = r0 − z`);
//! - rail: its inclined local frame, s from the top toward the field side, z up.
//!
//! SIMPACK profiles have z pointing down (after their `mirror`/`inversion` flags the benchmark
//! wheel `MBench_S1002_v3.prw` has y = S and z = the radius increase, the rail
//! `MBench_UIC60_v3.prr` y toward the field side and z down from the top): z is negated. The
//! MiniProf rail `MBench_UIC60_v3.ban` is the same rail with y toward the gauge side and z down:
//! both are negated. Plain two-column files are taken in raildyn's frames (as the UIC 519
//! reference files `RUIC519*.dat`, `SUIC519A.dat` are). Whatever the source, the result is
//! checked for the orientation a wheel or a rail must have ([`check_wheel`], [`check_rail`]), so a
//! file in another convention is refused rather than contacted upside down.

use super::{Profile, read, track};
use std::path::Path;

/// The profile files that ship with raildyn (`crates/raildyn/data/profiles`, each with its
/// source and licence in `data/README.md`), by the name a config gives them: `(name, extension,
/// text)`. Like any file they are taken as they are (a rail already in its inclined frame).
pub const BUILT_IN_FILES: [(&str, &str, &str); 8] = [
    (
        "mbench-s1002",
        "prw",
        include_str!("../../data/profiles/MBench_S1002_v3.prw"),
    ),
    (
        "mbench-uic60",
        "prr",
        include_str!("../../data/profiles/MBench_UIC60_v3.prr"),
    ),
    (
        "mbench-uic60-ban",
        "ban",
        include_str!("../../data/profiles/MBench_UIC60_v3.ban"),
    ),
    (
        "uic519-a",
        "dat",
        include_str!("../../data/profiles/RUIC519A.dat"),
    ),
    (
        "uic519-b",
        "dat",
        include_str!("../../data/profiles/RUIC519B.dat"),
    ),
    (
        "uic519-h",
        "dat",
        include_str!("../../data/profiles/RUIC519H.dat"),
    ),
    (
        "uic519-i",
        "dat",
        include_str!("../../data/profiles/RUIC519I.dat"),
    ),
    (
        "uic519-rail-a",
        "dat",
        include_str!("../../data/profiles/SUIC519A.dat"),
    ),
];

/// The names `load` knows besides file paths, for messages and help.
pub fn built_in_names() -> Vec<&'static str> {
    let mut names = vec!["s1002", "60e1"];
    names.extend(BUILT_IN_FILES.iter().map(|f| f.0));
    names
}

/// Loads the profile `spec`: a generated built-in (`s1002`, `60e1` inclined by `beta`, rad), a
/// shipped file by its name ([`BUILT_IN_FILES`]), or a file path (taken as it is, a rail already
/// in its inclined local frame). Errors name the file and line.
pub fn load(spec: &str, beta: f64) -> Result<Profile, String> {
    let lower = spec.to_lowercase();
    if let Some((name, ext, text)) = BUILT_IN_FILES.iter().find(|f| f.0 == lower) {
        return parse(text, ext, 1e-3).map_err(|e| format!("{name}: {e}"));
    }
    match lower.as_str() {
        "s1002" => track::s1002_profile().map_err(|e| format!("s1002: {e}")),
        "60e1" | "uic60" => track::uic60_profile(beta).map_err(|e| format!("60e1: {e}")),
        _ => {
            let path = Path::new(spec);
            if !path.exists() {
                return Err(format!(
                    "{}: no such file; it is not a built-in profile either ({})",
                    path.display(),
                    built_in_names().join(", ")
                ));
            }
            let text = crate::text_file::read(path)?;
            let ext = path
                .extension()
                .and_then(|e| e.to_str())
                .unwrap_or("")
                .to_lowercase();
            parse(&text, &ext, 1e-3).map_err(|e| crate::text_file::located(path, &e))
        }
    }
}

/// A profile file's text read by its (lower-case) extension — `prw`/`prr` SIMPACK, `ban`
/// MiniProf, anything else two columns in units of `metres_per_unit` — and turned into
/// raildyn's frames (module documentation: SIMPACK's z negated, the MiniProf rail's y and z).
pub fn parse(
    text: &str,
    extension: &str,
    metres_per_unit: f64,
) -> Result<Profile, read::ReadError> {
    let (profile, sy, sz) = match extension {
        "prw" | "prr" => (read::simpack(text)?, 1.0, -1.0),
        "ban" => (read::miniprof(text)?, -1.0, -1.0),
        _ => return read::plain(text, metres_per_unit),
    };
    let pts: Vec<(f64, f64)> = profile.points().map(|(y, z)| (sy * y, sz * z)).collect();
    Ok(Profile::new(&pts)?)
}

/// Checks that `p` is a wheel in the UIC 519 frame: the flange tip (its deepest point, the
/// largest radius, z most negative) lies on the flange side, S < 0, inside the profile (the
/// flange back beyond it), at least 10 mm below the tape circle (S1002's flange is 28 mm deep,
/// worn flanges some 25 mm).
pub fn check_wheel(p: &Profile) -> Result<(), String> {
    let (deep_s, deep_z) = p.points().fold(
        (0.0, f64::INFINITY),
        |m, (s, z)| if z < m.1 { (s, z) } else { m },
    );
    let (high_s, high_z) =
        p.points().fold(
            (0.0, f64::NEG_INFINITY),
            |m, (s, z)| if z > m.1 { (s, z) } else { m },
        );
    let (a, b) = p.range();
    // The flange tip inside the profile (the flange back rises again beyond it), or, for a
    // profile cut at the flange tip, the highest point at the field side's end (the tread falls
    // toward the chamfer, S1002's to z = +2.6 mm at S = 60 mm): a rail head has its deepest
    // point at an end and its highest inside.
    if deep_z < -0.010 && deep_s < 0.0 && (deep_s > a + 0.001 || high_s > b - 0.005) {
        return Ok(());
    }
    Err(format!(
        "this is not a wheel in raildyn's frame (S from the tape circle toward the field side, z \
         up, the flange tip at S < 0 and z < −10 mm, the tread falling toward the field side): \
         its lowest point is z = {} mm at S = {} mm, its highest z = {} mm at S = {} mm{}",
        mm(deep_z),
        mm(deep_s),
        mm(high_z),
        mm(high_s),
        if high_z > 0.010 {
            " (z down? negate it)"
        } else if deep_z < -0.010 && deep_s > 0.0 {
            " (mirrored? negate S)"
        } else if deep_s <= a + 0.001 {
            " (the lowest point is the profile's end: a rail head?)"
        } else {
            ""
        }
    ))
}

/// Checks that `p` is a rail head with z up: its highest point inside, the gauge side's end
/// (s < 0) at least 5 mm below it (the gauge point lies 14 mm down) and the field side's end
/// below it too (a profile may stop on the crown's field side).
pub fn check_rail(p: &Profile) -> Result<(), String> {
    let (top_s, top_z) =
        p.points().fold(
            (0.0, f64::NEG_INFINITY),
            |m, (s, z)| if z > m.1 { (s, z) } else { m },
        );
    let (a, b) = p.range();
    let end = |s: f64| p.eval(s).map_or(f64::NAN, |e| e.0);
    if top_z - end(a) >= 0.005 && top_z - end(b) >= 0.0005 {
        return Ok(());
    }
    let low_z = p.points().fold(f64::INFINITY, |m, (_, z)| m.min(z));
    Err(format!(
        "this is not a rail head with z up (its top inside, the gauge side's end at least 5 mm lower, the field side's lower too): the \
         highest point z = {} mm lies at s = {} mm of {} … {} mm{}",
        mm(top_z),
        mm(top_s),
        mm(a),
        mm(b),
        if low_z < top_z - 0.005 && (end(a) > low_z + 0.005 || end(b) > low_z + 0.005) {
            " (z down, or a wheel profile?)"
        } else {
            ""
        }
    ))
}

/// A length in mm to 0.1 mm, without the sign of a negative zero.
fn mm(v: f64) -> String {
    let s = format!("{:.1}", v * 1e3);
    if s == "-0.0" { "0.0".into() } else { s }
}
