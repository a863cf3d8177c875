//! How far each valley of a wheel's interpenetration cuts its wet stretch into separate patches
//! (docs/model.md §12.3): the weight of [`cut_weight`] at the valley's depth below the shallower
//! of the two peaks it separates, each peak the highest one reachable from the valley on its side
//! without passing a deeper valley (the persistence of the valley).
//!
//! Why not the nearest peaks: a ripple (a small peak between two valleys of nearly the same depth)
//! is born or dies as a peak and a valley meet, and what separates the patches on either side of
//! it is the deeper of its two valleys, measured against the big peaks beyond. Judged against the
//! ripple's own peak, left to right, the first valley merged the ripple into the patch before it
//! and the second cut, so the ripple's strips jumped from one patch to the other as it was born:
//! on S1002/60E1 at 1:40 (891 m, 12 m/s) 12 N of the outer wheel's 83 kN moved between its flange
//! root and tread patches at a change of y of 2e-13 m, and Newton stalled on that step.
//!
//! Where the two valleys around a ripple change order (a tie), passing the far one is weighted
//! smoothly (`crossing`) over the prominence of the ripple's peak, so that the weights do not
//! jump there either.

use super::interval::Piece;
use super::strips::cut_weight;

/// A segment of a wet stretch between valleys, and the interpenetration of the valley before it
/// (`None`: the first of a wet stretch, after a dry gap), m.
pub(super) type Segment = (Piece, Option<f64>);

/// The weight of the cut at the valley `hv` before `segments[j]` (j ≥ 1): [`cut_weight`] against
/// the shallower of the peaks reachable on either side.
pub(super) fn valley_weight(segments: &[Segment], j: usize, hv: f64) -> f64 {
    let left = reachable_peak(segments, j, hv, Side::Before);
    let right = reachable_peak(segments, j, hv, Side::After);
    cut_weight(hv, left.min(right))
}

#[derive(Clone, Copy, PartialEq)]
enum Side {
    Before,
    After,
}

/// The highest peak reachable from the valley `hv` before `segments[j]` on one side: the running
/// maximum of the segments' peaks outward, each rise beyond a further valley counted by the
/// product of the crossings up to it (a dry gap stops the walk).
fn reachable_peak(segments: &[Segment], j: usize, hv: f64, side: Side) -> f64 {
    let peak = |k: usize| segments[k].0.peak;
    let mut k = if side == Side::Before { j - 1 } else { j };
    let mut highest = peak(k);
    let mut value = highest;
    let mut reach = 1.0;
    loop {
        // The valley beyond segment k on this side, and the segment past it.
        let (valley, next) = match side {
            Side::Before if k > 0 => (segments[k].1, k - 1),
            Side::After if k + 1 < segments.len() => (segments[k + 1].1, k + 1),
            _ => break,
        };
        let Some(far) = valley else { break };
        reach *= crossing(hv, far, highest);
        if reach == 0.0 {
            break;
        }
        let higher = highest.max(peak(next));
        value += reach * (higher - highest);
        highest = higher;
        k = next;
    }
    value
}

/// How far the peaks beyond the valley `far` count for the valley `hv`, with `between` the highest
/// peak between the two: 0 where `far` is the deeper valley by at least the prominence of that
/// peak over the shallower one (`far` is in the way), 1 where `hv` is, smoothstep of the valleys'
/// difference over that prominence between. As the peak sinks into the shallower valley (a ripple
/// dying) the blend narrows to the hard rule; measured against the peak's height above the deeper
/// valley instead, a ripple of 1e-10 m over valleys 1e-10 m apart (noise of a flat stretch) was
/// half cut, and its valley's position, as sensitive as a double root's, moved its load.
fn crossing(hv: f64, far: f64, between: f64) -> f64 {
    let prominence = between - hv.max(far);
    let d = if prominence > 0.0 {
        ((far - hv) / prominence).clamp(-1.0, 1.0)
    } else if far == hv {
        0.0
    } else {
        (far - hv).signum()
    };
    let t = 0.5 * (d + 1.0);
    t * t * (3.0 - 2.0 * t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::elastic::strips::{CUT_FROM, CUT_FULL};

    fn seg(peak: f64, valley: Option<f64>) -> Segment {
        let mut p = Piece::empty(0.0);
        p.peak = peak;
        (p, valley)
    }

    #[test]
    fn two_patches_are_cut_against_the_shallower_peak() {
        let s = [seg(2.0, None), seg(3.0, Some(1.2))];
        assert_eq!(valley_weight(&s, 1, 1.2), cut_weight(1.2, 2.0));
        // q = 0.4 between CUT_FROM and CUT_FULL: a partial cut.
        let w = valley_weight(&s, 1, 1.2);
        assert!(w > 0.0 && w < 1.0 && CUT_FROM < 0.4 && 0.4 < CUT_FULL);
    }

    #[test]
    fn a_dry_gap_ends_the_walk() {
        let s = [seg(9.0, None), seg(2.0, None), seg(3.0, Some(1.2))];
        assert_eq!(valley_weight(&s, 2, 1.2), cut_weight(1.2, 2.0));
    }

    #[test]
    fn a_ripple_is_born_without_a_step() {
        // A (peak 2.6) | v1 = 1.1 | ripple B | v2 | C (peak 9.7). As the ripple is born (its peak
        // B = v2 = 1.1 + ε), v1 cuts A from B∪C as the single valley did before the ripple, and
        // v2 cuts nothing.
        let (a, c, v1) = (2.6, 9.7, 1.1);
        let before = [seg(a, None), seg(c, Some(v1))];
        let w_before = valley_weight(&before, 1, v1);
        for eps in [1e-6, 1e-9, 1e-12] {
            let v2 = v1 + 0.5e-3;
            let s = [seg(a, None), seg(v2 + eps, Some(v1)), seg(c, Some(v2))];
            assert!(
                (valley_weight(&s, 1, v1) - w_before).abs() < 1e-9,
                "ε {eps}"
            );
            assert!(valley_weight(&s, 2, v2) < 1e-9, "ε {eps}");
        }
    }

    #[test]
    fn valleys_changing_order_change_their_weights_smoothly() {
        // The two valleys of a ripple swap depth: both weights continuous through the tie, each
        // within 1e-6 at steps of 1e-9 in the valleys' difference.
        let (a, b, c) = (2.6, 1.2, 9.7);
        let weights = |d: f64| {
            let (v1, v2) = (1.1, 1.1 + d);
            let s = [seg(a, None), seg(b, Some(v1)), seg(c, Some(v2))];
            [valley_weight(&s, 1, v1), valley_weight(&s, 2, v2)]
        };
        let mut last = weights(-1e-6);
        for i in -999..=1000 {
            let w = weights(i as f64 * 1e-9);
            for q in 0..2 {
                assert!(
                    (w[q] - last[q]).abs() < 1e-6,
                    "at {i}: {w:?} after {last:?}"
                );
            }
            last = w;
        }
    }
}
