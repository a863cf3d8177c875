//! The cost of a described vehicle against its number of wheelsets (issue 33): trains of 1–4
//! two-axle wagons (2, 4, 6, 8 wheelsets: the `two-axle-wagon` preset's body, wheelsets and
//! suspension, each wagon 14 m behind the one before it, coupled by a soft stage), 5 s on
//! straight track at 30 m/s from y(0) = 1 mm (the two arcs, linear law, Dormand–Prince; the step
//! sequence is the same for every length, so the time per wheelset is the cost per wheelset),
//! and the whole train's steady curving at 1 000 m.
//!
//! Run: `cargo bench -p raildyn --bench vehicle_scaling`. Figures go in docs/PERFORMANCE.md.

use divan::{Bencher, black_box};
use raildyn::analysis::curving::solve_vehicle;
use raildyn::analysis::simulation::{WheelsetRun, simulate_system};
use raildyn::config::{Config, Layer, load_layers};
use raildyn::model::Model;
use raildyn::vehicle::StabilityModel;
use std::fmt::Write as _;

fn main() {
    divan::main();
}

/// The wagon's body, wheelsets and stages (data/vehicles/two-axle-wagon.toml), `wagons` times.
fn train(wagons: usize) -> String {
    let mut t = String::new();
    for k in 0..wagons {
        let x = -14.0 * k as f64;
        let _ = write!(
            t,
            "[[body]]\nname = \"wagon{k}\"\nmass_kg = 37600.0\nroll_inertia_kg_m2 = 45900.0\npitch_inertia_kg_m2 = 398700.0\nyaw_inertia_kg_m2 = 405500.0\nposition_m = {x}\ncentre_of_gravity_height_m = 1.6\n\n"
        );
        for (j, dx) in [4.5, -4.5].into_iter().enumerate() {
            let w = format!("wheelset{}", 2 * k + j);
            let at = x + dx;
            let _ = write!(
                t,
                "[[wheelset]]\nname = \"{w}\"\nposition_m = {at}\nbody = \"wagon{k}\"\nmass_kg = 1200.0\nroll_inertia_kg_m2 = 700.0\nspin_inertia_kg_m2 = 120.0\nyaw_inertia_kg_m2 = 700.0\nload_kg = 20000.0\nrolling_radius_m = 0.46\n\n[[element]]\nkind = \"stage\"\nname = \"suspension{w}\"\nbetween = [\"wagon{k}\", \"{w}\"]\nposition_m = {at}\nheight_m = 0.46\nhalf_lateral_spacing_m = 1.0\nlongitudinal_stiffness_n_m = 1.5e6\nlateral_stiffness_n_m = 0.5e6\nvertical_stiffness_n_m = 1.2e6\nlongitudinal_damping_n_s_m = 0.0\nlateral_damping_n_s_m = 1.0e4\nvertical_damping_n_s_m = 2.0e4\n\n"
            );
        }
        if k > 0 {
            let _ = write!(
                t,
                "[[element]]\nkind = \"stage\"\nname = \"coupler{k}\"\nbetween = [\"wagon{}\", \"wagon{k}\"]\nposition_m = {}\nheight_m = 1.0\nhalf_lateral_spacing_m = 0.5\nlongitudinal_stiffness_n_m = 1.0e6\nlateral_stiffness_n_m = 1.0e5\nvertical_stiffness_n_m = 1.0e6\nlongitudinal_damping_n_s_m = 0.0\nlateral_damping_n_s_m = 1.0e4\nvertical_damping_n_s_m = 0.0\n\n",
                k - 1,
                x + 7.0
            );
        }
    }
    t
}

fn model(wagons: usize, sets: &[&str]) -> Model {
    let text = train(wagons);
    let mut layers = vec![Layer::Vehicle {
        name: Some("train"),
        text: &text,
    }];
    layers.extend(sets.iter().map(|s| Layer::Set(s)));
    Model::new(load_layers(&Config::default(), &layers).unwrap()).unwrap()
}

#[divan::bench(args = [1, 2, 3, 4], sample_count = 5)]
fn time_domain_5s(b: Bencher, wagons: usize) {
    let m = model(wagons, &[]);
    let run = WheelsetRun {
        speed_m_s: 30.0,
        speed_to_m_s: None,
        duration_s: 5.0,
        initial_lateral_m: 1e-3,
        output_step_s: 0.01,
        options: Default::default(),
    };
    b.bench(|| simulate_system(&m, StabilityModel::Vehicle, black_box(&run), &|_| {}).unwrap());
}

#[divan::bench(args = [1, 2, 3, 4], sample_count = 20)]
fn curving_1000_m(b: Bencher, wagons: usize) {
    let m = model(wagons, &["track.curve_radius_m=1000"]);
    let case = m.curve_case();
    b.bench(|| solve_vehicle(&m, StabilityModel::Vehicle, black_box(&case)).unwrap());
}
