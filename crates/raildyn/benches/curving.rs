//! Steady curving: one solve (two-arc linear geometry, linear Kalker) and a 1000-point Rc sweep
//! with warm starts. Targets (issue 5): under 20 µs per solve, under 20 ms for the sweep.
//!
//! Run: `cargo bench -p raildyn --bench curving`. Figures go in docs/PERFORMANCE.md.

use divan::{Bencher, black_box};
use raildyn::analysis::curving::CurveCase;
use raildyn::config::{Config, load};

fn main() {
    divan::main();
}

fn config(given: bool) -> Config {
    let mut sets = vec!["track.curve_radius_m=500".to_string()];
    if given {
        for s in [
            "creep.coefficients=given",
            "creep.f11_n=9e6",
            "creep.f22_n=8e6",
            "creep.f23_n_m=1.5e4",
            "creep.f33_n_m2=300",
        ] {
            sets.push(s.to_string());
        }
    }
    load(None, &sets).unwrap()
}

#[divan::bench(args = [false, true])]
fn one_solve(b: Bencher, given_coefficients: bool) {
    let c = config(given_coefficients);
    let m = raildyn::model::Model::new(c.clone())
        .unwrap()
        .bogie()
        .unwrap();
    let case = raildyn::model::curve_case(&c);
    b.bench(|| raildyn::analysis::curving::solve(&m, black_box(&case), None).unwrap());
}

#[divan::bench(args = [false, true], sample_count = 10)]
fn radius_sweep_1000(b: Bencher, given_coefficients: bool) {
    let c = config(given_coefficients);
    let m = raildyn::model::Model::new(c.clone())
        .unwrap()
        .bogie()
        .unwrap();
    let radii: Vec<f64> = (0..1000).map(|i| 200.0 + 2.8 * i as f64).collect();
    b.bench(|| {
        let mut warm = None;
        let mut sum = 0.0;
        for &r in &radii {
            let res = raildyn::analysis::curving::solve(
                &m,
                &CurveCase {
                    radius_m: r,
                    ..raildyn::model::curve_case(&c)
                },
                warm.as_ref(),
            )
            .unwrap();
            sum += res.wheelsets[0].lateral_m;
            warm = Some(res.state);
        }
        sum
    });
}

/// Issue 12: one solve on S1002/60E1 at 1:40 with the elastic multi-point contact (cold), at
/// 2000 m (tread), 300 m (the leading wheelset on its flange root, below raildyn's flange flag
/// of 0.5 rad) and 250, 200, 150 m (flange contact). Target ≤ 200 µs with flange contact.
#[divan::bench(args = [2000.0, 300.0, 250.0, 200.0, 150.0], sample_count = 20)]
fn one_solve_elastic_profiles(b: Bencher, radius_m: f64) {
    let c = load(
        None,
        &[
            "contact.model=profiles".into(),
            "track.rail_inclination_rad=\"1:40\"".into(),
            format!("track.curve_radius_m={radius_m}"),
        ],
    )
    .unwrap();
    let m = raildyn::model::Model::new(c.clone())
        .unwrap()
        .bogie()
        .unwrap();
    let case = raildyn::model::curve_case(&c);
    b.bench(|| raildyn::analysis::curving::solve(&m, black_box(&case), None).unwrap());
}
