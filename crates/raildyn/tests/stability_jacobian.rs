//! Issue 40 item 2: `contact.linearisation = "jacobian"` linearises the equations the time domain
//! integrates, on every geometry and with every creep law. With Hertz coefficients (the default)
//! the geometry's linearisation leaves out how the coefficients follow the pose and the load; the
//! outside check measured the paper's bogie's small-amplitude onset in raildyn's time domain at
//! 50.08 m/s and its growth at 55 m/s at 0.991 1/s, against 50.50 m/s and 0.914 1/s of the
//! geometry's linear model.

use raildyn::analysis::simulation::{WheelsetRun, simulate_system};
use raildyn::config::{Config, load};
use raildyn::model::Model;
use raildyn::numerics::ode::OdeOptions;
use raildyn::vehicle::StabilityModel;
use raildyn::vehicle::wheelset::dynamics::{WheelsetModel, WheelsetMotion};

mod common;

/// [`common::least_damped`] of the model `c` assembles.
fn least_damped(c: &Config, which: StabilityModel, speed: f64) -> (f64, f64) {
    common::least_damped(&Model::new(c.clone()).unwrap(), which, speed)
}

fn config(sets: &[&str]) -> Config {
    let mut all: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    all.push("contact.linearisation=jacobian".into());
    load(None, &all).unwrap_or_else(|e| panic!("{sets:?}: {e}"))
}

#[test]
fn the_jacobian_is_the_time_domain_s_linear_model_where_the_coefficients_follow_the_pose() {
    let jacobian = config(&[]);
    let geometry = load(None, &[]).unwrap();
    let crit = |c: &Config| {
        Model::new(c.clone())
            .unwrap()
            .stability_system(StabilityModel::Bogie)
            .unwrap()
            .critical_speed(1.0, 200.0, 400)
            .unwrap()
            .critical_speed_m_s
            .unwrap()
    };
    // The outside check's onset, 50.08 m/s, within 0.1 %; the geometry's 50.50 m/s beside it.
    let (vj, vg) = (crit(&jacobian), crit(&geometry));
    assert!((vj - 50.08).abs() < 0.05, "jacobian Vc {vj}");
    assert!((vg - 50.50).abs() < 0.01, "geometry Vc {vg}");
    // At 55 m/s the time domain's envelope from 0.1 mm (raildyn's own run) follows the
    // Jacobian's eigenvalue within 2 % and the outside check's 0.991 1/s within 1 %.
    let model = Model::new(jacobian.clone()).unwrap();
    let run = WheelsetRun {
        speed_m_s: 55.0,
        speed_to_m_s: None,
        duration_s: 4.0,
        initial_lateral_m: 1e-4,
        output_step_s: 0.005,
        options: OdeOptions::default(),
    };
    let h = simulate_system(&model, StabilityModel::Bogie, &run, &|_| {}).unwrap();
    let sigma = h.summary().envelope_rate_per_s.unwrap();
    let (re, _) = least_damped(&jacobian, StabilityModel::Bogie, 55.0);
    let (re_g, _) = least_damped(&geometry, StabilityModel::Bogie, 55.0);
    assert!(
        (re - sigma).abs() < 0.02 * sigma,
        "σ {sigma} vs eigenvalue {re}"
    );
    assert!((re - 0.991).abs() < 0.01, "{re}");
    assert!((re_g - 0.914).abs() < 0.005, "{re_g}");
}

