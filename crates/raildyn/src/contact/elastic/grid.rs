//! Where the elastic contact's strip points lie along a wheel (docs/model.md §12.2): every
//! [`STRIP_M`] where the profiles are curved, [`MAX_STEPS`] times further apart where both are
//! smooth enough that the cubic Hermite interpolant of the gap between two points stays
//! within [`GRID_TOLERANCE_M`] of it.
//!
//! Between two points the elastic contact takes the gap `g(S) = z_w(S) − z_r(u(S))` as the cubic
//! through its values and slopes there. Its error is the sum of the wheel's and the rail's own
//! (the map from S to the rail's u is affine up to the roll's small product with the wheel's
//! height), so a stretch of wheel takes a longer step where the wheel's Hermite cubic over it and
//! the rail's over every stretch the wheel can lie on stay within the tolerance: the rail's
//! stretches under the wheel's for lateral shifts up to [`PARTNER_WINDOW_M`] either way. The
//! steps of the rail's curvature (where its arcs meet) move with the pose: the strips split an
//! interval there at run time (`elastic::strips`), so the rail's test splits its stretches there
//! too. The points are a subset of the fixed [`STRIP_M`] grid: fixed along the wheel, so that
//! the contact stays continuous in the pose.

use super::interval::hermite;
pub use super::strips::STRIP_M;
use crate::profile::Profile;

/// The longest interval between two strip points, in steps of [`STRIP_M`]: 2, 0.4 mm. Longer
/// steps pass the test on S1002/60E1's tread (up to 1 mm) and kept curving as accurate, but the
/// elastic linearisation of the wide, nearly conformal centred patch moved with them: the
/// bogie's elastic Vc by up to 0.1 m/s, the 17-DOF vehicle's eigenvalue at 62 m/s 5–11 % away
/// from its time domain's decay (docs/model.md §12.2; raildyn's choice).
pub const MAX_STEPS: usize = 2;

/// The largest error of the gap's cubic Hermite interpolant between two strip points that a
/// longer step may bring, m: 10 nm. At the steps of the rail's curvature the uniform 0.2 mm
/// grid's cubic (no split there) was off by about `Δκ·h²/32`: 12 nm where 60E1's R300 meets its
/// R80 and 80 nm where the R80 meets the R13 of the gauge corner; the penetrations under load are
/// 50–100 µm (raildyn's choice).
pub const GRID_TOLERANCE_M: f64 = 1e-8;

/// How far the wheel may shift laterally on its rail while a stretch of it can touch, m: the
/// rail's stretches that far either side of the wheel stretch's partner at the centred pose
/// must pass the test too. 8 mm: beyond the flange contact at 6–7 mm the flange carries the
/// wheel (raildyn's choice).
pub const PARTNER_WINDOW_M: f64 = 8e-3;

/// Interior samples of the error test.
const SAMPLES: usize = 8;

/// The largest deviation of the cubic Hermite interpolant over `[a, a + w]` (through the values
/// and slopes of `profile` at the ends) from `profile`, at [`SAMPLES`] interior points;
/// infinite where the stretch leaves the profile.
fn hermite_error(profile: &Profile, a: f64, w: f64) -> f64 {
    let at = |x: f64| profile.derivatives(x).map(|d| (d.0, d.1));
    let (Some((z0, d0)), Some((z1, d1))) = (at(a), at(a + w)) else {
        return f64::INFINITY;
    };
    (1..=SAMPLES)
        .map(|i| {
            let t = i as f64 / (SAMPLES + 1) as f64;
            let cubic = hermite(z0, d0 * w, z1, d1 * w, t);
            at(a + t * w).map_or(f64::INFINITY, |(z, _)| (z - cubic).abs())
        })
        .fold(0.0, f64::max)
}

/// The longest step (in [`STRIP_M`], 1 to [`MAX_STEPS`]) from each point of the rail's own
/// [`STRIP_M`] grid (from the start of its range) that passes the test, its stretches split at
/// the steps `junctions` of its curvature.
fn rail_steps(rail: &Profile, junctions: &[(f64, f64)]) -> Vec<usize> {
    let (lo, hi) = rail.range();
    let n = ((hi - lo) / STRIP_M) as usize;
    let passes = |u: f64, w: f64| {
        let mut a = u;
        for &(uj, _) in junctions.iter().filter(|j| j.0 > u && j.0 < u + w) {
            if hermite_error(rail, a, uj - a) > GRID_TOLERANCE_M {
                return false;
            }
            a = uj;
        }
        hermite_error(rail, a, u + w - a) <= GRID_TOLERANCE_M
    };
    (0..n)
        .map(|j| {
            let u = lo + j as f64 * STRIP_M;
            (2..=MAX_STEPS)
                .rev()
                .find(|&m| passes(u, m as f64 * STRIP_M))
                .unwrap_or(1)
        })
        .collect()
}

