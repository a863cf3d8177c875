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
//! one minimum `G_b`. For each basin the strip method's integrals (`contact::elastic::strips`:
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

use crate::contact::elastic::stiffness::StripStiffness;
use crate::contact::elastic::strips::{ElasticScratch, Piece, WheelPose, WheelStrips};
use crate::contact::rigid_profile::wheelset::ProfileWheelset;
use std::sync::OnceLock;

mod build;
mod check;
mod interpolate;

use interpolate::Span;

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
pub(in crate::contact) struct WheelTable {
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
    /// Per cell, its split at the middle (built on first use where the cell fails its check
    /// or its interpolation fails at a pose).
    halves: Vec<OnceLock<Option<Split>>>,
}

/// Halvings of a cell at most where a caller asks for them (the table evaluation's `splits`):
/// down to a thirty-second of the nodes' 0.1 mm, 3.1 µm. Steady curving's first stage
/// takes them; the time domain takes one, since the hand-overs between the parts are steps of
/// the table's error that stall its balance (a curve entry onto 300 m stopped at 2.12 s with
/// five). raildyn's choice; docs/model.md §12.9.
pub const MAX_SPLITS: usize = 5;

/// A cell (or a part of one) split at its middle: the node there, whether each half agrees
/// with the direct search, and each half's own split (built on first need where the half fails
/// its check or its interpolation at a pose, down to the halvings asked for).
#[derive(Debug, Clone)]
struct Split {
    mid: Node,
    agrees: [bool; 2],
    halves: [OnceLock<Option<Box<Split>>>; 2],
}

/// A span of a layer between two nodes: from `u_O` = `u0`, `width` wide (m), the nodes at its
/// ends, its layer, and how many halvings made it.
#[derive(Clone, Copy)]
struct Part<'a> {
    u0: f64,
    width: f64,
    na: &'a Node,
    nb: &'a Node,
    k: usize,
    depth: usize,
}

/// Where a pose lies in a part: `t` along it, the level and the roll; and how many halvings
/// of a cell it may descend.
#[derive(Clone, Copy)]
struct Query {
    t: f64,
    level: f64,
    roll: f64,
    splits: usize,
}

impl Split {
    /// The half of the cell from `na` to `nb` that holds `t` (0 … 1 along the cell): its nodes,
    /// `t` along it, and its index (0 the first).
    fn half<'a>(&'a self, na: &'a Node, nb: &'a Node, t: f64) -> (&'a Node, &'a Node, f64, usize) {
        if t < 0.5 {
            (na, &self.mid, 2.0 * t, 0)
        } else {
            (&self.mid, nb, 2.0 * t - 1.0, 1)
        }
    }
}

/// What building and evaluating a table needs of the contact.
pub(in crate::contact) struct Context<'a> {
    pub ws: &'a ProfileWheelset,
    pub strips: &'a WheelStrips,
    pub stiffness: &'a StripStiffness,
    pub reduction: f64,
}

