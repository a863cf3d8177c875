//! The tabulated elastic contact (`contact.elastic_table`, docs/model.md §12.9) against the
//! direct strip search it tabulates. The reference is raildyn's own direct search
//! (`ElasticProfileContact::evaluate` by `Route::Direct`, itself validated against Hertz and
//! the rigid contact in `contact::elastic` and against CONTACT in `manchester_a22.rs`): these
//! tests check the table's interpolation, not the contact model.

use raildyn::config::load;
use raildyn::contact::ContactError;
use raildyn::contact::elastic::{
    ElasticProfileContact, ElasticScratch, Evaluation, Route, WheelPatches, WheelsetPose,
};
use raildyn::model::elastic_contact;

fn contact(inclination: &str, table: bool) -> ElasticProfileContact {
    let sets = [
        "contact.model=profiles".to_string(),
        format!("track.rail_inclination_rad=\"{inclination}\""),
        format!("contact.elastic_table={table}"),
    ];
    let c = load(None, &sets).unwrap_or_else(|e| panic!("{e}"));
    elastic_contact(&c).unwrap_or_else(|e| panic!("{e}"))
}

/// The pose `sink` below the rigid contact at `y`, rolled `dr` from the rigid roll.
fn pose(e: &ElasticProfileContact, y: f64, sink: f64, dr: f64) -> WheelsetPose {
    let r = e.wheelset().row(y).expect("rigid contact");
    WheelsetPose {
        y_m: y,
        z_m: r.centre_height_m - e.centre_height_m() - sink,
        roll_rad: r.roll_rad + dr,
        yaw_rad: 1e-3,
    }
}

/// The most loaded patch's contact angle and position on the wheel.
fn main_patch(p: &WheelPatches) -> (f64, f64) {
    p.iter()
        .max_by(|a, b| a.normal_force_n.total_cmp(&b.normal_force_n))
        .map_or((0.0, 0.0), |p| {
            (p.contact.contact_angle_rad, p.wheel_position_m)
        })
}

/// Over ±9 mm (steps that fall anywhere between the table's nodes), 10–100 µm below the rigid
/// contact, with the roll off the rigid one by up to 0.1 mrad (the elastic balances' rolls lie
/// within about 0.05 mrad of it), each wheel's normal force lies within 1.5 % of the direct
/// search's (of 5 kN where it carries less), its main patch's contact angle within 3 mrad and
/// its position on the wheel within 0.3 mm (measured at 1:40: 0.95 %, 1.9 mrad, 0.19 mm).
#[test]
fn the_table_agrees_with_the_direct_search() {
    for inclination in ["1:40", "1:20"] {
        let (direct, table) = (contact(inclination, false), contact(inclination, true));
        assert!(table.is_tabulated() && !direct.is_tabulated());
        let mut s = ElasticScratch::default();
        let (mut load, mut angle, mut position) = (0.0f64, 0.0f64, 0.0f64);
        for i in -122..=122 {
            let y = i as f64 * 7.37e-5;
            for sink in [1e-5, 4e-5, 1e-4] {
                for dr in [-1e-4, 0.0, 1e-4] {
                    let p = pose(&direct, y, sink, dr);
                    for sigma in [1.0, -1.0] {
                        // Poses the profiles do not describe (a wheel sunk to a profile's end)
                        // are the direct search's error, and the table's.
                        let Ok(a) = wheel(&direct, sigma, &p, &mut s) else {
                            assert!(wheel(&table, sigma, &p, &mut s).is_err());
                            continue;
                        };
                        let b = wheel(&table, sigma, &p, &mut s).unwrap();
                        let (na, nb) = (a.normal_force_n(), b.normal_force_n());
                        let e = (na - nb).abs() / na.max(5e3);
                        load = load.max(e);
                        if na > 5e3 {
                            let (x, z) = (main_patch(&a), main_patch(&b));
                            angle = angle.max((x.0 - z.0).abs());
                            position = position.max((x.1 - z.1).abs());
                        }
                    }
                }
            }
        }
        println!(
            "{inclination}: load {load:.2e}, angle {angle:.2e} rad, position {position:.2e} m"
        );
        assert!(load < 0.015, "{inclination}: load off by {load}");
        assert!(
            angle < 3e-3,
            "{inclination}: contact angle off by {angle} rad"
        );
        assert!(
            position < 3e-4,
            "{inclination}: position off by {position} m"
        );
    }
}

