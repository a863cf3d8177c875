//! Building a node of the elastic contact's table (`contact::elastic::table`): the rigid roll at
//! the node, the gap's basins at that roll and at the derivative layer's, each basin's samples
//! over the depth.

use super::{
    Basin, Context, DEPTH_MAX_M, DEPTHS, MATCH_GAP_M, MAX_BASINS, Node, ROLL_STEP_RAD, Sample,
    pose_at,
};
use crate::contact::elastic::interval::Interval;
use crate::contact::elastic::strips::{Piece, StripPoint, WheelPose};
use crate::contact::rigid_profile::wheelset::ProfileWheelset;

/// A node's layer: the points at one roll, and their basins.
struct Layer {
    pose: WheelPose,
    points: Vec<StripPoint>,
    basins: Vec<RawBasin>,
}

/// A basin before sampling: its minimum, its extent between maxima and the maximum's G after.
#[derive(Debug, Clone, Copy)]
struct RawBasin {
    s: f64,
    g: f64,
    lo: f64,
    hi: f64,
    valley: f64,
}

/// The rigid contact's roll where wheel σ's origin lies at `u_o`: `None` where the profiles do
/// not touch.
pub(super) fn rigid_roll(ws: &ProfileWheelset, sigma: f64, u_o: f64) -> Option<f64> {
    let side = ws.side(sigma);
    // u_O(y) = σ·y − Y_r + e_w·cos ψ + σ·r0·sin ψ, ψ the rigid roll at y: secant on y.
    let f = |y: f64| -> Option<(f64, f64)> {
        let roll = ws.row(y)?.roll_rad;
        let u = sigma * y - side.y_rail + ws.e_w * roll.cos() + sigma * side.r0 * roll.sin();
        Some((u - u_o, roll))
    };
    let mut y0 = sigma * (u_o + side.y_rail - ws.e_w);
    let (mut f0, mut roll) = f(y0)?;
    let mut y1 = y0 - sigma * f0;
    for _ in 0..30 {
        let (f1, r1) = f(y1)?;
        roll = r1;
        if f1.abs() < 1e-10 {
            return Some(roll);
        }
        let slope = if f1 != f0 {
            (f1 - f0) / (y1 - y0)
        } else {
            sigma
        };
        let next = y1 - f1 / slope;
        (y0, f0, y1) = (y1, f1, next);
    }
    Some(roll)
}

/// The node of wheel σ with its origin at `u_o` at roll `roll`.
pub(super) fn build_node(cx: &Context<'_>, sigma: f64, u_o: f64, roll: f64) -> Option<Node> {
    let l0 = layer(cx, sigma, u_o, roll);
    let l1 = layer(cx, sigma, u_o, roll + ROLL_STEP_RAD);
    let matched = l0.basins.len() == l1.basins.len()
        && l0
            .basins
            .iter()
            .zip(&l1.basins)
            .all(|(a, b)| (a.s - b.s).abs() < MATCH_GAP_M);
    let basins = l0
        .basins
        .iter()
        .enumerate()
        .map(|(i, rb)| {
            let (samples, valid0) = sample_basin(cx, &l0, rb);
            let g_at =
                |l: &Layer, s: f64| cx.strips.h_at(cx.ws, &l.pose, s).map(|h| -h / cx.reduction);
            let fd = |s: f64| match (g_at(&l0, s), g_at(&l1, s)) {
                (Some(a), Some(b)) => (b - a) / ROLL_STEP_RAD,
                _ => 0.0,
            };
            let dg = fd(rb.s);
            let dvalley = if rb.valley.is_finite() {
                fd(rb.hi)
            } else {
                0.0
            };
            let (slopes, valid) = if matched {
                let (s1, valid1) = sample_basin(cx, &l1, &l1.basins[i]);
                let slopes = samples
                    .iter()
                    .zip(&s1)
                    .map(|(a, b)| {
                        let mut d = [0.0; 8];
                        for q in 0..8 {
                            d[q] = (b[q] - a[q]) / ROLL_STEP_RAD;
                        }
                        d
                    })
                    .collect();
                (slopes, valid0.min(valid1))
            } else {
                (vec![[0.0; 8]; DEPTHS + 1], valid0)
            };
            let envelope = |s: f64| rail_slope(cx, &l0.pose, s).map_or(0.0, |d| -d);
            Basin {
                s: rb.s,
                g: rb.g,
                dg,
                valley: rb.valley,
                dvalley,
                dg_du: envelope(rb.s),
                dvalley_du: if rb.valley.is_finite() {
                    envelope(rb.hi)
                } else {
                    0.0
                },
                valid,
                samples,
                slopes,
            }
        })
        .collect();
    Some(Node { roll, basins })
}

