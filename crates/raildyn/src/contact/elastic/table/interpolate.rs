//! The interpolation of the elastic contact's table (`contact::elastic::table`) between two
//! nodes along `u_O`: a cell, or half of one where a cell is split (docs/model.md §12.9).

use super::{Basin, DEPTH_MAX_M, DEPTHS, MATCH_GAP_M, MAX_BASINS, Node, ROLL_RANGE_RAD, Sample};
use crate::contact::elastic::strips::{ElasticScratch, Integrals, Piece, cut_weight};

/// A node seen from a roll: its basins' minima and maxima moved to first order in the roll.
struct NodeView<'a> {
    node: &'a Node,
    /// The roll from the node's, rad.
    dr: f64,
}

impl<'a> NodeView<'a> {
    fn at(node: &'a Node, roll: f64) -> Option<Self> {
        let dr = roll - node.roll;
        (dr.abs() <= ROLL_RANGE_RAD).then_some(Self { node, dr })
    }

    fn len(&self) -> usize {
        self.node.basins.len()
    }

    fn s(&self, i: usize) -> f64 {
        self.node.basins[i].s
    }

    /// `G_b` at the roll, m.
    fn g(&self, i: usize) -> f64 {
        let b = &self.node.basins[i];
        b.g + self.dr * b.dg
    }

    /// G of the maximum between basins i and i + 1 at the roll (`INFINITY`: none), m.
    fn valley(&self, i: usize) -> f64 {
        let b = &self.node.basins[i];
        b.valley + self.dr * b.dvalley
    }

    fn dg_du(&self, i: usize) -> f64 {
        self.node.basins[i].dg_du
    }

    fn dvalley_du(&self, i: usize) -> f64 {
        self.node.basins[i].dvalley_du
    }

    fn basin(&self, i: usize) -> &Basin {
        &self.node.basins[i]
    }
}

/// The depth coordinate of depth `d` (m): `u = K·√(d/d_max)`, the samples' index.
fn depth_coordinate(d: f64) -> f64 {
    DEPTHS as f64 * (d / DEPTH_MAX_M).sqrt()
}

/// The first of the four samples of the cubic in `√d` at depth coordinate `u`, and its
/// weights, for a basin with samples `0..=valid`; `None` beyond them. Two basins with the same
/// `valid` share them (the two nodes of a track at the same depth).
fn weights(u: f64, valid: usize) -> Option<(usize, [f64; 4])> {
    if valid < 3 || u > valid as f64 {
        return None;
    }
    // u ≥ 0 (or NaN, cast to 0 as its floor is): the cast is the floor.
    let k0 = (u as usize).saturating_sub(1).min(valid - 3);
    let x = u - k0 as f64;
    Some((
        k0,
        [
            -(x - 1.0) * (x - 2.0) * (x - 3.0) / 6.0,
            x * (x - 2.0) * (x - 3.0) / 2.0,
            -x * (x - 1.0) * (x - 3.0) / 2.0,
            x * (x - 1.0) * (x - 2.0) / 6.0,
        ],
    ))
}

impl Basin {
    /// The sample at the cubic's `(k0, w)` ([`weights`]) and roll `dr` from the node's: the
    /// cubic in `√d` through the four samples from `k0`.
    fn sample_at(&self, (k0, w): (usize, [f64; 4]), dr: f64) -> Sample {
        let mut out = [0.0; 8];
        // One bounds check per slice, then fixed-size rows (the same sums in the same order).
        let (samples, slopes) = (&self.samples[k0..k0 + 4], &self.slopes[k0..k0 + 4]);
        for ((wi, s), ds) in w.iter().zip(samples).zip(slopes) {
            for ((o, x), dx) in out.iter_mut().zip(s).zip(ds) {
                *o += wi * (x + dr * dx);
            }
        }
        out
    }
}

/// Tracks: the basins of two nodes matched along S (`u8::MAX`: absent at that node).
type Tracks = [(u8, u8); 2 * MAX_BASINS];

