//! The elastic contact tabulated: one wheel's strip integrals over the lateral position and the
//! roll of its profile, with the wheel's height — the penetration — a runtime quantity
//! (docs/model.md §12.9).
//!
//! A wheel's pose relative to its rail is the position of its profile's origin (the tape
//! circle point, `S = 0`) — lateral `u_O`, vertical `v_O` in the rail's frame — and the roll ψ
//! that turns the profile about it. The table's nodes lie along `u_O`, [`NODE_M`] apart, in
//! layers [`ROLL_LAYER_RAD`] apart about the rigid contact's roll there. At a node the gap
//! `G(S)` of the profile above its rail (the vertical interpenetration at level `L = −v_O` is
//! `h = (L − G)·ρ`) falls into basins: the stretches between the local maxima of G, each around
//! one minimum `G_b`. For each basin the strip method's integrals (`contact::elastic_strips`:
//! load, moment, the normal's components, the curvatures' weights, the wet extent) are sampled
//! at depths `d = L − G_b` from 0 to [`DEPTH_MAX_M`] at `d_k = d_max·(k/K)²` and interpolated by
//! a cubic in `√d` (exact where the basin is a paraboloid: Hertz's `N ∝ d^{3/2}` is a cubic in
//! `√d`). A second evaluation at the roll `ψ + ROLL_STEP_RAD` gives each sample's and each
//! `G_b`'s derivative in ψ: the runtime roll enters to first order about its layer's.
//!
//! Between two nodes the basins are matched along S into tracks; a track's minimum and maximum
//! follow the cubic through the nodes' values and slopes, its integrals are taken at the same
//! depth below that minimum on both nodes and interpolated linearly; between two layers the
//! patches are blended. Continuous in the pose. Nodes are built on first use (a node is a pure
//! function of its index: the result does not depend on the order of the calls). Where a pose
//! leaves the table — beyond its nodes or layers, a basin deeper than its samples (a profile's
//! end, or `d > d_max`), a wet basin on one node only, a cell that disagrees with the direct
//! search — the evaluation returns `None` and the caller uses the direct strip search.

use super::elastic_strips::{ElasticScratch, Integrals, Piece, WheelPose, WheelStrips, cut_weight};
use super::profile_wheelset::ProfileWheelset;
use super::strip_stiffness::StripStiffness;
use std::sync::OnceLock;

mod build;
mod check;

/// Spacing of the nodes along `u_O`, m: 0.1 mm (raildyn's choice: nodes twice as close moved
/// the table's deviations from the direct search by less than a third, docs/model.md §12.9).
pub const NODE_M: f64 = 1e-4;
/// Depth samples per basin beyond `d = 0` (raildyn's choice: 48 moved the deviations by less
/// than a third, docs/model.md §12.9).
pub const DEPTHS: usize = 32;
/// The deepest sample, m of vertical interpenetration: 0.6 mm, about three times the flange's
/// vertical interpenetration under 100 kN at 70° (raildyn's choice; deeper poses use the
/// direct search).
pub const DEPTH_MAX_M: f64 = 6e-4;
/// The roll about a node's beyond which the table defers to the direct search, rad.
pub const ROLL_RANGE_RAD: f64 = 2e-3;
/// The roll step of the derivative layer, rad: a tenth of the rolls the runtime poses take
/// from their layer, so that the difference is the local derivative (a central difference
/// over ±0.5 mrad did worse on the conformal tread, whose basins change with the roll).
const ROLL_STEP_RAD: f64 = 1e-4;
/// Layers of nodes either side of the rigid roll, [`ROLL_LAYER_RAD`] apart: a pose more than
/// a quarter layer from one is the blend of the two nearest (docs/model.md §12.9).
const ROLL_LAYERS_HALF: usize = 4;
const ROLL_LAYERS: usize = 2 * ROLL_LAYERS_HALF + 1;
/// Spacing of the roll layers, rad: 1 mrad (a first-order expansion in the roll from one node
/// errs by 1.4 % of a wheel's load at 2 mrad on S1002/60E1, by about a sixteenth of it at a
/// half layer).
pub const ROLL_LAYER_RAD: f64 = 1e-3;
/// The nodes reach this far either side of the centred position, m.
const NODE_RANGE_M: f64 = 0.025;
/// Basins per node at most: beyond, the shallowest maxima between them are dropped (tread,
/// flange root, flange and three to spare for a measured profile's ripples; raildyn's choice).
const MAX_BASINS: usize = 6;
/// Basins matched between two nodes: a pair further apart along S than this is two tracks
/// (raildyn's choice: a tread minimum moves well under 1 mm per node; at the flange root's
/// conformal stretch it jumps 6 mm, which must not be matched).
const MATCH_GAP_M: f64 = 2e-3;
/// A sample: load, moment, sin, cos, a, b (the strip integrals), wet extent from, to.
type Sample = [f64; 8];