/// The table's load is continuous in y: 40 µm below the rigid contact, at 1 µm steps across its
/// nodes, the cells it defers to the direct search (the flange root's conformal stretch at
/// 6.0–6.4 mm) and the flange, its difference from the direct search (continuous,
/// `contact::elastic` tests) steps by less than 2e-3 of the stretch's largest load from one
/// step to the next: what is left of a jump where a cell hands over to the direct search
/// (measured 1.0e-4, 3.9e-4, 3.9e-4).
#[test]
fn the_table_is_continuous() {
    let (direct, table) = (contact("1:40", false), contact("1:40", true));
    let mut s = ElasticScratch::default();
    for (from, sigma) in [(-3e-4, 1.0), (5.9e-3, 1.0), (-6.6e-3, -1.0)] {
        let (mut top, mut worst, mut last) = (0.0f64, 0.0f64, None::<f64>);
        for i in 0..=600 {
            let p = pose(&table, from + i as f64 * 1e-6, 4e-5, 0.0);
            let a = wheel(&direct, sigma, &p, &mut s).unwrap().normal_force_n();
            let b = wheel(&table, sigma, &p, &mut s).unwrap().normal_force_n();
            top = top.max(a);
            if let Some(l) = last {
                worst = worst.max((b - a - l).abs());
            }
            last = Some(b - a);
        }
        println!(
            "from {from}: worst step of the difference {:.2e} of the load",
            worst / top
        );
        assert!(worst < 2e-3 * top, "from {from}: a step of {worst} N");
    }
}

/// The table's nodes are built on first use, and what they hold does not depend on the order:
/// a pose evaluated first gives the same bits as after a hundred others.
#[test]
fn the_table_does_not_depend_on_the_order_of_its_calls() {
    let (first, later) = (contact("1:40", true), contact("1:40", true));
    let mut s = ElasticScratch::default();
    let p = pose(&first, 3.21e-3, 5e-5, 2e-5);
    let a = wheel(&first, 1.0, &p, &mut s).unwrap();
    for i in 0..100 {
        let q = pose(&later, -5e-3 + i as f64 * 1.1e-4, 3e-5, 0.0);
        wheel(&later, 1.0, &q, &mut s).unwrap();
        wheel(&later, -1.0, &q, &mut s).unwrap();
    }
    assert_eq!(a, wheel(&later, 1.0, &p, &mut s).unwrap());
}

/// Away from the rigid roll (a wide gauge, a wheel unloading), where the table blends its roll
/// layers: 0.5–2.5 mrad off the rigid roll at 1:40, over ±6 mm, 10–40 µm deep, each wheel's
/// normal force within 1.5 % of the direct search's (of 5 kN where it carries less; measured
/// 0.76 %).
#[test]
fn the_table_holds_away_from_the_rigid_roll() {
    let (direct, table) = (contact("1:40", false), contact("1:40", true));
    let mut s = ElasticScratch::default();
    let mut load: f64 = 0.0;
    for dr in [-2.5e-3, -1.5e-3, -7e-4, 5e-4, 1.2e-3, 2.1e-3] {
        for i in -81..=81 {
            let y = i as f64 * 7.37e-5;
            for sink in [1e-5, 4e-5] {
                let p = pose(&direct, y, sink, dr);
                for sigma in [1.0, -1.0] {
                    let Ok(a) = wheel(&direct, sigma, &p, &mut s) else {
                        continue;
                    };
                    let b = wheel(&table, sigma, &p, &mut s).unwrap();
                    let (na, nb) = (a.normal_force_n(), b.normal_force_n());
                    load = load.max((na - nb).abs() / na.max(5e3));
                }
            }
        }
    }
    println!("load within {load:.2e}");
    assert!(load < 0.015, "load off by {load}");
}

/// Beyond its nodes (±25 mm of the profile's lateral position) and its roll layers the table
/// hands the pose to the direct search: the same result or the same error, no panic.
#[test]
fn beyond_the_table_the_direct_search_answers() {
    let (direct, table) = (contact("1:40", false), contact("1:40", true));
    let mut s = ElasticScratch::default();
    for y in [-0.04, -0.0251, -0.0249, 0.0249, 0.0251, 0.04] {
        for roll in [-0.02, 0.0, 0.006, 0.02] {
            for z in [-1e-3, -1e-4, 0.0, 1e-3] {
                let p = WheelsetPose {
                    y_m: y,
                    z_m: z,
                    roll_rad: roll,
                    yaw_rad: 0.0,
                };
                for sigma in [1.0, -1.0] {
                    let (a, b) = (
                        wheel(&direct, sigma, &p, &mut s),
                        wheel(&table, sigma, &p, &mut s),
                    );
                    assert_eq!(a.is_ok(), b.is_ok(), "y {y} roll {roll} z {z} σ {sigma}");
                }
            }
        }
    }
}

/// The determinism on any thread count with the table: the bifurcation runs share one
/// model's table, its nodes built by whichever thread needs them first; on one thread and on
/// two, from fresh models, the amplitudes are the same to the bit (S1002/60E1 1:40, Polach,
/// the bogie from 5 mm for 2 s at 56, 60 and 64 m/s).
#[test]
fn the_table_gives_the_same_runs_on_any_thread_count() {
    use raildyn::analysis::hunting::{self, RunSettings};
    use raildyn::vehicle::StabilityModel;
    let run = |threads: usize| {
        let sets = [
            "contact.model=profiles".to_string(),
            "creep.law=polach".to_string(),
        ];
        let model = raildyn::model::Model::new(load(None, &sets).unwrap()).unwrap();
        let settings = RunSettings::new(StabilityModel::Bogie, 5e-3, 2.0);
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| hunting::bifurcation(&model, &settings, &[56.0, 60.0, 64.0]).unwrap())
    };
    assert_eq!(run(1), run(2));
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