/// The strip points of a wheel as indices k of the [`STRIP_M`] grid (`S = k·STRIP_M`) from
/// `first` to `last`: `wheel` on `rail`, the rail's local u of the wheel's `S = 0` at the
/// centred pose `offset`, the rail's curvature steps `junctions`.
pub(super) fn points(
    wheel: &Profile,
    rail: &Profile,
    offset: f64,
    junctions: &[(f64, f64)],
    (first, last): (i64, i64),
) -> Vec<i64> {
    let steps = rail_steps(rail, junctions);
    let lo = rail.range().0;
    // The rail's longest step over the stretches under wheel stretch [s, s + w].
    let rail_allows = |s: f64, w: f64| {
        let a = ((s + offset - PARTNER_WINDOW_M - lo) / STRIP_M).floor();
        let b = ((s + w + offset + PARTNER_WINDOW_M - lo) / STRIP_M).ceil();
        // Beyond the rail's ends the wheel touches nothing (`as` takes a negative to 0).
        let (a, b) = (a as usize, (b as usize).min(steps.len()));
        steps[a.min(b)..b]
            .iter()
            .copied()
            .min()
            .unwrap_or(MAX_STEPS)
    };
    let mut out = vec![first];
    let mut k = first;
    while k < last {
        let s = k as f64 * STRIP_M;
        let m = (2..=MAX_STEPS)
            .rev()
            .find(|&m| {
                let w = m as f64 * STRIP_M;
                k + m as i64 <= last
                    && hermite_error(wheel, s, w) <= GRID_TOLERANCE_M
                    && rail_allows(s, w) >= m
            })
            .unwrap_or(1);
        k += m as i64;
        out.push(k);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::elastic::interval::Interval;
    use crate::contact::elastic::strips::{ElasticScratch, WheelPose, WheelStrips};
    use crate::contact::elastic::tests_support::{s1002_on_60e1_1_40, steel};

    /// The left wheel's pose at roll 0 with the rail coordinate under S = 0 at `u0` and the
    /// wheel sunk to `height` (raw centre height).
    fn pose(
        u0: f64,
        height: f64,
        ws: &crate::contact::rigid_profile::wheelset::ProfileWheelset,
    ) -> WheelPose {
        WheelPose {
            sigma: 1.0,
            base: u0 - ws.e_w,
            sin_roll: 0.0,
            cos_roll: 1.0,
            height,
            reduction: 1.0,
        }
    }

    /// The points lie on the 0.2 mm grid, 0.2 or 0.4 mm apart, both present on S1002/60E1
    /// (raildyn's own grid, 2026-12-17: the flange and its root fine, the middle of the tread
    /// coarse), and fewer than the uniform grid's.
    #[test]
    fn the_points_are_a_subset_of_the_fine_grid() {
        let e = s1002_on_60e1_1_40();
        let strips = WheelStrips::new(e.wheelset(), 1.0);
        let (a, b) = e.wheelset().side(1.0).wheel.range();
        let uniform = ((b / STRIP_M).floor() - (a / STRIP_M).ceil()) as usize + 1;
        assert!(strips.len() < uniform, "{} of {uniform}", strips.len());
        let mut widths = [0usize; 2];
        for k in 0..strips.len() - 1 {
            let k_grid = strips.s(k) / STRIP_M;
            assert!((k_grid - k_grid.round()).abs() < 1e-6, "{}", strips.s(k));
            let m = (strips.width(k) / STRIP_M).round() as usize;
            assert!((1..=MAX_STEPS).contains(&m), "{}", strips.width(k));
            widths[m - 1] += 1;
        }
        assert!(widths[0] > 0 && widths[1] > 0, "{widths:?}");
    }

    /// The grid's promise at real poses: on every interval of 0.4 mm, in each part between the
    /// rail's curvature steps, the cubic Hermite interpolant of the interpenetration lies
    /// within the wheel's and the rail's tolerance (2 × [`GRID_TOLERANCE_M`]) of the gap
    /// itself (`WheelStrips::h_at`), at lateral shifts up to [`PARTNER_WINDOW_M`] either way.
    #[test]
    fn the_cubic_between_coarse_points_follows_the_gap() {
        let e = s1002_on_60e1_1_40();
        let ws = e.wheelset();
        let strips = WheelStrips::new(ws, 1.0);
        let u_centre = ws.e_w - ws.side(1.0).y_rail;
        let mut checked = 0;
        for shift_mm in [-8.0, -5.0, -2.0, 0.0, 2.0, 5.0, 8.0] {
            let p = pose(u_centre + shift_mm * 1e-3, 0.0, ws);
            let pts: Vec<_> = (0..strips.len()).map(|k| strips.point(ws, &p, k)).collect();
            for k in 0..strips.len() - 1 {
                if strips.width(k) < 1.5 * STRIP_M || pts[k].h.is_nan() || pts[k + 1].h.is_nan() {
                    continue;
                }
                strips
                    .parts(ws, &p, k, &pts[k], &pts[k + 1], |a, b, s0, w| {
                        let iv = Interval::new(a, b, w);
                        for t in [0.25, 0.5, 0.75] {
                            let exact = strips.h_at(ws, &p, s0 + t * w).unwrap();
                            assert!(
                                (iv.h(t) - exact).abs() <= 2.0 * GRID_TOLERANCE_M,
                                "shift {shift_mm} mm, S {:.4} mm: {} against {exact}",
                                (s0 + t * w) * 1e3,
                                iv.h(t)
                            );
                            checked += 1;
                        }
                    })
                    .unwrap();
            }
        }
        assert!(checked > 1000, "{checked}");
    }

    /// Continuity where a step of the rail's curvature crosses a strip point (the interval
    /// split there shrinks to nothing): the wheel's load changes across it as it does over a
    /// shift a thousand times longer, scaled (Lipschitz), on the centred wide patch of
    /// S1002/60E1 1:40 over one of 60E1's curvature steps under it.
    #[test]
    fn a_curvature_step_crossing_a_point_leaves_the_load_continuous() {
        let e = s1002_on_60e1_1_40();
        let ws = e.wheelset();
        let strips = WheelStrips::new(ws, 1.0);
        let stiffness = steel();
        let side = ws.side(1.0);
        let row = ws.row(0.0).unwrap();
        let u_centre = ws.e_w - side.y_rail;
        let height = row.centre_height_m - 4e-5;
        let mut st = ElasticScratch::default();
        strips
            .evaluate(ws, &stiffness, &pose(u_centre, height, ws), &mut st)
            .unwrap();
        // A step of the rail's curvature under the centred patch, away from its edges.
        let inside = |s: f64| {
            st.pieces
                .iter()
                .any(|p| p.from < s - 1e-3 && p.to > s + 1e-3)
        };
        let (uj, _) = *side
            .rail
            .curvature_steps()
            .iter()
            .find(|j| inside(j.0 - u_centre))
            .expect("a step under the centred patch");
        // The strip point nearest it, then the pose that puts that point on the step exactly
        // (roll 0: u = u0 + S).
        let k = (0..strips.len())
            .min_by(|&a, &b| {
                let d = |k: usize| (u_centre + strips.s(k) - uj).abs();
                d(a).total_cmp(&d(b))
            })
            .unwrap();
        let u0 = uj - strips.s(k);
        let sk = strips.s(k);
        // The load and whether a patch covers the point on the step.
        let mut load = |du: f64| {
            strips
                .evaluate(ws, &stiffness, &pose(u0 + du, height, ws), &mut st)
                .unwrap();
            let covered = st
                .pieces
                .iter()
                .any(|p| p.from < sk - 1e-3 && p.to > sk + 1e-3);
            (st.pieces.iter().map(|p| p.int.load).sum::<f64>(), covered)
        };
        let (n, covered) = load(0.0);
        assert!(n > 1e3 && covered, "{n} N, S {sk}");
        let mut change = |d: f64| (load(d).0 - load(-d).0).abs();
        let (small, large) = (change(1e-9), change(1e-6));
        assert!(
            small <= 2.0 * large * 1e-3 + 1e-9 * n,
            "{small} N over 2 nm against {large} N over 2 µm"
        );
    }
}
