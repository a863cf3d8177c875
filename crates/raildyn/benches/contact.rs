//! Contact-geometry costs: one exact two-arc evaluation (target < 1 µs) and a 201-point table.
//!
//! Run: `cargo bench -p raildyn --bench contact`. Figures go in docs/PERFORMANCE.md.

use divan::{Bencher, black_box};
use raildyn::contact::elastic::{
    ElasticProfileContact, ElasticScratch, Evaluation, Route, WheelPatches, WheelsetPose,
};
use raildyn::contact::{
    ContactError, ContactGeometry, TwoArc, TwoArcExact, TwoArcLinear, contact_table, symmetric_grid,
};

fn main() {
    divan::main();
}

/// The paper's default pair (γe = 0.2, δ'0 = 0.025 + 1:40).
fn pair() -> TwoArc {
    TwoArc::from_conicity(0.45, 0.75, 0.3, 0.025 + (1.0f64 / 40.0).atan(), 0.2).unwrap()
}

#[divan::bench(args = [(0.0, 0.0), (3e-3, 0.0), (3e-3, 2e-3), (8e-3, 5e-3)])]
fn exact_evaluation(b: Bencher, (y, yaw): (f64, f64)) {
    let g = TwoArcExact::new(pair());
    b.bench(|| g.evaluate(black_box(y), black_box(yaw)).unwrap());
}

#[divan::bench]
fn linear_evaluation(b: Bencher) {
    let g = TwoArcLinear::new(pair());
    b.bench(|| g.evaluate(black_box(3e-3), black_box(2e-3)).unwrap());
}

#[divan::bench(args = [0.0, 2e-3])]
fn exact_table_201_points(b: Bencher, yaw: f64) {
    let g = TwoArcExact::new(pair());
    // ±10 mm at 0.1 mm: 201 points.
    let ys = symmetric_grid(0.010, 0.0001).unwrap();
    assert_eq!(ys.len(), 201);
    b.bench(|| contact_table(&g, black_box(&ys), yaw).unwrap());
}

/// Issue 3: the profile contact table with roll, S1002 on 60E1 at 1:40 (1435/1360), 201 shifts
/// (±10 mm at 0.1 mm). Target < 5 ms.
#[divan::bench(sample_count = 20)]
fn profile_table_201_shifts(b: Bencher) {
    use raildyn::contact::rigid_profile::wheelset::ContactTable;
    let cfg = raildyn::config::load(None, &["track.rail_inclination_rad=\"1:40\"".into()]).unwrap();
    let ws = raildyn::model::profile_wheelset(&cfg).unwrap();
    let ys = symmetric_grid(0.010, 0.0001).unwrap();
    assert_eq!(ys.len(), 201);
    b.bench(|| ContactTable::new(&ws, black_box(&ys)).unwrap());
}

/// Issue 12: the elastic multi-point contact's direct search, one wheel, S1002 on 60E1 at 1:40,
/// tread only (y = 0) and tread + flange (y = −6.5 mm, two patches). Target ≤ 20 µs.
#[divan::bench(args = [0.0, -6.5e-3])]
fn elastic_wheel_direct(b: Bencher, y: f64) {
    use raildyn::contact::elastic::WheelsetPose;
    let cfg = raildyn::config::load(
        None,
        &[
            "contact.model=profiles".into(),
            "track.rail_inclination_rad=\"1:40\"".into(),
            "contact.elastic_table=false".into(),
        ],
    )
    .unwrap();
    let m = raildyn::model::Model::new(cfg).unwrap();
    let e = m.elastic().unwrap();
    let pose = WheelsetPose {
        y_m: y,
        z_m: -8e-5,
        roll_rad: 0.0,
        yaw_rad: 0.0,
    };
    let mut scratch = raildyn::contact::elastic::ElasticScratch::default();
    b.bench_local(|| wheel(e, 1.0, black_box(&pose), &mut scratch).unwrap());
}

/// Issue 12: the elastic contact of one wheel from its table (`contact.elastic_table`), S1002
/// on 60E1 at 1:40, 40 µm below the rigid contact at its roll: the tread (y = 0, 3 mm) and the
/// flange (y = −7 mm); `table = false` is the direct search at the same poses. Target ≤ 1 µs.
#[divan::bench(args = [(0.0, true), (0.0, false), (3e-3, true), (3e-3, false), (-7e-3, true), (-7e-3, false)])]
fn elastic_wheel_table(b: Bencher, (y, table): (f64, bool)) {
    use raildyn::contact::elastic::WheelsetPose;
    let cfg = raildyn::config::load(
        None,
        &[
            "contact.model=profiles".into(),
            "track.rail_inclination_rad=\"1:40\"".into(),
            format!("contact.elastic_table={table}"),
        ],
    )
    .unwrap();
    let m = raildyn::model::Model::new(cfg).unwrap();
    let e = m.elastic().unwrap();
    let r = e.wheelset().row(y).unwrap();
    let pose = WheelsetPose {
        y_m: y,
        z_m: r.centre_height_m - e.centre_height_m() - 4e-5,
        roll_rad: r.roll_rad,
        yaw_rad: 1e-3,
    };
    let mut scratch = raildyn::contact::elastic::ElasticScratch::default();
    // The nodes the pose needs, built before the timing.
    wheel(e, 1.0, &pose, &mut scratch).unwrap();
    wheel(e, -1.0, &pose, &mut scratch).unwrap();
    b.bench_local(|| wheel(e, -1.0, black_box(&pose), &mut scratch).unwrap());
}

/// Issue 14 item 2: EN 15302 Annex B for 56 amplitudes (1.0–6.5 mm by 0.1 mm) on the Annex E
/// Δr tables E1–E4 (target ≤ 0.2 ms each, E4 no slower than E1).
#[divan::bench(args = ["E1", "E2", "E3", "E4"])]
fn conicity_56_amplitudes(b: Bencher, case: &str) {
    use raildyn::contact::conicity::{ConicityMethod, DeltaR};
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("data/en15302")
        .join(format!("{case}_delta_r.csv"));
    let text = std::fs::read_to_string(path).unwrap();
    let pts: Vec<(f64, f64)> = text
        .lines()
        .skip(1)
        .filter_map(|l| {
            let (a, b) = l.split_once(',')?;
            Some((
                a.trim().parse::<f64>().ok()? * 1e-3,
                b.trim().parse::<f64>().ok()? * 1e-3,
            ))
        })
        .collect();
    let d = DeltaR::new(&pts).unwrap();
    let amps: Vec<f64> = (10..66).map(|i| i as f64 * 1e-4).collect();
    b.bench(|| {
        amps.iter()
            .map(|&a| {
                d.equivalent_conicity(black_box(a), ConicityMethod::Integration)
                    .unwrap_or(0.0)
            })
            .sum::<f64>()
    });
}

/// Wheel `sigma`'s patches at `pose` (the contact's one evaluation, for one wheel).
fn wheel(
    e: &ElasticProfileContact,
    sigma: f64,
    pose: &WheelsetPose,
    scratch: &mut ElasticScratch,
) -> Result<WheelPatches, ContactError> {
    let mut out = [WheelPatches::NONE; 2];
    let how = Evaluation::one(sigma, Route::Table);
    e.evaluate(pose, &how, scratch, &mut out)?;
    Ok(out[usize::from(sigma < 0.0)])
}
