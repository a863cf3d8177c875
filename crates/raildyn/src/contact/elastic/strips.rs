//! The numerical core of the elastic contact (docs/model.md §12.2): the interpenetration of one
//! wheel with its rail on strips fixed along the wheel, and its integrals over the pieces that
//! are contact patches.
//!
//! The wheel is cut into strips at fixed points of its profile coordinate S: [`STRIP_M`] apart
//! where the profiles are curved, twice as far apart where they are smooth (`elastic::grid`). At
//! each point the vertical interpenetration `h = −(g + z)·ρ` (g the gap of `rigid_profile::gap`, ρ the
//! penetration reduction), its slope along S and the direction of the rail's normal are
//! evaluated once; between two points h is the cubic Hermite interpolant of those values and
//! slopes (exact for a cubic gap), its zeros, peaks and valleys found on that cubic, and the
//! integrals `∫c·h dS`, `∫c·h·S dS`, `∫c·h·(sin δ, cos δ) dS` over its wet part taken by 3-point
//! Gauss–Legendre (the normal's components linear between the points). Where a step of the
//! rail's curvature (a junction of its arcs, which moves with the pose) lies between two points,
//! the interval is split there by a point evaluated at that S, so that each part's cubic follows
//! a gap of one curvature. The strip stiffness c of an interval (or part) is Hertz's for the mean
//! curvatures of wheel and rail over it — exactly the change of `sin θ` (θ the profile's slope
//! angle) across it over its length: a point value would jump as a junction of the rail passes a
//! point. Everything is continuous in the pose: a zero crossing a point, a peak growing out of a
//! flat stretch, a valley moving between intervals, a junction moving through an interval (its
//! part shrinks to nothing at either end) change the integrals smoothly.
//!
//! Stretches of points whose interpenetration is negative everywhere by a bound are skipped
//! unevaluated (`elastic::dry`), and so are dry intervals between evaluated points.

use super::dry::DryTest;
use super::interval::Interval;
pub(super) use super::interval::{Integrals, Piece};
use super::stiffness::{MIN_CURVATURE_RATIO, StripStiffness};
use super::valleys::valley_weight;
use crate::contact::rigid_profile::wheelset::ProfileWheelset;

/// The finest spacing of the strips, m: 0.2 mm, where the profiles are curved (`elastic::grid`
/// takes longer steps, multiples of it, where they are not). A uniform 0.4 mm moved curving
/// results on S1002/60E1 at 1:40 (150 m – 10 km, Polach) by at most 1.1 µm in y, 0.25 % in yaw,
/// 4e-4 in Y/Q, but next to the steep flank at 1:20 its cubics overshot where 0.2 mm's do not
/// (three of 2,943 radii of a sweep failed with 0.4 mm, none with 0.2 mm): the curved flange
/// root keeps 0.2 mm.
pub const STRIP_M: f64 = 2e-4;

/// A valley inside a wet region cuts it into two patches by degrees: with `q` the valley's
/// depth below the shallower of its two peaks relative to that peak's interpenetration, not at
/// all up to `q = `[`CUT_FROM`], fully from [`CUT_FULL`] (smoothstep between). A patch whose
/// valley lies half as deep as its shallower peak is two; one whose valley is within a tenth of
/// it is one (a ripple). raildyn's choice; docs/model.md §12.3.
pub const CUT_FROM: f64 = 0.1;
/// See [`CUT_FROM`].
pub const CUT_FULL: f64 = 0.5;

