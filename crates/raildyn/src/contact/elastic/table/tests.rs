//! Tests of the elastic contact's table against the direct search (docs/model.md §12.9).

use super::*;
use crate::contact::elastic::ElasticProfileContact;
use crate::contact::elastic::tests_support::{s1002_on_60e1_1_40, steel};

/// The left wheel of S1002 on 60E1 at 1:40 (steel, no penetration reduction): what a
/// table's context borrows.
struct LeftWheel {
    contact: ElasticProfileContact,
    strips: WheelStrips,
    stiffness: StripStiffness,
}

impl LeftWheel {
    fn new() -> Self {
        let contact = s1002_on_60e1_1_40();
        let strips = WheelStrips::new(contact.wheelset(), 1.0);
        Self {
            contact,
            strips,
            stiffness: steel(),
        }
    }

    fn context(&self) -> Context<'_> {
        Context {
            ws: self.contact.wheelset(),
            strips: &self.strips,
            stiffness: &self.stiffness,
            reduction: 1.0,
        }
    }
}

/// The table's pieces in `st` carry the load of the direct search at `pose` within the
/// cell check's own tolerance ([`CELL_LOAD_TOLERANCE`] and 20 N, raildyn's choice);
/// `what` names the pose.
fn assert_load_agrees(cx: &Context<'_>, pose: &WheelPose, st: &mut ElasticScratch, what: &str) {
    let sum = |st: &ElasticScratch| st.pieces.iter().map(|p| p.int.load).sum::<f64>();
    let lt = sum(st);
    cx.strips.evaluate(cx.ws, cx.stiffness, pose, st).unwrap();
    let ld = sum(st);
    assert!(
        (lt - ld).abs() <= CELL_LOAD_TOLERANCE * ld + 20.0,
        "{what}: {lt} N against {ld} N"
    );
}

/// The split cells (docs/model.md §12.9): on S1002/60E1 at 1:40 some cells of the rigid
/// roll's layer at the flange root fail their check while a half of them holds; a pose in
/// such a half is interpolated on it — no longer handed to the direct search — and agrees
/// with the direct search within the check's own tolerance ([`CELL_LOAD_TOLERANCE`] and
/// 20 N, raildyn's choice), at depths the check does not sample.
#[test]
fn a_failing_cell_s_half_that_holds_is_interpolated_and_agrees() {
    let wheel = LeftWheel::new();
    let (cx, table) = (
        wheel.context(),
        WheelTable::new(wheel.contact.wheelset(), 1.0),
    );
    let (ws, sigma) = (cx.ws, 1.0);
    let centre = (NODE_RANGE_M / NODE_M).round() as usize;
    let k = ROLL_LAYERS_HALF;
    let mut checked = 0;
    for j in centre - 100..centre + 100 {
        let (Some(na), Some(nb)) = (table.node(&cx, j, k), table.node(&cx, j + 1, k)) else {
            continue;
        };
        let u0 = table.u_first + j as f64 * NODE_M;
        if table.span_agrees(&cx, u0, NODE_M, na, nb) {
            continue;
        }
        let Some(split) = table.split(&cx, &table.cell(j, k, na, nb)) else {
            continue;
        };
        for (half, t) in [(0, 0.3), (1, 0.7)] {
            if !split.agrees[half] {
                continue;
            }
            let u = u0 + t * NODE_M;
            let roll = table.rigid_roll(&cx, j).unwrap() * (1.0 - t)
                + table.rigid_roll(&cx, j + 1).unwrap() * t;
            let at_level = pose_at(ws, sigma, u, roll, 1.0);
            let (a, b, th, _) = split.half(na, nb, t);
            let deepest = Span::new(a, b, 0.5 * NODE_M, roll).unwrap().deepest(th);
            for d in [2e-5, 8e-5, 2e-4] {
                let mut st = ElasticScratch::default();
                let pose = WheelPose {
                    height: at_level.height - (deepest + d),
                    ..at_level
                };
                let what = format!("cell {j}, half {half}, depth {d}");
                assert!(
                    table.evaluate(&cx, &pose, roll, 1, &mut st).is_some(),
                    "{what}: handed to the direct search"
                );
                assert_load_agrees(&cx, &pose, &mut st, &what);
                checked += 1;
            }
        }
    }
    // raildyn's own count (2026-12-17, docs/model.md §12.9): three halves hold on this
    // wheel, nine poses; at least two of them must stay covered.
    assert!(checked >= 6, "{checked} poses in halves that hold");
}

/// Deeper splits (docs/model.md §12.9): at the flange root of S1002/60E1 at 1:40 some poses
/// that one halving hands to the direct search are interpolated on the parts of up to
/// [`MAX_SPLITS`] halvings, and agree with the direct search within the check's tolerance
/// ([`CELL_LOAD_TOLERANCE`] and 20 N, raildyn's choice) at depths the check does not sample.
#[test]
fn deeper_splits_take_poses_one_halving_defers_and_agree() {
    let wheel = LeftWheel::new();
    let (cx, table) = (
        wheel.context(),
        WheelTable::new(wheel.contact.wheelset(), 1.0),
    );
    let (ws, sigma, strips) = (cx.ws, 1.0, cx.strips);
    let centre = (NODE_RANGE_M / NODE_M).round() as usize;
    let (mut deferred, mut taken) = (0, 0);
    // The flange root: 6.2–7.0 mm of u_O from the centred position, the rigid roll's layer.
    for j in centre + 62..centre + 70 {
        for i in 1..20 {
            let t = i as f64 / 20.0;
            let u = table.u_first + (j as f64 + t) * NODE_M;
            let (Some(ra), Some(rb)) = (table.rigid_roll(&cx, j), table.rigid_roll(&cx, j + 1))
            else {
                continue;
            };
            let roll = ra * (1.0 - t) + rb * t;
            let at_level = pose_at(ws, sigma, u, roll, 1.0);
            let mut st = ElasticScratch::default();
            // Sunk to 50 µm below the profiles' first touch.
            let mut touch = at_level;
            let gap = (0..strips.len())
                .map(|k| strips.point(ws, &at_level, k).h)
                .filter(|h| h.is_finite())
                .fold(f64::NEG_INFINITY, f64::max);
            touch.height = at_level.height - (-gap + 5e-5);
            if table.evaluate(&cx, &touch, roll, 1, &mut st).is_some() {
                continue;
            }
            deferred += 1;
            if table
                .evaluate(&cx, &touch, roll, MAX_SPLITS, &mut st)
                .is_none()
            {
                continue;
            }
            assert_load_agrees(&cx, &touch, &mut st, &format!("cell {j}, t {t}"));
            taken += 1;
        }
    }
    println!("{taken} of {deferred} deferred poses taken by the deeper splits");
    // raildyn's own count (2026-12-17): 52 of 57; most of them must stay covered.
    assert!(taken >= 40, "{taken} of {deferred}");
}