/// The wheelset's linear matrices of `jacobian` against central differences of the time
/// domain's generalised forces at the centre (with the linearisation's steps, 5 µm and 0.1 mm/s:
/// about the static spin of a coned tread the saturating laws are not smooth, and at a fifth of
/// those steps Polach's lateral damping on the two arcs differs by 1 %), assembled here, to 1e-4
/// of each matrix's largest entry, on every geometry with every creep law (the cone with given
/// coefficients and the linear law, the others needing a Hertz ellipse): at 20 m/s, one of the two speeds the damping is taken at, with every law;
/// at 35 m/s, between them, with the linear law, whose damping is `C_c/V + V·C_g` exactly. The
/// saturating laws are not linear about the static spin of a coned tread (Polach's rule
/// `s_yC = η + φ·a`, the saturation's weight of the spin), so between the two speeds their
/// damping is the form's interpolation (2.6 % off at 35 m/s for Polach on the two arcs;
/// docs/model.md §13.6).
#[test]
// Matrix entries by row and column read as the matrices do.
#[allow(clippy::needless_range_loop)]
fn the_jacobian_linearisation_is_the_jacobian_on_every_geometry_and_law() {
    let geometries: [&[&str]; 5] = [
        &["contact.model=two-arc-linear"],
        &["contact.model=two-arc-exact"],
        &[
            "contact.model=conical",
            "creep.coefficients=given",
            "creep.f11_n=1e7",
            "creep.f22_n=9e6",
            "creep.f23_n_m=2e4",
            "creep.f33_n_m2=50",
        ],
        &["contact.model=profiles", "contact.normal=rigid"],
        &["contact.model=profiles"],
    ];
    let cases = [
        (
            20.0,
            &["linear", "polach", "shen-hedrick-elkins", "fastsim"][..],
        ),
        (35.0, &["linear"][..]),
    ];
    for (geometry, (speed, laws)) in geometries
        .iter()
        .flat_map(|g| cases.iter().map(move |c| (*g, *c)))
    {
        // The saturating laws need the Hertz ellipse the cone's knife edges lack.
        let cone = geometry.contains(&"contact.model=conical");
        for &law in laws.iter().filter(|&&l| !cone || l == "linear") {
            let law_set = format!("creep.law={law}");
            let mut sets = geometry.to_vec();
            sets.push(&law_set);
            let c = config(&sets);
            let model = Model::new(c.clone()).unwrap();
            let (lin, _) = model.elastic_linearisation().unwrap().unwrap();
            let bogie = model.bogie().unwrap();
            let w = WheelsetModel::of_bogie(&bogie, raildyn::model::wheelset_inertia(&c));
            let q = |m: WheelsetMotion| {
                w.equations(&m, speed, &mut Default::default())
                    .unwrap()
                    .force
            };
            let (hq, hv) = (5e-6, 1e-4);
            let mut fd = [[0.0; 4]; 2];
            for k in 0..4 {
                let at = |s: f64| {
                    let d = s * if k < 2 { hq } else { hv };
                    q(WheelsetMotion {
                        y_m: if k == 0 { d } else { 0.0 },
                        yaw_rad: if k == 1 { d } else { 0.0 },
                        y_velocity_m_s: if k == 2 { d } else { 0.0 },
                        yaw_rate_rad_s: if k == 3 { d } else { 0.0 },
                    })
                };
                let (p, n) = (at(1.0), at(-1.0));
                let h = if k < 2 { hq } else { hv };
                for r in 0..2 {
                    fd[r][k] = -(p[r] - n[r]) / (2.0 * h);
                }
            }
            let damping =
                |r: usize, k: usize| lin.creep_damping[r][k] / speed + speed * lin.gyroscopic[r][k];
            let scale = |col0: usize| {
                (0..2)
                    .flat_map(|r| (0..2).map(move |k| (r, k)))
                    .fold(0.0f64, |m, (r, k)| m.max(fd[r][k + col0].abs()))
            };
            let (sk, sd) = (scale(0), scale(2));
            for r in 0..2 {
                for k in 0..2 {
                    let what = format!("{sets:?} [{r}][{k}]");
                    assert!(
                        (lin.stiffness[r][k] - fd[r][k]).abs() <= 1e-4 * sk,
                        "{what}: K {} vs {}",
                        lin.stiffness[r][k],
                        fd[r][k]
                    );
                    assert!(
                        (damping(r, k) - fd[r][k + 2]).abs() <= 1e-4 * sd,
                        "{what}: D {} vs {}",
                        damping(r, k),
                        fd[r][k + 2]
                    );
                }
            }
        }
    }
}