/// The weight of the cut at a valley of interpenetration `hv` between peaks the shallower of
/// which is `shallower` ([`CUT_FROM`], [`CUT_FULL`]; 0 where the shallower is dry).
pub(super) fn cut_weight(hv: f64, shallower: f64) -> f64 {
    if shallower <= 0.0 {
        return 0.0;
    }
    let q = 1.0 - hv / shallower;
    let t = ((q - CUT_FROM) / (CUT_FULL - CUT_FROM)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// One wheel's fixed points, their blocks and the rail's bins.
#[derive(Debug, Clone)]
pub(super) struct WheelStrips {
    /// S of each point, m (`elastic::grid`).
    s: Vec<f64>,
    /// Per point: `e_w + S`, `z_w − r0`, `dz_w/dS`.
    points: Vec<[f64; 3]>,
    /// Per interval (point k to k + 1): the wheel's mean curvature, the mean rolling relative
    /// curvature `A = cos δ_w/(2r)`.
    intervals: Vec<[f64; 2]>,
    /// The test that skips dry stretches unevaluated.
    dry: DryTest,
    /// The steps of the rail's curvature (where its arcs meet): u and `sin θ` there, ascending.
    rail_junctions: Vec<(f64, f64)>,
}

impl WheelStrips {
    pub(super) fn new(ws: &ProfileWheelset, sigma: f64) -> Self {
        let side = ws.side(sigma);
        let (a, b) = side.wheel.range();
        let first = (a / STRIP_M).ceil() as i64;
        let last = (b / STRIP_M).floor() as i64;
        let rail_junctions = side.rail.curvature_steps();
        let grid = super::grid::points(
            &side.wheel,
            &side.rail,
            ws.e_w - side.y_rail,
            &rail_junctions,
            (first, last),
        );
        // (S, e_w + S, z_w − r0, dz_w/dS, sin θ_w, A).
        let full: Vec<[f64; 6]> = grid
            .iter()
            .map_while(|&k| {
                let s = k as f64 * STRIP_M;
                side.wheel.eval(s).map(|(zw, dzw, _)| {
                    let cos = 1.0 / (1.0 + dzw * dzw).sqrt();
                    let a_rel = 0.5 * cos / (side.r0 - zw);
                    [s, ws.e_w + s, zw - side.r0, dzw, dzw * cos, a_rel]
                })
            })
            .collect();
        let points: Vec<[f64; 3]> = full.iter().map(|p| [p[1], p[2], p[3]]).collect();
        let intervals = full
            .windows(2)
            .map(|w| {
                [
                    (w[1][4] - w[0][4]) / (w[1][0] - w[0][0]),
                    0.5 * (w[0][5] + w[1][5]),
                ]
            })
            .collect();
        let dry = DryTest::new(&points, &side.rail);
        Self {
            s: full.iter().map(|p| p[0]).collect(),
            points,
            intervals,
            dry,
            rail_junctions,
        }
    }

    /// Number of points.
    pub(super) fn len(&self) -> usize {
        self.points.len()
    }

    /// S of point k, m.
    pub(super) fn s(&self, k: usize) -> f64 {
        self.s[k]
    }

    /// The length of interval k (points k, k + 1), m.
    pub(super) fn width(&self, k: usize) -> f64 {
        self.s[k + 1] - self.s[k]
    }

    /// The dry test (for its own tests).
    #[cfg(test)]
    pub(super) fn dry(&self) -> &DryTest {
        &self.dry
    }

    /// The interval holding S (the first or the last where S lies beyond the points).
    pub(super) fn interval_at(&self, s: f64) -> usize {
        self.s
            .partition_point(|&x| x <= s)
            .saturating_sub(1)
            .min(self.s.len().saturating_sub(2))
    }
}

/// A pose of one wheel, reduced to what the gap needs.
#[derive(Debug, Clone, Copy)]
pub(super) struct WheelPose {
    pub sigma: f64,
    /// `σ·y − Y_r`, m.
    pub base: f64,
    pub sin_roll: f64,
    pub cos_roll: f64,
    /// The raw centre height `z + z_centre`, m.
    pub height: f64,
    /// ρ.
    pub reduction: f64,
}

/// One evaluated point.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct StripPoint {
    /// Interpenetration (reduced), m; `NAN` where the rail is not below the point.
    pub(super) h: f64,
    /// dh/dS.
    pub(super) dh: f64,
    /// The rail's local coordinate under the point, m.
    pub(super) u: f64,
    /// The rail normal's lateral and vertical components at the point (`sin θ`, `cos θ` of
    /// the rail's slope angle θ).
    pub(super) sin: f64,
    pub(super) cos: f64,
}

/// Reusable buffers of the evaluation (one per thread of work).
#[derive(Debug, Clone, Default)]
pub struct ElasticScratch {
    points: Vec<StripPoint>,
    ranges: Vec<(usize, usize)>,
    /// Segments between valleys, with the valley's interpenetration before each (`None`: a dry
    /// gap, or the first of a wet region).
    segments: Vec<(Piece, Option<f64>)>,
    pub(super) pieces: Vec<Piece>,
    /// Cut weight between piece i and i + 1 (1: separate).
    pub(super) cuts: Vec<f64>,
    /// A second set of both, for the table's blend of two roll layers.
    pub(super) pieces_b: Vec<Piece>,
    pub(super) cuts_b: Vec<f64>,
}

/// Why an evaluation failed.
pub(super) const EDGE: &str = "the wheel sinks into its rail at the end of a profile";

impl WheelStrips {
    /// Point k at the pose.
    #[inline]
    pub(super) fn point(&self, ws: &ProfileWheelset, pose: &WheelPose, k: usize) -> StripPoint {
        Self::point_from(ws, pose, self.points[k])
    }

    /// The point of the wheel at `[e_w + S, z_w − r0, dz_w/dS]` at the pose.
    #[inline]
    fn point_from(
        ws: &ProfileWheelset,
        pose: &WheelPose,
        [lateral, bz, dzw]: [f64; 3],
    ) -> StripPoint {
        let (sp, cp, sigma) = (pose.sin_roll, pose.cos_roll, pose.sigma);
        let side = ws.side(sigma);
        let u = pose.base + lateral * cp - sigma * bz * sp;
        let Some((zr, d1, _)) = side.rail.derivatives(u) else {
            return StripPoint {
                h: f64::NAN,
                ..StripPoint::default()
            };
        };
        let inv = 1.0 / (1.0 + d1 * d1).sqrt();
        let zt = sigma * lateral * sp + bz * cp;
        let g = zt - (zr - ws.r_ref);
        let dg = (sigma * sp + dzw * cp) - d1 * (cp - sigma * dzw * sp);
        StripPoint {
            h: -(g + pose.height) * pose.reduction,
            dh: -dg * pose.reduction,
            u,
            sin: d1 * inv,
            cos: inv,
        }
    }

    /// The point of the wheel at any S (not a strip point) at the pose; `None` off the wheel.
    fn point_at(ws: &ProfileWheelset, pose: &WheelPose, s: f64) -> Option<StripPoint> {
        let side = ws.side(pose.sigma);
        let (zw, dzw, _) = side.wheel.derivatives(s)?;
        Some(Self::point_from(ws, pose, [ws.e_w + s, zw - side.r0, dzw]))
    }

    /// The interpenetration at any S of the wheel (not a strip point), m.
    pub(super) fn h_at(&self, ws: &ProfileWheelset, pose: &WheelPose, s: f64) -> Option<f64> {
        let (sp, cp, sigma) = (pose.sin_roll, pose.cos_roll, pose.sigma);
        let side = ws.side(sigma);
        let zw = side.wheel.height(s)?;
        let (lateral, bz) = (ws.e_w + s, zw - side.r0);
        let u = pose.base + lateral * cp - sigma * bz * sp;
        let zr = side.rail.height(u)?;
        let g = sigma * lateral * sp + bz * cp - (zr - ws.r_ref);
        Some(-(g + pose.height) * pose.reduction)
    }

    /// The strip stiffness between points `p0` and `p1` (no step of the rail's curvature
    /// between them) of an interval whose wheel has the mean curvature `kw` and the mean
    /// rolling relative curvature `a_rel`: Hertz's for the mean curvatures (module doc), B no
    /// smaller than [`MIN_CURVATURE_RATIO`]·A. Returns `(c, A, B)`.
    #[inline]
    fn stiffness(
        stiffness: &StripStiffness,
        [kw, a_rel]: [f64; 2],
        p0: &StripPoint,
        p1: &StripPoint,
    ) -> (f64, f64, f64) {
        let du = p1.u - p0.u;
        let kr = if du != 0.0 {
            (p1.sin - p0.sin) / du
        } else {
            0.0
        };
        let b = (0.5 * (kw - kr)).max(MIN_CURVATURE_RATIO * a_rel);
        (stiffness.at(a_rel, b), a_rel, b)
    }

    /// Evaluates the wheel at `pose`: the pieces into `scratch.pieces` and the weights of the
    /// cuts between them into `scratch.cuts`, in order along S.
    pub(super) fn evaluate(
        &self,
        ws: &ProfileWheelset,
        stiffness: &StripStiffness,
        pose: &WheelPose,
        scratch: &mut ElasticScratch,
    ) -> Result<(), &'static str> {
        let ElasticScratch {
            points,
            ranges,
            segments,
            pieces,
            cuts,
            ..
        } = scratch;
        self.dry.wet_ranges(pose, ws.r_ref, ranges);
        points.resize(self.points.len(), StripPoint::default());
        segments.clear();
        for &(k0, k1) in ranges.iter() {
            for (k, p) in points[k0..=k1].iter_mut().enumerate() {
                *p = self.point(ws, pose, k0 + k);
            }
            self.walk(ws, pose, stiffness, &points[..], k0, k1, segments)?;
        }
        // Segments into pieces: a valley's cut weight from its depth below the shallower of
        // the peaks it separates (`elastic::valleys`); weight 0 joins the two. An empty segment
        // (a valley at the edge of a wet stretch) joins its neighbour.
        pieces.clear();
        cuts.clear();
        for (j, &(seg, valley)) in segments.iter().enumerate() {
            let Some(prev) = pieces.last_mut() else {
                pieces.push(seg);
                continue;
            };
            match valley {
                Some(hv) => {
                    let w = if prev.int.load <= 0.0 || seg.int.load <= 0.0 {
                        0.0
                    } else {
                        valley_weight(segments, j, hv)
                    };
                    if w == 0.0 {
                        *prev = prev.merged(&seg);
                    } else {
                        cuts.push(w);
                        pieces.push(seg);
                    }
                }
                // A new wet region: separate, unless the last one carried nothing.
                None if prev.int.load <= 0.0 => *prev = seg,
                None => {
                    cuts.push(1.0);
                    pieces.push(seg);
                }
            }
        }
        if pieces.last().is_some_and(|p| p.int.load <= 0.0) {
            pieces.pop();
            cuts.pop();
        }
        Ok(())
    }

    /// The wet part `[ta, tb]` (in t ∈ [0, 1]) of the interval `iv` starting at `si` (m along
    /// the strip line); `None` where it is dry.
    fn wet_part(
        &self,
        ws: &ProfileWheelset,
        pose: &WheelPose,
        iv: &Interval,
        si: f64,
    ) -> Option<(f64, f64)> {
        let (p0, p1) = (iv.p0, iv.p1);
        let wet = |p: &StripPoint| p.h > 0.0;
        match (wet(p0), wet(p1)) {
            (true, true) => Some((0.0, 1.0)),
            (true, false) => Some((0.0, iv.root(0.0, 1.0))),
            (false, true) => Some((iv.root(0.0, 1.0), 1.0)),
            // A peak of the cubic between two dry points is a patch only where the gap
            // itself is open there: next to a steep flank the cubic's slopes can raise a
            // hump the profiles do not have.
            // The cubic stays below max(h0, h1) + (4/27)·(slope terms) (the Hermite basis
            // functions of the slopes peak at ±4/27): most dry intervals need no more.
            (false, false)
                if p0.h.max(p1.h) + (4.0 / 27.0) * (iv.m0.max(0.0) - iv.m1.min(0.0)) <= 0.0 =>
            {
                None
            }
            (false, false) => match iv.bump() {
                Some(t) if self.h_at(ws, pose, si + t * iv.w).is_some_and(|h| h > 0.0) => {
                    Some((iv.root(0.0, t), iv.root(t, 1.0)))
                }
                _ => None,
            },
        }
    }

    /// The wet stretches of the points k0..=k1 into `segments` (cut at every valley); an
    /// interval with steps of the rail's curvature inside is split there (`elastic::grid`).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn walk(
        &self,
        ws: &ProfileWheelset,
        pose: &WheelPose,
        stiffness: &StripStiffness,
        pts: &[StripPoint],
        k0: usize,
        k1: usize,
        segments: &mut Vec<(Piece, Option<f64>)>,
    ) -> Result<(), &'static str> {
        let n = self.points.len();
        let wet = |p: &StripPoint| p.h > 0.0;
        if (k0 == 0 && wet(&pts[0])) || (k1 + 1 == n && wet(&pts[n - 1])) {
            return Err(EDGE);
        }
        // The segment being built, if a wet stretch is open.
        let mut open: Option<(Piece, Option<f64>)> = None;
        for i in k0..k1 {
            let (p0, p1) = (&pts[i], &pts[i + 1]);
            if p0.h.is_nan() || p1.h.is_nan() {
                if wet(p0) || wet(p1) {
                    return Err(EDGE);
                }
                continue;
            }
            if self.dry_whole(i, p0, p1) {
                continue;
            }
            let curvatures = self.intervals[i];
            self.parts(ws, pose, i, p0, p1, |a, b, si, w| {
                let c = Self::stiffness(stiffness, curvatures, a, b);
                self.add(ws, pose, Interval::new(a, b, w), c, si, &mut open, segments);
            })?;
        }
        if let Some(seg) = open.take() {
            segments.push(seg);
        }
        Ok(())
    }

    /// Whether interval i between the dry points `p0` and `p1` stays dry in one part: no step
    /// of the rail's curvature between them, and its cubic below zero by the bound of
    /// `wet_part` (taken with the same length as `parts` gives it). Most of the intervals a
    /// wet range holds are such, and are skipped before their parts, stiffness and cubic.
    #[inline]
    fn dry_whole(&self, i: usize, p0: &StripPoint, p1: &StripPoint) -> bool {
        if p0.h > 0.0 || p1.h > 0.0 {
            return false;
        }
        let si = self.s(i);
        let w = si + self.width(i) - si;
        let (m0, m1) = (p0.dh * w, p1.dh * w);
        if p0.h.max(p1.h) + (4.0 / 27.0) * (m0.max(0.0) - m1.min(0.0)) > 0.0 {
            return false;
        }
        let first = self.rail_junctions.partition_point(|j| j.0 <= p0.u);
        self.rail_junctions.get(first).is_none_or(|j| j.0 >= p1.u)
    }

    /// Interval i from `p0` to `p1` at `pose` in parts `f(a, b, S of a, length)`: split where a
    /// step of the rail's curvature lies between them (a point evaluated at the S whose rail
    /// coordinate is the step's, linear in u between the ends), whole elsewhere.
    pub(super) fn parts(
        &self,
        ws: &ProfileWheelset,
        pose: &WheelPose,
        i: usize,
        p0: &StripPoint,
        p1: &StripPoint,
        mut f: impl FnMut(&StripPoint, &StripPoint, f64, f64),
    ) -> Result<(), &'static str> {
        let (si, w) = (self.s(i), self.width(i));
        let first = self.rail_junctions.partition_point(|j| j.0 <= p0.u);
        let inside = self.rail_junctions[first..]
            .iter()
            .take_while(|j| j.0 < p1.u);
        let mut from = (*p0, si);
        for &(uj, _) in inside {
            let sm = si + w * (uj - p0.u) / (p1.u - p0.u);
            let pm = Self::point_at(ws, pose, sm).ok_or(EDGE)?;
            f(&from.0, &pm, from.1, sm - from.1);
            from = (pm, sm);
        }
        f(&from.0, p1, from.1, si + w - from.1);
        Ok(())
    }

    /// Adds the wet part of interval `iv` (starting at `si`, strip stiffness and curvatures
    /// `(c, A, B)`) to the open segment, closing it at a valley inside or where the stretch
    /// ends.
    #[allow(clippy::too_many_arguments)]
    fn add(
        &self,
        ws: &ProfileWheelset,
        pose: &WheelPose,
        iv: Interval,
        (c, a, b): (f64, f64, f64),
        si: f64,
        open: &mut Option<(Piece, Option<f64>)>,
        segments: &mut Vec<(Piece, Option<f64>)>,
    ) {
        let wet = |p: &StripPoint| p.h > 0.0;
        // The wet part [ta, tb] of the interval (in t ∈ [0, 1]).
        let Some((ta, tb)) = self.wet_part(ws, pose, &iv, si) else {
            return;
        };
        if ta >= tb {
            return;
        }
        let (p0, p1, w) = (iv.p0, iv.p1, iv.w);
        let iv = Interval { c, a, b, ..iv };
        let seg = open.get_or_insert((Piece::empty(si + ta * w), None));
        // The first valley inside the wet part, and the peaks before and after it (the ends'
        // values among them): a peak beyond the valley is the next segment's.
        let (crit, nc) = iv.criticals();
        let inside = || crit[..nc].iter().filter(|&&(t, _)| t > ta && t < tb);
        let cut_at = inside()
            .find(|&&(_, peak)| !peak)
            .map(|&(t, _)| (t, iv.h(t)));
        let mut before = if wet(p0) { p0.h } else { 0.0 };
        let mut after = if wet(p1) { p1.h } else { 0.0 };
        for &(t, _) in inside().filter(|&&(_, peak)| peak) {
            match cut_at {
                Some((tv, _)) if t > tv => after = after.max(iv.h(t)),
                _ => before = before.max(iv.h(t)),
            }
        }
        match cut_at {
            Some((tv, hv)) => {
                seg.0.peak = seg.0.peak.max(before);
                iv.integrate(ta, tv, si, &mut seg.0.int);
                seg.0.to = si + tv * w;
                let done = *seg;
                segments.push(done);
                let mut next = (Piece::empty(si + tv * w), Some(hv));
                next.0.peak = after;
                iv.integrate(tv, tb, si, &mut next.0.int);
                *open = Some(next);
            }
            None => {
                seg.0.peak = seg.0.peak.max(before).max(after);
                iv.integrate(ta, tb, si, &mut seg.0.int);
            }
        }
        if let Some(seg) = open.as_mut() {
            seg.0.to = si + tb * w;
        }
        // The stretch ends inside the interval or at a dry point.
        if (tb < 1.0 || !wet(p1))
            && let Some(seg) = open.take()
        {
            segments.push(seg);
        }
    }
}