/// The slope of the rail under S of the wheel at `pose`.
fn rail_slope(cx: &Context<'_>, pose: &WheelPose, s: f64) -> Option<f64> {
    let side = cx.ws.side(pose.sigma);
    let bz = side.wheel.height(s)? - side.r0;
    let u = pose.base + (cx.ws.e_w + s) * pose.cos_roll - pose.sigma * bz * pose.sin_roll;
    side.rail.derivatives(u).map(|d| d.1)
}

/// The layer of wheel σ with its origin at `u_o`, level 0, roll `roll`.
fn layer(cx: &Context<'_>, sigma: f64, u_o: f64, roll: f64) -> Layer {
    let pose = pose_at(cx.ws, sigma, u_o, roll, cx.reduction);
    let points: Vec<StripPoint> = (0..cx.strips.len())
        .map(|k| cx.strips.point(cx.ws, &pose, k))
        .collect();
    let basins = basins(cx, &pose, &points);
    Layer {
        pose,
        points,
        basins,
    }
}

/// The basins of `points` (level 0): between the maxima of G (the valleys of h), each with its
/// minimum; those never wet while the deepest is within the table dropped, the shallowest
/// maxima removed beyond [`MAX_BASINS`].
fn basins(cx: &Context<'_>, pose: &WheelPose, points: &[StripPoint]) -> Vec<RawBasin> {
    let rho = cx.reduction;
    let g_of = |h: f64| -h / rho;
    let mut out: Vec<RawBasin> = Vec::new();
    let start = |s: f64| RawBasin {
        s,
        g: f64::INFINITY,
        lo: s,
        hi: s,
        valley: f64::INFINITY,
    };
    let mut cur: Option<RawBasin> = None;
    let consider = |b: &mut RawBasin, s: f64, h: f64| {
        if g_of(h) < b.g {
            b.g = g_of(h);
            b.s = s;
        }
    };
    for i in 0..points.len().saturating_sub(1) {
        let (p0, p1) = (&points[i], &points[i + 1]);
        let s0 = cx.strips.s(i);
        if p0.h.is_nan() || p1.h.is_nan() {
            // A stretch without rail: it ends the basin (its edge a candidate minimum).
            if let Some(mut b) = cur.take() {
                if !p0.h.is_nan() {
                    consider(&mut b, s0, p0.h);
                }
                b.hi = s0;
                out.push(b);
            }
            continue;
        }
        let b = cur.get_or_insert_with(|| {
            let mut b = start(s0);
            consider(&mut b, s0, p0.h);
            b
        });
        // Split at the rail's curvature steps as the walk splits (`WheelStrips::parts`).
        let split = cx.strips.parts(cx.ws, pose, i, p0, p1, |a, c, sa, w| {
            let iv = Interval::new(a, c, w);
            let (crit, nc) = iv.criticals();
            for &(t, peak) in &crit[..nc] {
                let s = sa + t * w;
                let h = iv.h(t);
                if peak {
                    consider(b, s, h);
                } else {
                    let mut done = *b;
                    done.hi = s;
                    done.valley = g_of(h);
                    out.push(done);
                    *b = start(s);
                }
            }
        });
        if split.is_err() {
            continue;
        }
        if i + 2 == points.len() {
            consider(b, cx.strips.s(i + 1), p1.h);
        }
    }
    if let Some(mut b) = cur.take() {
        b.hi = cx.strips.s(points.len() - 1);
        out.push(b);
    }
    pruned(out)
}

