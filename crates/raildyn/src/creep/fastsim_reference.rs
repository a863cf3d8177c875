//! FASTSIM's scalar march, one strip after another, kept as the reference the vectorised march
//! must reproduce, and the property test.
use super::*;
use crate::creep::{CreepCoefficients, kalker_coefficients};
use proptest::prelude::*;

/// The scalar march, one strip after another, kept as the reference the vectorised one must
/// reproduce.
fn reference(law: &Fastsim, i: &CreepInput) -> CreepForces {
    let (a, b, n) = (i.a_m, i.b_m, i.normal_load_n);
    let c = &i.coefficients;
    // Inverse flexibilities 1/L1, 1/L2, 1/L3 (zero coefficient: no traction from it).
    let mut k1 = 3.0 * c.f11_n / (8.0 * a * a * b);
    let mut k2 = 3.0 * c.f22_n / (8.0 * a * a * b);
    let mut k3 = 4.0 * c.f23_n_m / (PI * a * a * a * b);
    if law.flexibility == Flexibility::Blended {
        (k1, k2, k3) = blended(k1, k2, k3, i);
    }
    // Where along its step the spin's x is taken: CONTACT a sixth of a cell toward the
    // leading edge (its `facphi`), the strips the middle of the step.
    let spin_offset = match law.layout {
        GridLayout::Contact => 1.0 / 6.0,
        GridLayout::Strips => 0.5,
    };
    let (rx, ry, rphi) = (i.xi * k1, i.eta * k2, i.phi_per_m * k3);
    let (y0, dy) = law.strips(b);
    // Normalise the bound on the grid so that full sliding gives exactly μN.
    let mut shape_sum = 0.0;
    for j in 0..law.ny {
        let y = y0 + (j as f64 + 0.5) * dy;
        let ey = 1.0 - (y / b) * (y / b);
        if ey <= 0.0 {
            continue;
        }
        let (x0, _, dx, cells) = law.row(a, ey);
        let mut row_sum = 0.0;
        for k in 0..cells {
            let xc = x0 - k as f64 * dx;
            row_sum += law.bound_shape((ey - (xc / a) * (xc / a)).max(0.0));
        }
        shape_sum += row_sum * dx * dy;
    }
    if shape_sum <= 0.0 {
        return CreepForces::default();
    }
    let g0 = i.friction * n / shape_sum;
    let (mut fx, mut fy, mut mz) = (0.0, 0.0, 0.0);
    for j in 0..law.ny {
        let y = y0 + (j as f64 + 0.5) * dy;
        let ey = 1.0 - (y / b) * (y / b);
        if ey <= 0.0 {
            continue;
        }
        let (x0, first_step, dx, cells) = law.row(a, ey);
        let rate_x = rx - rphi * y;
        let (mut px, mut py) = (0.0f64, 0.0f64);
        let (mut sx, mut sy, mut sm) = (0.0, 0.0, 0.0);
        for k in 0..cells {
            let xc = x0 - k as f64 * dx;
            let step = if k == 0 { first_step } else { dx };
            let xm = xc + spin_offset * step;
            px -= rate_x * step;
            py -= (ry + rphi * xm) * step;
            let g = g0 * law.bound_shape((ey - (xc / a) * (xc / a)).max(0.0));
            let p2 = px * px + py * py;
            if p2 > g * g {
                let scale = g / p2.sqrt();
                px *= scale;
                py *= scale;
            }
            sx += px;
            sy += py;
            sm += xc * py - y * px;
        }
        let area = dx * dy;
        fx += sx * area;
        fy += sy * area;
        mz += sm * area;
    }
    CreepForces {
        fx_n: fx,
        fy_n: fy,
        mz_n_m: mz,
    }
}

fn input(xi: f64, eta: f64, phi: f64, a: f64, b: f64, mu: f64) -> CreepInput {
    let k = kalker_coefficients(a / b, 0.28).unwrap();
    CreepInput {
        xi,
        eta,
        phi_per_m: phi,
        normal_load_n: 80e3,
        a_m: a,
        b_m: b,
        friction: mu,
        coefficients: CreepCoefficients::from_kalker(a, b, 82e9, &k).unwrap(),
        speed_m_s: 30.0,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]
    /// Issue 14 item 4: the vectorised march gives the scalar one's forces to 1e-12 of the
    /// saturation force μN, every layout, bound, flexibility and grid, adhesion to full slip.
    #[test]
    fn the_vectorised_march_is_the_scalar_one(
        xi in -5e-3f64..5e-3, eta in -5e-3f64..5e-3, phi in -2.0f64..2.0,
        a in 2e-3f64..12e-3, ratio in 0.2f64..5.0, mu in 0.1f64..0.6,
        nx in 1usize..60, ny in 1usize..70,
        elliptic in any::<bool>(), contact in any::<bool>(), blended in any::<bool>(),
    ) {
        let i = input(xi, eta, phi, a, a / ratio, mu);
        let bound = if elliptic { TractionBound::Elliptic } else { TractionBound::Parabolic };
        let layout = if contact { GridLayout::Contact } else { GridLayout::Strips };
        let flexibility = if blended { Flexibility::Blended } else { Flexibility::Constant };
        let law = Fastsim::new(nx, ny, bound, layout).unwrap().with_flexibility(flexibility);
        let (got, want) = (law.forces(&i), reference(&law, &i));
        let scale = mu * 80e3;
        prop_assert!((got.fx_n - want.fx_n).abs() <= 1e-12 * scale, "{got:?} {want:?}");
        prop_assert!((got.fy_n - want.fy_n).abs() <= 1e-12 * scale, "{got:?} {want:?}");
        prop_assert!((got.mz_n_m - want.mz_n_m).abs() <= 1e-12 * scale * a, "{got:?} {want:?}");
    }
}