/// The basins of `a` and `b` aligned in order along S, a pair matched where their minima lie
/// within [`MATCH_GAP_M`] (the alignment of least total distance, a gap costing that much).
fn align(a: &NodeView<'_>, b: &NodeView<'_>) -> (Tracks, usize) {
    let mut out = [(u8::MAX, u8::MAX); 2 * MAX_BASINS];
    let (n, m) = (a.len(), b.len());
    if n == m && (0..n).all(|i| (a.s(i) - b.s(i)).abs() < MATCH_GAP_M) {
        for (i, o) in out.iter_mut().enumerate().take(n) {
            *o = (i as u8, i as u8);
        }
        return (out, n);
    }
    // Edit distance: cost[i][j] aligns the first i of a with the first j of b.
    let mut cost = [[0.0f64; MAX_BASINS + 1]; MAX_BASINS + 1];
    for i in 0..=n {
        for j in 0..=m {
            cost[i][j] = match (i, j) {
                (0, _) | (_, 0) => (i + j) as f64 * MATCH_GAP_M,
                _ => {
                    let d = (a.s(i - 1) - b.s(j - 1)).abs();
                    let pair = if d < MATCH_GAP_M {
                        cost[i - 1][j - 1] + d
                    } else {
                        f64::INFINITY
                    };
                    pair.min(cost[i - 1][j] + MATCH_GAP_M)
                        .min(cost[i][j - 1] + MATCH_GAP_M)
                }
            };
        }
    }
    let (mut i, mut j, mut k) = (n, m, 0);
    let mut rev = [(u8::MAX, u8::MAX); 2 * MAX_BASINS];
    while i > 0 || j > 0 {
        let here = cost[i][j];
        if i > 0 && j > 0 {
            let d = (a.s(i - 1) - b.s(j - 1)).abs();
            if d < MATCH_GAP_M && here == cost[i - 1][j - 1] + d {
                rev[k] = ((i - 1) as u8, (j - 1) as u8);
                (i, j, k) = (i - 1, j - 1, k + 1);
                continue;
            }
        }
        if i > 0 && (j == 0 || here == cost[i - 1][j] + MATCH_GAP_M) {
            rev[k] = ((i - 1) as u8, u8::MAX);
            (i, k) = (i - 1, k + 1);
        } else {
            rev[k] = (u8::MAX, (j - 1) as u8);
            (j, k) = (j - 1, k + 1);
        }
    }
    for q in 0..k {
        out[q] = rev[k - 1 - q];
    }
    (out, k)
}

/// A minimum or maximum along u_O at `t` between two nodes `width` apart (m): the cubic
/// through both nodes' values and slopes; where one node has none, the other's line (a basin
/// born or gone inside the cell: whether it is wet decides whether the cell's interpolation
/// holds, and its minimum moves with the rail's slope under it, as on the flange at 2.7 per
/// unit of `u_O`).
fn along(x: Option<(f64, f64)>, y: Option<(f64, f64)>, t: f64, width: f64) -> Option<f64> {
    match (x, y) {
        (Some((g0, m0)), Some((g1, m1))) => {
            let (t2, t3) = (t * t, t * t * t);
            Some(
                g0 * (2.0 * t3 - 3.0 * t2 + 1.0)
                    + m0 * width * (t3 - 2.0 * t2 + t)
                    + g1 * (3.0 * t2 - 2.0 * t3)
                    + m1 * width * (t3 - t2),
            )
        }
        (Some((g, m)), None) => Some(g + m * width * t),
        (None, Some((g, m))) => Some(g - m * width * (1.0 - t)),
        (None, None) => None,
    }
}

/// Two nodes `width` apart along `u_O` seen from one roll, their basins matched into tracks: a
/// cell of the table, or half of a split one.
pub(super) struct Span<'a> {
    a: NodeView<'a>,
    b: NodeView<'a>,
    /// m.
    width: f64,
    tracks: Tracks,
    n: usize,
}

impl<'a> Span<'a> {
    /// `None` where `roll` lies further than [`ROLL_RANGE_RAD`] from either node's.
    pub(super) fn new(a: &'a Node, b: &'a Node, width: f64, roll: f64) -> Option<Self> {
        let (a, b) = (NodeView::at(a, roll)?, NodeView::at(b, roll)?);
        let (tracks, n) = align(&a, &b);
        Some(Self {
            a,
            b,
            width,
            tracks,
            n,
        })
    }