/// Wheel `sigma`'s pose at lateral shift `y_m` on the rigid contact's roll plus `droll_rad`,
/// sunk `sink_m` below the rigid contact's height (for tests).
#[cfg(test)]
pub(super) fn pose_on_rigid(
    ws: &ProfileWheelset,
    sigma: f64,
    y_m: f64,
    droll_rad: f64,
    sink_m: f64,
) -> WheelPose {
    let row = ws.row(y_m).unwrap();
    let (sin_roll, cos_roll) = (row.roll_rad + droll_rad).sin_cos();
    WheelPose {
        sigma,
        base: sigma * y_m - ws.side(sigma).y_rail,
        sin_roll,
        cos_roll,
        height: row.centre_height_m - sink_m,
        reduction: 1.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::elastic::tests_support::s1002_on_60e1_1_40;

    /// An interval `walk` skips as dry (`dry_whole`) is one the full path finds dry: a single
    /// part whose `wet_part` is `None` (S1002/60E1 at 1:40, the left wheel at lateral shifts
    /// −10…10 mm on the rigid contact, sunk 0.1 mm).
    #[test]
    fn an_interval_skipped_as_dry_is_dry() {
        let e = s1002_on_60e1_1_40();
        let ws = e.wheelset();
        let strips = WheelStrips::new(ws, 1.0);
        let mut skipped = 0;
        for shift_mm in (-10..=10).map(f64::from) {
            let pose = pose_on_rigid(ws, 1.0, shift_mm * 1e-3, 0.0, 1e-4);
            let pts: Vec<_> = (0..strips.len())
                .map(|k| strips.point(ws, &pose, k))
                .collect();
            for k in 0..strips.len() - 1 {
                let (p0, p1) = (&pts[k], &pts[k + 1]);
                if p0.h.is_nan() || p1.h.is_nan() || !strips.dry_whole(k, p0, p1) {
                    continue;
                }
                skipped += 1;
                let mut parts = 0;
                strips
                    .parts(ws, &pose, k, p0, p1, |a, b, si, w| {
                        parts += 1;
                        let iv = Interval::new(a, b, w);
                        assert!(strips.wet_part(ws, &pose, &iv, si).is_none(), "{k}");
                    })
                    .unwrap();
                assert_eq!(parts, 1, "{k}");
            }
        }
        assert!(skipped > 1000, "{skipped}");
    }
}
