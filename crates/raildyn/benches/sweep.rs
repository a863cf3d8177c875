//! The per-case cost of a sweep against the solve it wraps (issue 11): a 10 000-case curving
//! sweep over the curve radius — conical contact, given creep coefficients — on one thread
//! (`Sweep::rows`), and one in-process solve of the same model. Target: the per-case time at
//! most 1.5 × the solve. A 10 000-case sweep over the conicity (the geometry rebuilt per case)
//! shows the cost of a parameter the geometry depends on.
//!
//! Run: `cargo bench -p raildyn --bench sweep`. Figures go in docs/PERFORMANCE.md.

use divan::{Bencher, black_box};
use raildyn::analysis::curving;
use raildyn::config::{Config, Param, ParamValue};
use raildyn::model::Model;
use raildyn::study::sweep::{Analysis, Grid, Sweep, parse_parameter};

fn main() {
    divan::main();
}

/// The paper's bogie on the textbook cone (γe = 0.2) with given coefficients of the order of
/// Hertz's at the centred wheel (f11 9 MN, f22 8 MN, f23 15 kN·m, f33 300 N·m²), 500 m, 20 m/s.
fn config() -> Config {
    let changes: [(Param, ParamValue); 7] = [
        (Param::ContactModel, "conical".into()),
        (Param::CreepCoefficients, "given".into()),
        (Param::CreepF11N, 9e6.into()),
        (Param::CreepF22N, 8e6.into()),
        (Param::CreepF23NM, 1.5e4.into()),
        (Param::CreepF33NM2, 300.0.into()),
        (Param::TrackCurveRadiusM, 500.0.into()),
    ];
    Config::default().with_all(changes).unwrap()
}

fn sweep_of(specs: &[&str]) -> Sweep {
    let grid = Grid {
        parameters: specs.iter().map(|s| parse_parameter(s).unwrap()).collect(),
    };
    let fields: Vec<String> = Analysis::Curve
        .default_fields()
        .iter()
        .map(|s| s.to_string())
        .collect();
    Sweep::new(config(), grid, Analysis::Curve, &fields).unwrap()
}

/// One cold solve, the model built beforehand.
#[divan::bench]
fn one_solve(b: Bencher) {
    let m = Model::new(config()).unwrap();
    let bogie = m.bogie().unwrap();
    let case = m.curve_case();
    b.bench(|| curving::solve(&bogie, black_box(&case), None).unwrap());
}

/// The sweep's 10 000 radii solved cold in-process on one prebuilt model: the solves alone.
#[divan::bench(sample_count = 10)]
fn solves_10000_radii(b: Bencher) {
    let m = Model::new(config()).unwrap();
    let bogie = m.bogie().unwrap();
    let base = m.curve_case();
    b.bench(|| {
        let mut sum = 0.0;
        for i in 0..10_000 {
            let case = curving::CurveCase {
                radius_m: 200.0 + i as f64,
                ..base
            };
            sum += curving::solve(&bogie, &case, None).unwrap().residual;
        }
        sum
    });
}

/// One case of a sweep: config, validation, model, solve (warm along the radius), fields.
/// Divided by 10 000 for the per-case time.
#[divan::bench(sample_count = 10)]
fn sweep_10000_radii(b: Bencher) {
    let s = sweep_of(&["track.curve_radius_m=200:10199:1"]);
    assert_eq!(s.len(), 10_000);
    b.bench(|| s.rows(0..s.len()));
}

/// The same radii with every case solved cold (a one-value parameter varies fastest, so no
/// case has a neighbour to start from): the overhead of a case over its solve.
#[divan::bench(sample_count = 10)]
fn sweep_10000_radii_cold(b: Bencher) {
    let s = sweep_of(&["track.curve_radius_m=200:10199:1", "operation.speed_m_s=20"]);
    assert_eq!(s.len(), 10_000);
    b.bench(|| s.rows(0..s.len()));
}

/// The same over the conicity (the cone rebuilt per case).
#[divan::bench(sample_count = 10)]
fn sweep_10000_conicities(b: Bencher) {
    let s = sweep_of(&["contact.equivalent_conicity=0.05:0.149995:0.00001"]);
    b.bench(|| s.rows(0..s.len()));
}