/// One basin of a node.
#[derive(Debug, Clone)]
struct Basin {
    /// S of the minimum, m.
    s: f64,
    /// `G_b` and `∂G_b/∂ψ`, m and m/rad.
    g: f64,
    dg: f64,
    /// G of the maximum toward the next basin and its `∂/∂ψ` (`INFINITY`: none, or dry
    /// basins between).
    valley: f64,
    dvalley: f64,
    /// `∂G_b/∂u_O` and the maximum's (−the rail's slope under it: the envelope's), 1.
    dg_du: f64,
    dvalley_du: f64,
    /// Samples valid: `0..=valid`.
    valid: usize,
    samples: Vec<Sample>,
    /// `∂/∂ψ` of the samples at fixed depth.
    slopes: Vec<Sample>,
}

#[derive(Debug, Clone)]
struct Node {
    roll: f64,
    basins: Vec<Basin>,
}

/// One wheel's table.
#[derive(Debug, Clone)]
pub(super) struct WheelTable {
    sigma: f64,
    /// `u_O` of node 0, m.
    u_first: f64,
    /// The rigid contact's roll at each `u_O` of the nodes (on first use).
    rigid: Vec<OnceLock<Option<f64>>>,
    /// Node j of layer k at `j·ROLL_LAYERS + k`.
    nodes: Vec<OnceLock<Option<Node>>>,
    /// Per cell (nodes j, j + 1 of a layer, indexed as its node j): whether its interpolation
    /// agrees with the direct search (checked on first use).
    cells: Vec<OnceLock<bool>>,
}

/// What building and evaluating a table needs of the contact.
pub(super) struct Context<'a> {
    pub ws: &'a ProfileWheelset,
    pub strips: &'a WheelStrips,
    pub stiffness: &'a StripStiffness,
    pub reduction: f64,
}

/// The origin of wheel σ's profile in its rail's frame at `pose`: `(u_O, v_O)`, m.
pub(super) fn origin(ws: &ProfileWheelset, pose: &WheelPose) -> (f64, f64) {
    let side = ws.side(pose.sigma);
    let (sp, cp, sigma) = (pose.sin_roll, pose.cos_roll, pose.sigma);
    (
        pose.base + ws.e_w * cp + sigma * side.r0 * sp,
        sigma * ws.e_w * sp - side.r0 * cp + pose.height,
    )
}

/// The pose of wheel σ with its origin at lateral `u_o` and level `v_O = 0` at roll `roll`.
fn pose_at(ws: &ProfileWheelset, sigma: f64, u_o: f64, roll: f64, reduction: f64) -> WheelPose {
    let side = ws.side(sigma);
    let (sp, cp) = roll.sin_cos();
    WheelPose {
        sigma,
        base: u_o - ws.e_w * cp - sigma * side.r0 * sp,
        sin_roll: sp,
        cos_roll: cp,
        height: -(sigma * ws.e_w * sp - side.r0 * cp),
        reduction,
    }
}

impl WheelTable {
    pub(super) fn new(ws: &ProfileWheelset, sigma: f64) -> Self {
        // u_O of the centred wheelset: e_w − Y_r.
        let u_centre = ws.e_w - ws.side(sigma).y_rail;
        let half = (NODE_RANGE_M / NODE_M).round() as usize;
        let columns = 2 * half + 1;
        Self {
            sigma,
            u_first: u_centre - half as f64 * NODE_M,
            rigid: (0..columns).map(|_| OnceLock::new()).collect(),
            nodes: (0..columns * ROLL_LAYERS)
                .map(|_| OnceLock::new())
                .collect(),
            cells: (0..columns * ROLL_LAYERS)
                .map(|_| OnceLock::new())
                .collect(),
        }
    }

    /// The rigid roll at node column j.
    fn rigid_roll(&self, cx: &Context<'_>, j: usize) -> Option<f64> {
        let u = self.u_first + j as f64 * NODE_M;
        *self.rigid[j].get_or_init(|| build::rigid_roll(cx.ws, self.sigma, u))
    }

    /// Node j of layer k (0 … ROLL_LAYERS − 1, the rigid roll's at ROLL_LAYERS_HALF), built on
    /// first use.
    fn node(&self, cx: &Context<'_>, j: usize, k: usize) -> Option<&Node> {
        let u = self.u_first + j as f64 * NODE_M;
        let offset = (k as f64 - ROLL_LAYERS_HALF as f64) * ROLL_LAYER_RAD;
        self.nodes[j * ROLL_LAYERS + k]
            .get_or_init(|| {
                let roll = self.rigid_roll(cx, j)? + offset;
                build::build_node(cx, self.sigma, u, roll)
            })
            .as_ref()
    }