    /// A track's minimum G at `t`.
    fn track_minimum(&self, track: (u8, u8), t: f64) -> Option<f64> {
        let idx = |i: u8| (i != u8::MAX).then_some(i as usize);
        let (a, b) = (&self.a, &self.b);
        along(
            idx(track.0).map(|i| (a.g(i), a.dg_du(i))),
            idx(track.1).map(|i| (b.g(i), b.dg_du(i))),
            t,
            self.width,
        )
    }

    /// The deepest of the tracks' minima at `t` (`INFINITY`: none), m.
    pub(super) fn deepest(&self, t: f64) -> f64 {
        self.tracks[..self.n]
            .iter()
            .filter_map(|&track| self.track_minimum(track, t))
            .fold(f64::INFINITY, f64::min)
    }

    /// The pieces and cuts of the tracks interpolated at `t` at level `level` (m; `rho` the
    /// penetration's reduction factor): each track's minimum and maxima interpolated, its
    /// integrals at the depth below its interpolated minimum on both nodes (a basin's shape
    /// changes slowly along `u_O`, its depth at a fixed level fast, as on the flange), then
    /// interpolated; `None` where a depth lies beyond a node's samples.
    pub(super) fn pieces(
        &self,
        t: f64,
        level: f64,
        rho: f64,
        scratch: &mut ElasticScratch,
    ) -> Option<()> {
        let (a, b, tracks) = (&self.a, &self.b, &self.tracks[..self.n]);
        let (pieces, cuts) = (&mut scratch.pieces, &mut scratch.cuts);
        pieces.clear();
        cuts.clear();
        let idx = |i: u8| (i != u8::MAX).then_some(i as usize);
        // The cut before the next kept track (the largest since the last kept one), and the last
        // track's peak.
        let mut pending: f64 = 0.0;
        let mut last_peak = 0.0;
        for (k, &(ia, ib)) in tracks.iter().enumerate() {
            let d = level - self.track_minimum((ia, ib), t)?;
            let (ia, ib) = (idx(ia), idx(ib));
            let peak = d.max(0.0) * rho;
            if k > 0 {
                let (pa, pb) = (idx(tracks[k - 1].0), idx(tracks[k - 1].1));
                // The maximum between this track and the last, where a node has both.
                let va = pa.zip(ia).map(|(p, _)| (a.valley(p), a.dvalley_du(p)));
                let vb = pb.zip(ib).map(|(p, _)| (b.valley(p), b.dvalley_du(p)));
                let w = match along(va, vb, t, self.width) {
                    Some(v) if v.is_finite() && level > v => {
                        cut_weight((level - v) * rho, peak.min(last_peak))
                    }
                    _ => 1.0,
                };
                pending = pending.max(w);
            }
            last_peak = peak;
            if d <= 0.0 {
                continue;
            }
            // A wet basin on one node alone (born or gone between the two, or moved too far
            // along S to be matched): the direct search.
            let (ba, bb) = (a.basin(ia?), b.basin(ib?));
            let u = depth_coordinate(d);
            let wa = weights(u, ba.valid)?;
            let wb = if bb.valid == ba.valid {
                wa
            } else {
                weights(u, bb.valid)?
            };
            let (xa, xb) = (ba.sample_at(wa, a.dr), bb.sample_at(wb, b.dr));
            let lin = |q: usize| (1.0 - t) * xa[q] + t * xb[q];
            let int = Integrals {
                load: lin(0),
                moment: lin(1),
                sin: lin(2),
                cos: lin(3),
                a: lin(4),
                b: lin(5),
            };
            if int.load.is_nan() || int.load <= 0.0 {
                continue;
            }
            // A centre outside the patch's extent (interpolated integrals of a nearly empty
            // patch): the direct search.
            let (from, to) = (lin(6), lin(7));
            let centre = int.moment / int.load;
            if !(centre >= from - MATCH_GAP_M && centre <= to + MATCH_GAP_M) {
                return None;
            }
            let piece = Piece {
                int,
                peak,
                from,
                to,
            };
            match pieces.last_mut() {
                Some(prev) if pending == 0.0 => *prev = prev.merged(&piece),
                Some(_) => {
                    cuts.push(pending);
                    pieces.push(piece);
                }
                None => pieces.push(piece),
            }
            pending = 0.0;
        }
        Some(())
    }
}
