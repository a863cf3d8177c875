//! Fuzzing the readers of user files (issue 14 item 13): the config loader, the profile readers
//! (SIMPACK, MiniProf, plain) and the Δr reader, each fed real files (the defaults, the shipped
//! profiles, EN 15302's Δr tables) mutated at random — bytes flipped, inserted, deleted, lines
//! doubled or cut, numbers replaced by edge values. Every input must give a value or an error:
//! no panic, and nothing non-finite in what is accepted.
//!
//! CI runs `RAILDYN_FUZZ_CASES` cases per reader (default 300); a local campaign sets it to
//! 1,000,000 (`RAILDYN_FUZZ_CASES=1000000 cargo test --release -p raildyn --test fuzz`).

use proptest::prelude::*;
use raildyn::contact::conicity::{ConicityMethod, DeltaR};

mod common;

fn cases() -> u32 {
    std::env::var("RAILDYN_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(300)
}

/// One mutation of a text's bytes.
#[derive(Debug, Clone)]
enum Mutation {
    Flip(usize, u8),
    Insert(usize, Vec<u8>),
    Delete(usize, usize),
    Truncate(usize),
    DoubleLine(usize),
    Number(usize, &'static str),
}

const EDGE_NUMBERS: [&str; 14] = [
    "nan",
    "inf",
    "-inf",
    "1e309",
    "-1e309",
    "1e300",
    "-0",
    "0",
    "1e-320",
    "4.9e-324",
    "",
    "-",
    "99999999999999999999",
    "1:0",
];

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), any::<u8>()).prop_map(|(p, b)| Mutation::Flip(p, b)),
        (any::<usize>(), proptest::collection::vec(any::<u8>(), 1..8))
            .prop_map(|(p, b)| Mutation::Insert(p, b)),
        (any::<usize>(), 1usize..200).prop_map(|(p, n)| Mutation::Delete(p, n)),
        any::<usize>().prop_map(Mutation::Truncate),
        any::<usize>().prop_map(Mutation::DoubleLine),
        (any::<usize>(), 0..EDGE_NUMBERS.len())
            .prop_map(|(p, k)| Mutation::Number(p, EDGE_NUMBERS[k])),
    ]
}

/// `text` with the mutations applied, as the UTF-8 text a reader gets.
fn mutated(text: &str, mutations: &[Mutation]) -> String {
    let mut b = text.as_bytes().to_vec();
    for m in mutations {
        let n = b.len().max(1);
        match m {
            Mutation::Flip(p, x) => {
                if !b.is_empty() {
                    b[p % n] ^= x;
                }
            }
            Mutation::Insert(p, x) => {
                let at = p % (b.len() + 1);
                b.splice(at..at, x.iter().copied());
            }
            Mutation::Delete(p, k) => {
                let at = p % n;
                let end = (at + k).min(b.len());
                if at < end {
                    b.drain(at..end);
                }
            }
            Mutation::Truncate(p) => b.truncate(p % n),
            Mutation::DoubleLine(p) => {
                let s = String::from_utf8_lossy(&b).into_owned();
                let lines: Vec<&str> = s.lines().collect();
                if !lines.is_empty() {
                    let k = p % lines.len();
                    let mut out: Vec<&str> = lines[..=k].to_vec();
                    out.extend_from_slice(&lines[k..]);
                    b = out.join("\n").into_bytes();
                }
            }
            Mutation::Number(p, v) => {
                // Replace the number token starting nearest to p.
                let s = String::from_utf8_lossy(&b).into_owned();
                let bytes = s.as_bytes();
                let start = (p % n).min(bytes.len());
                if let Some(off) = bytes[start..].iter().position(|c| c.is_ascii_digit()) {
                    let a = start + off;
                    let e = bytes[a..]
                        .iter()
                        .position(|c| {
                            !(c.is_ascii_digit() || *c == b'.' || *c == b'e' || *c == b'-')
                        })
                        .map_or(bytes.len(), |q| a + q);
                    let mut out = s[..a].to_string();
                    out.push_str(v);
                    out.push_str(&s[e..]);
                    b = out.into_bytes();
                }
            }
        }
    }
    String::from_utf8_lossy(&b).into_owned()
}

fn mutations() -> impl Strategy<Value = Vec<Mutation>> {
    proptest::collection::vec(mutation(), 1..4)
}

fn default_config_text() -> String {
    toml::to_string(&raildyn::config::Config::default()).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn the_config_loader_gives_a_config_or_an_error(m in mutations(), profiles in any::<bool>()) {
        let mut seed = default_config_text();
        if profiles {
            seed = seed.replace("two-arc-linear", "profiles").replace("rail_inclination_rad = 0.0", "rail_inclination_rad = \"1:40\"");
        }
        let text = mutated(&seed, &m);
        match raildyn::config::load(Some(&text), &[]) {
            Ok(c) => {
                // What is accepted is valid, and its every number finite.
                prop_assert!(c.validate().is_ok());
                for &p in raildyn::config::Param::ALL {
                    if let Some(toml::Value::Float(x)) = p.get(&c) {
                        prop_assert!(x.is_finite(), "{} = {x}", p.key());
                    }
                }
            }
            Err(e) => prop_assert!(!e.to_string().is_empty()),
        }
    }

    #[test]
    fn the_profile_readers_give_a_profile_or_an_error(
        m in mutations(),
        which in 0usize..4,
    ) {
        let (file, ext) = [
            ("MBench_S1002_v3.prw", "prw"),
            ("MBench_UIC60_v3.prr", "prr"),
            ("MBench_UIC60_v3.ban", "ban"),
            ("RUIC519A.dat", "dat"),
        ][which];
        let text = mutated(&common::data("profiles", file), &m);
        if let Ok(p) = raildyn::profile::source::parse(&text, ext, 1e-3) {
            prop_assert!(p.points().all(|(y, z)| y.is_finite() && z.is_finite()));
            let (lo, hi) = p.range();
            for k in 0..=20 {
                let y = lo + (hi - lo) * k as f64 / 20.0;
                if let Some((z, dz, ddz)) = p.eval(y) {
                    prop_assert!(z.is_finite() && dz.is_finite() && ddz.is_finite(), "{y}: {z} {dz} {ddz}");
                }
            }
        }
    }

    #[test]
    fn the_delta_r_reader_gives_a_table_or_an_error(m in mutations(), case in 1usize..5) {
        let text = mutated(&common::data("en15302", &format!("E{case}_delta_r.csv")), &m);
        if let Ok(d) = DeltaR::parse(&text, 1e-3) {
            prop_assert!(d.centre_m().is_finite());
            for a in [1e-3, 3e-3, 6e-3] {
                for method in [ConicityMethod::Integration, ConicityMethod::Harmonic, ConicityMethod::Regression] {
                    if let Some(g) = d.equivalent_conicity(a, method) {
                        prop_assert!(g.is_finite(), "{method:?} at {a}: {g}");
                    }
                }
            }
        }
    }
}