    /// The pieces and cuts of the wheel at `pose` (roll `roll`) into `scratch`, as
    /// `WheelStrips::evaluate` gives them; `None` where the pose leaves the table.
    pub(super) fn evaluate(
        &self,
        cx: &Context<'_>,
        pose: &WheelPose,
        roll: f64,
        scratch: &mut ElasticScratch,
    ) -> Option<()> {
        let (u_o, v_o) = origin(cx.ws, pose);
        let x = (u_o - self.u_first) / NODE_M;
        if !(x >= 0.0 && x < (self.rigid.len() - 1) as f64) {
            return None;
        }
        let j = x.floor() as usize;
        let t = x - j as f64;
        let level = -v_o;
        // The layer (in layers from the rigid roll, interpolated between the nodes) and the
        // blend with the next one past a quarter layer.
        let rigid = (1.0 - t) * self.rigid_roll(cx, j)? + t * self.rigid_roll(cx, j + 1)?;
        let kappa = (roll - rigid) / ROLL_LAYER_RAD;
        let near = kappa.round();
        if near.abs() > ROLL_LAYERS_HALF as f64 {
            return None;
        }
        let k = (near + ROLL_LAYERS_HALF as f64) as usize;
        let frac = kappa - near;
        let w = ((frac.abs() - 0.25) / 0.5).clamp(0.0, 0.5);
        let other = if frac > 0.0 { k + 1 } else { k.wrapping_sub(1) };
        if w == 0.0 || other >= ROLL_LAYERS {
            return self.layer(cx, j, k, t, level, roll, scratch);
        }
        self.layer(cx, j, other, t, level, roll, scratch)?;
        std::mem::swap(&mut scratch.pieces, &mut scratch.pieces_b);
        std::mem::swap(&mut scratch.cuts, &mut scratch.cuts_b);
        self.layer(cx, j, k, t, level, roll, scratch)?;
        blend(scratch, w);
        Some(())
    }

    /// The pieces of layer k's cell j at `t`, level `level`, roll `roll` into `scratch`.
    #[allow(clippy::too_many_arguments)]
    fn layer(
        &self,
        cx: &Context<'_>,
        j: usize,
        k: usize,
        t: f64,
        level: f64,
        roll: f64,
        scratch: &mut ElasticScratch,
    ) -> Option<()> {
        let (na, nb) = (self.node(cx, j, k)?, self.node(cx, j + 1, k)?);
        if !*self.cells[j * ROLL_LAYERS + k].get_or_init(|| self.cell_agrees(cx, j, na, nb)) {
            return None;
        }
        let a = NodeView::at(na, roll)?;
        let b = NodeView::at(nb, roll)?;
        let (tracks, n) = align(&a, &b);
        pieces(&a, &b, &tracks[..n], t, level, cx.reduction, scratch)
    }
}

/// The pieces in `scratch` (the nearer layer's) blended with weight `w` with those in its
/// `pieces_b` (the other layer's), each expanded to the runtime roll from its own: piece by
/// piece where both have the same pieces (their centres within [`MATCH_GAP_M`]), else the
/// nearer layer's alone.
fn blend(scratch: &mut ElasticScratch, w: f64) {
    let ElasticScratch {
        pieces,
        cuts,
        pieces_b,
        cuts_b,
        ..
    } = scratch;
    let centre = |p: &Piece| p.int.moment / p.int.load;
    if pieces.len() != pieces_b.len()
        || pieces
            .iter()
            .zip(pieces_b.iter())
            .any(|(a, b)| (centre(a) - centre(b)).abs() >= MATCH_GAP_M)
    {
        return;
    }
    let mix = |a: f64, b: f64| (1.0 - w) * a + w * b;
    for (a, b) in pieces.iter_mut().zip(pieces_b.iter()) {
        let (x, y) = (&mut a.int, &b.int);
        x.load = mix(x.load, y.load);
        x.moment = mix(x.moment, y.moment);
        x.sin = mix(x.sin, y.sin);
        x.cos = mix(x.cos, y.cos);
        x.a = mix(x.a, y.a);
        x.b = mix(x.b, y.b);
        a.peak = mix(a.peak, b.peak);
        a.from = mix(a.from, b.from);
        a.to = mix(a.to, b.to);
    }
    for (a, b) in cuts.iter_mut().zip(cuts_b.iter()) {
        *a = mix(*a, *b);
    }
}

/// A cell's load within this share of the direct search's (and 20 N) at its check points
/// (raildyn's choice: half the table's worst deviation elsewhere, docs/model.md §12.9).
pub const CELL_LOAD_TOLERANCE: f64 = 5e-3;
/// A cell's load centre along S within this of the direct search's at its check points, m
/// (raildyn's choice, the direct search's strip spacing).
pub const CELL_POSITION_TOLERANCE_M: f64 = 2e-4;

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

    fn sample(&self, i: usize, d: f64) -> Option<Sample> {
        self.node.basins[i].sample(d, self.dr)
    }
}