/// The basins that can be wet inside the table (the others dropped, the maxima beside them
/// made dry), the shallowest maxima removed beyond [`MAX_BASINS`].
fn pruned(mut out: Vec<RawBasin>) -> Vec<RawBasin> {
    out.retain(|b| b.g.is_finite());
    let deepest = out.iter().map(|b| b.g).fold(f64::INFINITY, f64::min);
    // A basin more than d_max (with a margin) above the deepest is never wet in the table.
    let keep = |b: &RawBasin| b.g <= deepest + 1.5 * DEPTH_MAX_M;
    let mut kept: Vec<RawBasin> = Vec::with_capacity(out.len());
    let mut gap = false;
    for b in &out {
        if keep(b) {
            if gap && let Some(prev) = kept.last_mut() {
                prev.valley = f64::INFINITY;
            }
            kept.push(*b);
            gap = false;
        } else {
            gap = true;
        }
    }
    if let Some(last) = kept.last_mut() {
        last.valley = f64::INFINITY;
    }
    // The shallowest maxima go where there are too many basins (or none at all separates two).
    loop {
        let weakest = (0..kept.len().saturating_sub(1))
            .map(|i| {
                let v = kept[i].valley;
                (i, (v - kept[i].g).min(v - kept[i + 1].g))
            })
            .min_by(|x, y| x.1.total_cmp(&y.1));
        match weakest {
            Some((i, prominence)) if kept.len() > MAX_BASINS || prominence <= 1e-12 => {
                let next = kept.remove(i + 1);
                let b = &mut kept[i];
                if next.g < b.g {
                    (b.g, b.s) = (next.g, next.s);
                }
                b.hi = next.hi;
                b.valley = next.valley;
            }
            _ => break,
        }
    }
    kept
}

/// The samples of basin `rb` of layer `l`, and how many are valid beyond `d = 0`.
fn sample_basin(cx: &Context<'_>, l: &Layer, rb: &RawBasin) -> (Vec<Sample>, usize) {
    let rho = cx.reduction;
    let pts = &l.points;
    let n = pts.len();
    let index = |s: f64| cx.strips.interval_at(s);
    let (k_lo, k_hi) = (index(rb.lo).min(n - 1), (index(rb.hi) + 1).min(n - 1));
    // The points that can be wet at the deepest level, and one beyond on either side.
    let limit = rb.g + 1.5 * DEPTH_MAX_M;
    // A NaN (no rail below) counts as dry.
    let dry = |k: usize| pts[k].h.is_nan() || -pts[k].h / rho > limit;
    let centre = index(rb.s).clamp(k_lo, k_hi);
    let mut k0 = centre;
    while k0 > k_lo && !dry(k0) {
        k0 -= 1;
    }
    let mut k1 = centre;
    while k1 < k_hi && !dry(k1) {
        k1 += 1;
    }
    let mut samples = vec![[0.0; 8]; DEPTHS + 1];
    samples[0][6] = rb.s;
    samples[0][7] = rb.s;
    let mut buf = pts.clone();
    let mut segments = Vec::new();
    for k in 1..=DEPTHS {
        let d = DEPTH_MAX_M * (k as f64 / DEPTHS as f64).powi(2);
        let level = rb.g + d;
        for i in k0..=k1 {
            buf[i].h = pts[i].h + level * rho;
        }
        let pose = WheelPose {
            height: l.pose.height - level,
            ..l.pose
        };
        segments.clear();
        if cx
            .strips
            .walk(cx.ws, &pose, cx.stiffness, &buf, k0, k1, &mut segments)
            .is_err()
        {
            return (samples, k - 1);
        }
        let mut sum: Option<Piece> = None;
        for (seg, _) in &segments {
            let mid = 0.5 * (seg.from + seg.to);
            if mid >= rb.lo && mid <= rb.hi && seg.int.load > 0.0 {
                sum = Some(sum.map_or(*seg, |p| p.merged(seg)));
            }
        }
        let Some(p) = sum else {
            return (samples, k - 1);
        };
        let i = &p.int;
        samples[k] = [i.load, i.moment, i.sin, i.cos, i.a, i.b, p.from, p.to];
    }
    (samples, DEPTHS)
}