/// The origin of wheel σ's profile in its rail's frame at `pose`: `(u_O, v_O)`, m.
pub(in crate::contact) fn origin(ws: &ProfileWheelset, pose: &WheelPose) -> (f64, f64) {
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
    pub(in crate::contact) fn new(ws: &ProfileWheelset, sigma: f64) -> Self {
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
            halves: (0..columns * ROLL_LAYERS)
                .map(|_| OnceLock::new())
                .collect(),
        }
    }

    /// The rigid roll at node column j.
    fn rigid_roll(&self, cx: &Context<'_>, j: usize) -> Option<f64> {
        let u = self.u_first + j as f64 * NODE_M;
        *self.rigid[j].get_or_init(|| build::rigid_roll(cx.ws, self.sigma, u))
    }

    /// The roll of layer k where the rigid contact's roll is `rigid` (rad): that roll and the
    /// layer's offset from it.
    fn layer_roll(rigid: f64, k: usize) -> f64 {
        rigid + (k as f64 - ROLL_LAYERS_HALF as f64) * ROLL_LAYER_RAD
    }

    /// Node j of layer k (0 … ROLL_LAYERS − 1, the rigid roll's at ROLL_LAYERS_HALF), built on
    /// first use.
    fn node(&self, cx: &Context<'_>, j: usize, k: usize) -> Option<&Node> {
        let u = self.u_first + j as f64 * NODE_M;
        self.nodes[j * ROLL_LAYERS + k]
            .get_or_init(|| {
                let roll = Self::layer_roll(self.rigid_roll(cx, j)?, k);
                build::build_node(cx, self.sigma, u, roll)
            })
            .as_ref()
    }

    /// Cell j of layer k, between its nodes `na` and `nb`, as a part of no halvings.
    fn cell<'a>(&self, j: usize, k: usize, na: &'a Node, nb: &'a Node) -> Part<'a> {
        Part {
            u0: self.u_first + j as f64 * NODE_M,
            width: NODE_M,
            na,
            nb,
            k,
            depth: 0,
        }
    }

    /// `part` split at its middle: the node there (at its own rigid roll's layer) and its
    /// halves' checks.
    fn split(&self, cx: &Context<'_>, part: &Part<'_>) -> Option<Split> {
        let half = 0.5 * part.width;
        let u = part.u0 + half;
        let roll = Self::layer_roll(build::rigid_roll(cx.ws, self.sigma, u)?, part.k);
        let mid = build::build_node(cx, self.sigma, u, roll)?;
        let agrees = [
            self.span_agrees(cx, part.u0, half, part.na, &mid),
            self.span_agrees(cx, u, half, &mid, part.nb),
        ];
        Some(Split {
            mid,
            agrees,
            halves: [OnceLock::new(), OnceLock::new()],
        })
    }

    /// The pieces at `q` in `part`, split by `split`, into `scratch`: on the half that holds
    /// the pose where it agrees and its interpolation holds there, else on that half's own
    /// split; `None` past the query's halvings or where a node cannot be built.
    fn in_split(
        &self,
        cx: &Context<'_>,
        split: &Split,
        part: &Part<'_>,
        q: Query,
        scratch: &mut ElasticScratch,
    ) -> Option<()> {
        let (na, nb, t, half) = split.half(part.na, part.nb, q.t);
        let width = 0.5 * part.width;
        let sub = Part {
            u0: part.u0 + half as f64 * width,
            width,
            na,
            nb,
            depth: part.depth + 1,
            ..*part
        };
        let interpolated = split.agrees[half]
            && Span::new(na, nb, width, q.roll)
                .and_then(|span| span.pieces(t, q.level, cx.reduction, scratch))
                .is_some();
        if interpolated {
            return Some(());
        }
        if sub.depth >= q.splits {
            return None;
        }
        let next = split.halves[half]
            .get_or_init(|| self.split(cx, &sub).map(Box::new))
            .as_deref()?;
        self.in_split(cx, next, &sub, Query { t, ..q }, scratch)
    }

    /// The pieces and cuts of the wheel at `pose` (roll `roll`) into `scratch`, as
    /// `WheelStrips::evaluate` gives them, failing cells split down to `splits` halvings (1 to
    /// [`MAX_SPLITS`]); `None` where the pose leaves the table.
    pub(in crate::contact) fn evaluate(
        &self,
        cx: &Context<'_>,
        pose: &WheelPose,
        roll: f64,
        splits: usize,
        scratch: &mut ElasticScratch,
    ) -> Option<()> {
        let (u_o, v_o) = origin(cx.ws, pose);
        let x = (u_o - self.u_first) / NODE_M;
        if !(x >= 0.0 && x < (self.rigid.len() - 1) as f64) {
            return None;
        }
        // x ≥ 0: the cast is the floor.
        let j = x as usize;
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
        let q = Query {
            t,
            level,
            roll,
            splits: splits.clamp(1, MAX_SPLITS),
        };
        if w == 0.0 || other >= ROLL_LAYERS {
            return self.layer(cx, j, k, q, scratch);
        }
        self.layer(cx, j, other, q, scratch)?;
        std::mem::swap(&mut scratch.pieces, &mut scratch.pieces_b);
        std::mem::swap(&mut scratch.cuts, &mut scratch.cuts_b);
        self.layer(cx, j, k, q, scratch)?;
        blend(scratch, w);
        Some(())
    }

    /// The pieces of layer k's cell j at `q` into `scratch`.
    fn layer(
        &self,
        cx: &Context<'_>,
        j: usize,
        k: usize,
        q: Query,
        scratch: &mut ElasticScratch,
    ) -> Option<()> {
        let Query { t, level, roll, .. } = q;
        let (na, nb) = (self.node(cx, j, k)?, self.node(cx, j + 1, k)?);
        let i = j * ROLL_LAYERS + k;
        let part = self.cell(j, k, na, nb);
        let agrees = *self.cells[i].get_or_init(|| self.span_agrees(cx, part.u0, NODE_M, na, nb));
        if agrees
            && Span::new(na, nb, NODE_M, roll)?
                .pieces(t, level, cx.reduction, scratch)
                .is_some()
        {
            return Some(());
        }
        // Where the cell fails its check, or its interpolation at this pose (a wet basin on one
        // node only, a depth beyond one node's samples), its halves.
        let split = self.halves[i]
            .get_or_init(|| self.split(cx, &part))
            .as_ref()?;
        self.in_split(cx, split, &part, q, scratch)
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

#[cfg(test)]
mod tests;