impl Basin {
    /// The sample at depth `d` (m) and roll `dr` from the node's: a cubic in `√d` through the
    /// four nearest samples; `None` beyond the valid ones.
    fn sample(&self, d: f64, dr: f64) -> Option<Sample> {
        let u = DEPTHS as f64 * (d / DEPTH_MAX_M).sqrt();
        if self.valid < 3 || u > self.valid as f64 {
            return None;
        }
        let k0 = (u.floor() as usize).saturating_sub(1).min(self.valid - 3);
        let x = u - k0 as f64;
        let w = [
            -(x - 1.0) * (x - 2.0) * (x - 3.0) / 6.0,
            x * (x - 2.0) * (x - 3.0) / 2.0,
            -x * (x - 1.0) * (x - 3.0) / 2.0,
            x * (x - 1.0) * (x - 2.0) / 6.0,
        ];
        let mut out = [0.0; 8];
        // One bounds check per slice, then fixed-size rows (the same sums in the same order).
        let (samples, slopes) = (&self.samples[k0..k0 + 4], &self.slopes[k0..k0 + 4]);
        for ((wi, s), ds) in w.iter().zip(samples).zip(slopes) {
            for ((o, x), dx) in out.iter_mut().zip(s).zip(ds) {
                *o += wi * (x + dr * dx);
            }
        }
        Some(out)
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

/// A minimum or maximum along u_O at `t`: the cubic through both nodes' values and slopes;
/// where one node has none, the other's line (a basin born or gone inside the cell: whether it
/// is wet decides whether the cell's interpolation holds, and its minimum moves with the
/// rail's slope under it, as on the flange at 2.7 per unit of `u_O`).
fn along(x: Option<(f64, f64)>, y: Option<(f64, f64)>, t: f64) -> Option<f64> {
    match (x, y) {
        (Some((g0, m0)), Some((g1, m1))) => {
            let (t2, t3) = (t * t, t * t * t);
            Some(
                g0 * (2.0 * t3 - 3.0 * t2 + 1.0)
                    + m0 * NODE_M * (t3 - 2.0 * t2 + t)
                    + g1 * (3.0 * t2 - 2.0 * t3)
                    + m1 * NODE_M * (t3 - t2),
            )
        }
        (Some((g, m)), None) => Some(g + m * NODE_M * t),
        (None, Some((g, m))) => Some(g - m * NODE_M * (1.0 - t)),
        (None, None) => None,
    }
}

/// A track's minimum G at `t` between nodes `a` and `b`.
fn track_minimum(a: &NodeView<'_>, b: &NodeView<'_>, track: (u8, u8), t: f64) -> Option<f64> {
    let idx = |i: u8| (i != u8::MAX).then_some(i as usize);
    along(
        idx(track.0).map(|i| (a.g(i), a.dg_du(i))),
        idx(track.1).map(|i| (b.g(i), b.dg_du(i))),
        t,
    )
}

/// The pieces and cuts of the tracks interpolated at `t` between nodes `a` and `b` at level
/// `level`: each track's minimum and maxima interpolated, its integrals at the depth below
/// its interpolated minimum on both nodes (a basin's shape changes slowly along `u_O`, its
/// depth at a fixed level fast, as on the flange), then interpolated; `None` where a depth
/// lies beyond a node's samples.
fn pieces(
    a: &NodeView<'_>,
    b: &NodeView<'_>,
    tracks: &[(u8, u8)],
    t: f64,
    level: f64,
    rho: f64,
    scratch: &mut ElasticScratch,
) -> Option<()> {
    let (pieces, cuts) = (&mut scratch.pieces, &mut scratch.cuts);
    pieces.clear();
    cuts.clear();
    let idx = |i: u8| (i != u8::MAX).then_some(i as usize);
    // The cut before the next kept track (the largest since the last kept one), and the last
    // track's peak.
    let mut pending: f64 = 0.0;
    let mut last_peak = 0.0;
    for (k, &(ia, ib)) in tracks.iter().enumerate() {
        let d = level - track_minimum(a, b, (ia, ib), t)?;
        let (ia, ib) = (idx(ia), idx(ib));
        let peak = d.max(0.0) * rho;
        if k > 0 {
            let (pa, pb) = (idx(tracks[k - 1].0), idx(tracks[k - 1].1));
            // The maximum between this track and the last, where a node has both.
            let va = pa.zip(ia).map(|(p, _)| (a.valley(p), a.dvalley_du(p)));
            let vb = pb.zip(ib).map(|(p, _)| (b.valley(p), b.dvalley_du(p)));
            let w = match along(va, vb, t) {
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
        let (xa, xb) = (a.sample(ia?, d)?, b.sample(ib?, d)?);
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
