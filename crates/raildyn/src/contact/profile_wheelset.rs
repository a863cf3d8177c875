//! A wheelset of two profiled wheels on two profiled rails, rigid contact with the wheelset roll
//! solved so that both wheels touch, tabulated over the lateral shift and interpolated as a
//! [`ContactGeometry`](super::ContactGeometry).
//!
//! Frames: track y to the left, z up. Each rail in its local frame (s toward its field side, z up,
//! origin at its top) has its origin at `±Y_r`; each wheel in the UIC 519 frame (S from the tape
//! circle toward the field side, z up, `r = r0 − z_w(S)`) has its tape circle at `±e_w` from the
//! wheelset centre (`e_w = back_to_back/2 + 70 mm`). For a shift y and roll ψ the vertical gap of
//! each wheel over its rail is minimised over S; the centre height makes the smaller of the two
//! gaps zero and ψ makes them equal (a bracketed root: the left gap grows with ψ, the right one
//! falls). Each wheel's contact is followed from iterate to iterate and from shift to shift, and
//! checked by a scan of the whole wheel at the solved roll (docs/model.md §11). The table over
//! the shift is `contact::profile_table`.

// The table lives in `profile_table`; its names stay reachable from here, where they were first.
pub use super::profile_table::{ContactJump, ContactTable, JUMP_LOCATION_M, JUMP_M, JUMP_RATE};
use super::{ContactCurvatures, WheelContact, WheelsetContact};
use crate::profile::Profile;

/// Spacing of the wheel points scanned for the smallest gap, m; the minimum is then refined
/// between the neighbours of the best point (Newton on the gap's slope). 0.2 mm: 4× the
/// 0.05 mm spacing of the generated S1002 (the benchmark's `.prw` has 399 points, ≈0.3 mm
/// apart), chosen for speed; two touches closer than ≈0.4 mm merge into one.
const SCAN_STEP_M: f64 = 2e-4;

/// Touches within this of the deepest one are separate contact points (two-point contact), m.
/// 1 µm: twice the ±0.5 µm ripple of the UIC 519 reference files (profiles.md), inside which
/// the deeper of two touches is an accident of the measurement.
const TWO_POINT_M: f64 = 1e-6;

/// Half-width of the first roll bracket around a guess of no particular quality (no roll), rad:
/// 0.5 mrad, the roll of a 1.5 cm shift on the paper's two-arc pair (dψ/dy ≈ 0.03 rad/m).
const COLD_BRACKET_RAD: f64 = 5e-4;

/// Half-width of the first roll bracket around a roll extrapolated from the two previous shifts
/// of a table, rad: 20 µrad, above the extrapolation's error on a tread (a 0.05–0.1 mm step,
/// `ψ'' Δy²` < 1e-7 rad) and widened fourfold where the roll turns faster (flange contact).
const WARM_BRACKET_RAD: f64 = 2e-5;

/// One wheel's contact at a solved position.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Touch {
    s_wheel: f64,
    gap: f64,
    two_point: bool,
    /// Index of the deepest wheel sample.
    sample: usize,
}

/// The contacts of one wheel followed while the roll is iterated: the samples of up to four
/// local minima of the gap (the previous contact, and touches found deeper by a check).
#[derive(Debug, Clone, Copy)]
struct Branches {
    k: [usize; 4],
    n: usize,
}

impl Branches {
    fn one(k: usize) -> Self {
        Self { k: [k; 4], n: 1 }
    }

    /// Follows sample k too (if new; when full, in place of the oldest after the first).
    fn add(&mut self, k: usize) {
        if self.k[..self.n].contains(&k) {
            return;
        }
        if self.n < self.k.len() {
            self.k[self.n] = k;
            self.n += 1;
        } else {
            self.k.copy_within(2.., 1);
            self.k[self.k.len() - 1] = k;
        }
    }
}

/// A solved rigid contact: roll ψ (rad), centre height (m) and both wheels' touches.
#[derive(Debug, Clone, Copy)]
struct Solved {
    psi: f64,
    z: f64,
    left: Touch,
    right: Touch,
}

impl Solved {
    fn new(psi: f64, left: Touch, right: Touch) -> Self {
        Self {
            psi,
            z: -left.gap.min(right.gap),
            left,
            right,
        }
    }
}

/// The root of the gap difference `diff(ψ)` (left gap minus right gap, increasing in ψ), rad:
/// bracketed from ±`width` around `guess`, widened fourfold until the sign changes (up to
/// ±0.4 rad), then Illinois (regula falsi with halving of the stale end): the difference is
/// nearly linear in ψ, so a few steps suffice, and bracketed, it cannot run away at a jump.
fn roll_root(guess: f64, width: f64, mut diff: impl FnMut(f64) -> Option<f64>) -> Option<f64> {
    let mut w = width;
    let (mut a, mut b, mut fa, mut fb) = loop {
        let (fa, fb) = (diff(guess - w), diff(guess + w));
        if let (Some(fa), Some(fb)) = (fa, fb) {
            if fa.signum() != fb.signum() {
                break (guess - w, guess + w, fa, fb);
            }
        }
        w *= 4.0;
        if w > 0.4 {
            return None;
        }
    };
    let mut side = 0i8;
    for _ in 0..100 {
        let m = if fb != fa {
            b - fb * (b - a) / (fb - fa)
        } else {
            0.5 * (a + b)
        };
        let m = if m > a && m < b { m } else { 0.5 * (a + b) };
        let fm = diff(m)?;
        if fm == 0.0 {
            return Some(m);
        }
        if fm.signum() == fa.signum() {
            a = m;
            fa = fm;
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        } else {
            b = m;
            fb = fm;
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
        if b - a < 1e-12 || fm.abs() < 1e-13 {
            return Some(m);
        }
    }
    Some(0.5 * (a + b))
}

/// One wheel on its rail, for [`ProfileWheelset::asymmetric`].
#[derive(Debug, Clone)]
pub struct WheelOnRail {
    /// Wheel profile (UIC 519 frame, S from the tape circle toward the field side, z up).
    pub wheel: Profile,
    /// Rail profile (its inclined local frame, s from the top toward the field side, z up).
    pub rail: Profile,
    /// `r0`, tape-circle radius of this wheel, m.
    pub rolling_radius_m: f64,
    /// The tape circle relative to the rail's top in the rail's frame when the wheelset is
    /// centred (`profile::track::centred_offset`), m.
    pub rail_offset_m: f64,
}

#[derive(Debug, Clone)]
struct Side {
    wheel: Profile,
    rail: Profile,
    r0: f64,
    y_rail: f64,
    /// Wheel points (S, z_w) sampled once.
    samples: Vec<(f64, f64)>,
}

impl Side {
    fn new(w: WheelOnRail, e_w: f64) -> Self {
        let (a, b) = w.wheel.range();
        let n = ((b - a) / SCAN_STEP_M).ceil() as usize;
        let samples = (0..=n)
            .filter_map(|k| {
                let s = (a + k as f64 * SCAN_STEP_M).min(b);
                w.wheel.eval(s).map(|e| (s, e.0))
            })
            .collect();
        Self {
            y_rail: e_w - w.rail_offset_m,
            wheel: w.wheel,
            rail: w.rail,
            r0: w.rolling_radius_m,
            samples,
        }
    }
}

/// A wheelset with profiled wheels on profiled rails; left and right may differ (profiles,
/// radii, rail inclinations), each side given in its own mirrored frame.
#[derive(Debug, Clone)]
pub struct ProfileWheelset {
    left: Side,
    right: Side,
    e_w: f64,
    /// Height of the rail tops below the wheelset's reference, m (any constant common to both).
    r_ref: f64,
}

impl ProfileWheelset {
    /// Both sides alike (mirrored). `rail_offset_m`: the wheel's tape circle relative to the
    /// rail's top in the rail's local frame when centred (`profile::track::centred_offset`).
    pub fn new(
        wheel: Profile,
        rail: Profile,
        r0: f64,
        back_to_back_m: f64,
        rail_offset_m: f64,
    ) -> Self {
        let side = WheelOnRail {
            wheel,
            rail,
            rolling_radius_m: r0,
            rail_offset_m,
        };
        Self::asymmetric(side.clone(), side, back_to_back_m)
    }

    /// Left and right given separately.
    pub fn asymmetric(left: WheelOnRail, right: WheelOnRail, back_to_back_m: f64) -> Self {
        let e_w = back_to_back_m / 2.0 + 0.070;
        let r_ref = left.rolling_radius_m;
        Self {
            left: Side::new(left, e_w),
            right: Side::new(right, e_w),
            e_w,
            r_ref,
        }
    }

    fn side(&self, sigma: f64) -> &Side {
        if sigma > 0.0 { &self.left } else { &self.right }
    }

    /// Gap of wheel `sigma` (+1 left, −1 right) over its rail, without the centre height, at the
    /// body-frame wheel coordinate S.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    fn gap_at(&self, sigma: f64, y: f64, sp: f64, cp: f64, s: f64, zw: f64) -> Option<f64> {
        let side = self.side(sigma);
        // (b_y, b_z) = (σ(e_w + S), z_w − r0) turned by ψ and shifted by y; the rail's local
        // coordinate u = σ·y_t − Y_r, expanded (σ² = 1).
        let (lateral, bz) = (self.e_w + s, zw - side.r0);
        let u = (sigma * y - side.y_rail) + lateral * cp - sigma * bz * sp;
        let zt = sigma * lateral * sp + bz * cp;
        let zr = side.rail.height(u)? - self.r_ref;
        Some(zt - zr)
    }

    /// Gap at the k-th wheel sample (`f64::MAX` where the wheel point is not over the rail).
    #[inline]
    fn sample_gap(&self, sigma: f64, y: f64, sp: f64, cp: f64, k: usize) -> f64 {
        let (s, zw) = self.side(sigma).samples[k];
        self.gap_at(sigma, y, sp, cp, s, zw).unwrap_or(f64::MAX)
    }

    /// Every wheel sample's gap into `gaps`; the index of the deepest (the last of equals), or
    /// `None` when it lies on the edge of where both profiles are defined (the true touch may
    /// lie beyond a profile's end: refused rather than reported at the edge).
    fn scan(&self, sigma: f64, y: f64, sp: f64, cp: f64, gaps: &mut Vec<f64>) -> Option<usize> {
        let side = self.side(sigma);
        let n = side.samples.len();
        let mut best = (f64::MAX, 0usize);
        gaps.clear();
        gaps.resize(n, f64::MAX);
        for (k, (g, &(s, zw))) in gaps.iter_mut().zip(&side.samples).enumerate() {
            *g = self.gap_at(sigma, y, sp, cp, s, zw).unwrap_or(f64::MAX);
            // The last of equal gaps, as a local minimum is defined.
            if *g <= best.0 && *g != f64::MAX {
                best = (*g, k);
            }
        }
        let k = best.1;
        let interior = best.0 != f64::MAX
            && k > 0
            && k + 1 < n
            && gaps[k - 1] != f64::MAX
            && gaps[k + 1] != f64::MAX;
        interior.then_some(k)
    }

    /// The minimum between the neighbours of sample k (`g`: the gaps of samples k − 1, k, k + 1):
    /// `(S*, gap*)`, the gap no deeper than the sample's. Newton on dg/dS = 0 from the vertex of
    /// the three samples' parabola, with the splines' derivatives (a root of the slope is found
    /// to ~1e-13 m, where a search on the gap's value stalls at its round-off, ~1e-8 m in close
    /// conformity); golden section where the gap is not convex or a step leaves the neighbours'
    /// interval.
    #[allow(clippy::too_many_arguments)]
    fn refine(&self, sigma: f64, y: f64, sp: f64, cp: f64, k: usize, g: [f64; 3]) -> (f64, f64) {
        let side = self.side(sigma);
        let g_k = g[1];
        let (lo, hi) = (side.samples[k - 1].0, side.samples[k + 1].0);
        // From the vertex of the parabola through the three samples (the gap need not be convex
        // at the middle sample itself; it is, near the minimum).
        let mut s = {
            let (x0, x1, x2) = (lo, side.samples[k].0, hi);
            let (p, q) = ((x1 - x0) * (g[1] - g[2]), (x1 - x2) * (g[1] - g[0]));
            let v = x1 - 0.5 * ((x1 - x0) * p - (x1 - x2) * q) / (p - q);
            if v > lo && v < hi { v } else { x1 }
        };
        for _ in 0..12 {
            let Some((g, g1, g2)) = self.gap_derivatives(sigma, y, sp, cp, s) else {
                break;
            };
            if g2.is_nan() || g2 <= 0.0 {
                break;
            }
            let next = s - g1 / g2;
            if !(next > lo && next < hi) {
                break;
            }
            let step = (next - s).abs();
            s = next;
            if step < 1e-13 {
                return (s, g.min(g_k));
            }
        }
        let mut f = |s: f64| {
            side.wheel
                .height(s)
                .and_then(|zw| self.gap_at(sigma, y, sp, cp, s, zw))
                .unwrap_or(f64::MAX)
        };
        // 40 steps shrink the 0.4 mm bracket to 1.7e-12 m; a flat (non-convex) minimum is not
        // located better than that by its gap's value anyway.
        let s_star = crate::numerics::golden::minimise(&mut f, lo, hi, 40);
        (s_star, f(s_star).min(g_k))
    }

    /// The gap g and its first and second derivatives with respect to S at wheel point S.
    /// With `(b_y, b_z) = (σ(e_w + S), −r0 + z_w(S))` in the wheelset frame, the track-frame point
    /// `y_t = y + b_y cos ψ − b_z sin ψ`, `z_t = b_y sin ψ + b_z cos ψ`, the rail's local
    /// `u = σ y_t − Y_r` and `g = z_t − z_r(u) + r_ref`:
    /// `g' = z_t' − z_r'(u) u'`, `g'' = z_t'' − z_r''(u) u'² − z_r'(u) u''`, where
    /// `u' = cos ψ − σ z_w' sin ψ`, `u'' = −σ z_w'' sin ψ`, `z_t' = σ sin ψ + z_w' cos ψ`,
    /// `z_t'' = z_w'' cos ψ`.
    fn gap_derivatives(
        &self,
        sigma: f64,
        y: f64,
        sp: f64,
        cp: f64,
        s: f64,
    ) -> Option<(f64, f64, f64)> {
        let side = self.side(sigma);
        let (zw, zw1, zw2) = side.wheel.derivatives(s)?;
        let (by, bz) = (sigma * (self.e_w + s), -side.r0 + zw);
        let yt = y + by * cp - bz * sp;
        let zt = by * sp + bz * cp;
        let u = sigma * yt - side.y_rail;
        let (zr, zr1, zr2) = side.rail.derivatives(u)?;
        let du = cp - sigma * zw1 * sp;
        let ddu = -sigma * zw2 * sp;
        let dzt = sigma * sp + zw1 * cp;
        let ddzt = zw2 * cp;
        Some((
            zt - (zr - self.r_ref),
            dzt - zr1 * du,
            ddzt - zr2 * du * du - zr1 * ddu,
        ))
    }

    /// Smallest gap of wheel `sigma` and where it is, from a scan of the whole wheel.
    /// `gaps`: scratch for the scanned gaps, reused across calls.
    fn touch(&self, sigma: f64, y: f64, psi: f64, gaps: &mut Vec<f64>) -> Option<Touch> {
        let (sp, cp) = psi.sin_cos();
        let side = self.side(sigma);
        let k0 = self.scan(sigma, y, sp, cp, gaps)?;
        let local_minimum = |k: usize| {
            gaps[k] <= gaps[k - 1]
                && gaps[k] < gaps[k + 1]
                && gaps[k - 1] != f64::MAX
                && gaps[k + 1] != f64::MAX
        };
        // The deepest sample's minimum, or another local minimum whose refined gap is deeper
        // (samples within the two-point tolerance of the deepest may hide a deeper minimum
        // between them): the deepest touch, not the deepest sample.
        let three = |j: usize| [gaps[j - 1], gaps[j], gaps[j + 1]];
        let (mut k, (mut s_star, mut g_star)) = (k0, self.refine(sigma, y, sp, cp, k0, three(k0)));
        for j in 1..gaps.len() - 1 {
            if j != k0 && gaps[j] - gaps[k0] <= TWO_POINT_M && local_minimum(j) {
                let (s, g) = self.refine(sigma, y, sp, cp, j, three(j));
                if g < g_star || (g == g_star && j > k) {
                    (k, s_star, g_star) = (j, s, g);
                }
            }
        }
        // Other local minima as deep (within the tolerance) and away from this one: two points.
        let two_point = (1..gaps.len() - 1).any(|j| {
            gaps[j] - g_star <= TWO_POINT_M
                && local_minimum(j)
                && (side.samples[j].0 - s_star).abs() > 1e-3
        });
        Some(Touch {
            s_wheel: s_star,
            gap: g_star,
            two_point,
            sample: k,
        })
    }

    /// The deepest of the followed contacts of wheel `sigma`, each walked by
    /// [`ProfileWheelset::touch_near`] from its own seed (the seeds stay: two walks that meet
    /// at one roll may part at another), and its sample.
    fn touch_branches(
        &self,
        sigma: f64,
        y: f64,
        psi: f64,
        b: &Branches,
        gaps: &mut Vec<f64>,
    ) -> Option<(f64, usize)> {
        let mut best = (f64::MAX, usize::MAX);
        for &seed in &b.k[..b.n] {
            let mut k = seed;
            let g = self.touch_near(sigma, y, psi, &mut k, gaps)?;
            if g < best.0 || (g == best.0 && k > best.1) {
                best = (g, k);
            }
        }
        Some(best)
    }

    /// The gap of the local minimum reached by walking downhill over the wheel samples from
    /// `*k` (left at that minimum's sample): the branch of one contact point, followed while
    /// the roll is iterated. Where the walk reaches the edge of the profiles' overlap, the
    /// deepest touch of a whole-wheel scan instead (`gaps` its scratch); `None` if that too lies
    /// on an edge.
    fn touch_near(
        &self,
        sigma: f64,
        y: f64,
        psi: f64,
        k: &mut usize,
        gaps: &mut Vec<f64>,
    ) -> Option<f64> {
        let (sp, cp) = psi.sin_cos();
        let n = self.side(sigma).samples.len();
        let mut i = (*k).clamp(1, n.checked_sub(2)?);
        let mut g = self.sample_gap(sigma, y, sp, cp, i);
        let mut left = self.sample_gap(sigma, y, sp, cp, i - 1);
        let mut right = self.sample_gap(sigma, y, sp, cp, i + 1);
        // To a local minimum as `touch` defines one, `g_k ≤ g_{k−1}` and `g_k < g_{k+1}`: the
        // last of equal gaps (flat stretches exist in conformal flange contact).
        while left < g && i > 1 {
            i -= 1;
            (right, g) = (g, left);
            left = self.sample_gap(sigma, y, sp, cp, i - 1);
        }
        while right <= g && right != f64::MAX && i + 2 < n {
            i += 1;
            (left, g) = (g, right);
            right = self.sample_gap(sigma, y, sp, cp, i + 1);
        }
        if g == f64::MAX || left == f64::MAX || right == f64::MAX || left < g || right <= g {
            // The branch ran off the profiles' overlap at this roll: the whole wheel decides.
            let t = self.touch(sigma, y, psi, gaps)?;
            *k = t.sample;
            return Some(t.gap);
        }
        *k = i;
        Some(self.refine(sigma, y, sp, cp, i, [left, g, right]).1)
    }

    /// Where wheel `sigma`'s contact jumps between two shifts `a` and `b` (each `(y, ψ, contact
    /// samples)`): from the touch followed from `a`'s sample (A) to the one followed from `b`'s
    /// (B). Bisection on which of the two is deeper at the roll solved with both followed (walks
    /// only, no whole-wheel scan), to a bracket of [`JUMP_LOCATION_M`]: `(y0, k0, y1, k1)`, at y0
    /// A is the deeper (walked to sample k0), at y1 B (k1). Where the two walks meet, one touch
    /// has no minimum of its own there and the other one counts as the deeper. `None` when A is
    /// not the deeper at `a` or B not at `b` (the caller then halves with whole-wheel checks).
    #[allow(clippy::type_complexity)]
    pub(super) fn branch_crossing(
        &self,
        sigma: f64,
        a: (f64, f64, (usize, usize)),
        b: (f64, f64, (usize, usize)),
        gaps: &mut Vec<f64>,
    ) -> Option<(f64, usize, f64, usize)> {
        let (mut left, mut right) = (Branches::one(a.2.0), Branches::one(a.2.1));
        left.add(b.2.0);
        right.add(b.2.1);
        let (ka, kb) = if sigma > 0.0 {
            (a.2.0, b.2.0)
        } else {
            (a.2.1, b.2.1)
        };
        // (gap of B minus gap of A where both have a minimum of their own, B is the deeper,
        // roll, the deeper touch's sample) at shift y.
        // The roll at a shift between two solved ones lies between their rolls (the roll is
        // monotone in the shift): that is the first bracket.
        let mut deeper =
            |y: f64, (p0, p1): (f64, f64)| -> Option<(Option<f64>, bool, f64, usize)> {
                let guess = 0.5 * (p0 + p1);
                let width = (0.5 * (p1 - p0).abs()).max(1e-9);
                let psi = roll_root(guess, width, |psi| {
                    Some(
                        self.touch_branches(1.0, y, psi, &left, gaps)?.0
                            - self.touch_branches(-1.0, y, psi, &right, gaps)?.0,
                    )
                })?;
                let (mut ia, mut ib) = (ka, kb);
                let ga = self.touch_near(sigma, y, psi, &mut ia, gaps)?;
                let gb = self.touch_near(sigma, y, psi, &mut ib, gaps)?;
                if ia == ib {
                    let b_own = ia.abs_diff(kb) < ia.abs_diff(ka);
                    return Some((None, b_own, psi, ia));
                }
                Some(if gb < ga {
                    (Some(gb - ga), true, psi, ib)
                } else {
                    (Some(gb - ga), false, psi, ia)
                })
            };
        let (mut y0, mut y1) = (a.0, b.0);
        let (mut h0, b_at_a, mut p0, mut k0) = deeper(y0, (a.1, a.1))?;
        let (mut h1, b_at_b, mut p1, mut k1) = deeper(y1, (b.1, b.1))?;
        if b_at_a || !b_at_b {
            return None;
        }
        // Regula falsi with the Illinois halving where both ends have the difference, else
        // bisection.
        let mut side = 0i8;
        while y1 - y0 > JUMP_LOCATION_M {
            let m = match (h0, h1) {
                (Some(f0), Some(f1)) if f0 != f1 => {
                    let m = y1 - f1 * (y1 - y0) / (f1 - f0);
                    if m > y0 && m < y1 { m } else { 0.5 * (y0 + y1) }
                }
                _ => 0.5 * (y0 + y1),
            };
            let (hm, b_deeper, pm, km) = deeper(m, (p0, p1))?;
            if b_deeper {
                (y1, h1, p1, k1) = (m, hm, pm, km);
                if side == 1 {
                    h0 = h0.map(|f| 0.5 * f);
                }
                side = 1;
            } else {
                (y0, h0, p0, k0) = (m, hm, pm, km);
                if side == -1 {
                    h1 = h1.map(|f| 0.5 * f);
                }
                side = -1;
            }
        }
        Some((y0, k0, y1, k1))
    }

    /// The rigid contact at shift y: roll solved on the gap difference, from no roll.
    fn solve(&self, y: f64) -> Option<Solved> {
        let mut gaps = Vec::new();
        self.solve_from(y, 0.0, &[], &mut gaps)
    }

    /// The rigid contact at shift y with the roll searched around `guess` (rad), each wheel's
    /// contact followed from the samples of `hints` (pairs left, right: a neighbouring shift's
    /// contacts; from a scan at the guess when empty). The gap difference is monotone in ψ (the
    /// left gap grows, the right one falls), so its root is unique and guess and hints only save
    /// work: the contact found is checked by a scan of both whole wheels at the solved roll, and
    /// solved again, following that scan's contacts too, when a deeper touch has appeared
    /// elsewhere (a jump of the contact point); after three such rounds, the roll is solved with
    /// a whole-wheel scan at every step, as at first principles.
    fn solve_from(
        &self,
        y: f64,
        guess: f64,
        hints: &[(usize, usize)],
        gaps: &mut Vec<f64>,
    ) -> Option<Solved> {
        let (mut left, mut right) = match hints {
            [] => {
                let (sp, cp) = guess.sin_cos();
                (
                    Branches::one(self.scan(1.0, y, sp, cp, gaps)?),
                    Branches::one(self.scan(-1.0, y, sp, cp, gaps)?),
                )
            }
            [first, rest @ ..] => {
                let (mut l, mut r) = (Branches::one(first.0), Branches::one(first.1));
                for h in rest {
                    l.add(h.0);
                    r.add(h.1);
                }
                (l, r)
            }
        };
        let mut psi_guess = guess;
        let mut width = if !hints.is_empty() {
            WARM_BRACKET_RAD
        } else {
            COLD_BRACKET_RAD
        };
        for _ in 0..3 {
            let Some(psi) = roll_root(psi_guess, width, |psi| {
                Some(
                    self.touch_branches(1.0, y, psi, &left, gaps)?.0
                        - self.touch_branches(-1.0, y, psi, &right, gaps)?.0,
                )
            }) else {
                break;
            };
            let (l, r) = (
                self.touch(1.0, y, psi, gaps)?,
                self.touch(-1.0, y, psi, gaps)?,
            );
            // The followed contacts at the solved roll, against the whole-wheel scans'.
            let kl = self.touch_branches(1.0, y, psi, &left, gaps).map(|t| t.1);
            let kr = self.touch_branches(-1.0, y, psi, &right, gaps).map(|t| t.1);
            if (kl, kr) == (Some(l.sample), Some(r.sample)) {
                return Some(Solved::new(psi, l, r));
            }
            // A deeper touch elsewhere: follow it too, so that the gap of each wheel is the
            // least over its contacts and the root is that of the whole-wheel function.
            left.add(l.sample);
            right.add(r.sample);
            psi_guess = psi;
            width = WARM_BRACKET_RAD;
        }
        self.solve_exhaustive(y, guess, gaps)
    }

    /// The rigid contact at shift y with a scan of both whole wheels at every step of the roll.
    fn solve_exhaustive(&self, y: f64, guess: f64, gaps: &mut Vec<f64>) -> Option<Solved> {
        let psi = roll_root(guess, COLD_BRACKET_RAD, |psi| {
            Some(self.touch(1.0, y, psi, gaps)?.gap - self.touch(-1.0, y, psi, gaps)?.gap)
        })?;
        let (l, r) = (
            self.touch(1.0, y, psi, gaps)?,
            self.touch(-1.0, y, psi, gaps)?,
        );
        Some(Solved::new(psi, l, r))
    }

    fn wheel_contact(
        &self,
        t: &Touch,
        sigma: f64,
        y: f64,
        psi: f64,
    ) -> Option<(WheelContact, bool)> {
        let side = self.side(sigma);
        let (zw, dzw, kw) = side.wheel.eval(t.s_wheel)?;
        let (sp, cp) = psi.sin_cos();
        let (by, bz) = (sigma * (self.e_w + t.s_wheel), -side.r0 + zw);
        let local = sigma * (y + by * cp - bz * sp) - side.y_rail;
        let (_, dzr, kr) = side.rail.eval(local)?;
        let r = side.r0 - zw;
        let delta = dzr.atan();
        Some((
            WheelContact {
                rolling_radius_m: r,
                lateral_position_m: self.e_w + t.s_wheel,
                contact_angle_rad: delta,
                longitudinal_position_m: 0.0,
                curvatures: Some(ContactCurvatures {
                    wheel_rolling_per_m: dzw.atan().cos() / r,
                    // Seen from the rail: a wheel surface curving like the rail crown
                    // (z'' < 0) is concave toward it, −1/R as for the two-arc wheel.
                    wheel_lateral_per_m: kw,
                    rail_rolling_per_m: 0.0,
                    rail_lateral_per_m: -kr,
                }),
            },
            t.two_point,
        ))
    }

    /// The full contact row at shift y, computed (not interpolated): positions on wheel and rail
    /// and the two-point flags besides the contact. `None` where the profiles do not touch inside
    /// their ranges.
    pub fn row(&self, y: f64) -> Option<ProfileRow> {
        let Solved {
            psi,
            z,
            left: l,
            right: r,
        } = self.solve(y)?;
        let side = |t: &Touch, sigma: f64| -> Option<ProfileWheelRow> {
            let (contact, two_point) = self.wheel_contact(t, sigma, y, psi)?;
            let (sp, cp) = psi.sin_cos();
            let s = self.side(sigma);
            let zw = s.wheel.eval(t.s_wheel)?.0;
            let (by, bz) = (sigma * (self.e_w + t.s_wheel), -s.r0 + zw);
            Some(ProfileWheelRow {
                contact,
                wheel_position_m: t.s_wheel,
                rail_position_m: sigma * (y + by * cp - bz * sp) - s.y_rail,
                two_point,
            })
        };
        Some(ProfileRow {
            y_m: y,
            roll_rad: psi,
            centre_height_m: z,
            left: side(&l, 1.0)?,
            right: side(&r, -1.0)?,
        })
    }

    /// The contact at shift y (no yaw): `(contact, two-point left, two-point right)`.
    pub fn contact_at(&self, y: f64) -> Option<(WheelsetContact, bool, bool)> {
        self.contact_from(y, 0.0)
    }

    /// [`ProfileWheelset::contact_at`] with the roll searched around `guess` (rad): the same
    /// result, faster when the guess is close (a neighbouring shift's roll).
    pub fn contact_from(&self, y: f64, guess: f64) -> Option<(WheelsetContact, bool, bool)> {
        let mut gaps = Vec::new();
        self.contact_tracked(y, guess, &[], &mut gaps)
            .map(|(c, _)| c)
    }

    /// [`ProfileWheelset::contact_from`] with the contacts followed from `hints` (neighbouring
    /// shifts' contact samples); returns this shift's for the next.
    pub(super) fn contact_tracked(
        &self,
        y: f64,
        guess: f64,
        hints: &[(usize, usize)],
        gaps: &mut Vec<f64>,
    ) -> Option<(ContactWithFlags, (usize, usize))> {
        let Solved {
            psi,
            z,
            left: l,
            right: r,
        } = self.solve_from(y, guess, hints, gaps)?;
        let (left, tl) = self.wheel_contact(&l, 1.0, y, psi)?;
        let (right, tr) = self.wheel_contact(&r, -1.0, y, psi)?;
        Some((
            (
                WheelsetContact {
                    roll_rad: psi,
                    centre_height_m: z,
                    left,
                    right,
                },
                tl,
                tr,
            ),
            (l.sample, r.sample),
        ))
    }
}

/// A contact with its two-point flags (left, right).
pub(super) type ContactWithFlags = (WheelsetContact, bool, bool);

/// One wheel's contact in a [`ProfileRow`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProfileWheelRow {
    /// The contact (radius, angle, lateral position from the wheelset centre, curvatures).
    pub contact: WheelContact,
    /// S of the contact on the wheel profile (UIC 519 frame, from the tape circle), m.
    pub wheel_position_m: f64,
    /// s of the contact on the rail profile (its local inclined frame, from its top), m.
    pub rail_position_m: f64,
    /// A second touch within 1 µm elsewhere on this wheel.
    pub two_point: bool,
}

/// The contact of both wheels at one shift, as computed by [`ProfileWheelset::row`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProfileRow {
    /// Lateral shift of the wheelset, m.
    pub y_m: f64,
    /// Roll ψ, rad.
    pub roll_rad: f64,
    /// Height of the wheelset centre over its height when the gap closes at y = 0 is *not*
    /// subtracted here: the raw centre height in the track frame, m.
    pub centre_height_m: f64,
    /// Left wheel.
    pub left: ProfileWheelRow,
    /// Right wheel.
    pub right: ProfileWheelRow,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::profile::track::{centred_offset, s1002_profile, uic60_profile};
    fn s1002_on_60e1(beta: f64) -> ProfileWheelset {
        let rail = uic60_profile(beta).unwrap();
        let off = centred_offset(&rail, 1.435, 1.360).unwrap();
        ProfileWheelset::new(s1002_profile().unwrap(), rail, 0.45, 1.360, off)
    }

    /// The followed search (contacts walked from a hint, checked by a whole-wheel scan) finds
    /// what the exhaustive one finds (a whole-wheel scan at every roll iterate), at every shift
    /// of the default table, with and without hints, including across the jumps of S1002 on
    /// 60E1 (1:40: 0.2, 5.0, 6.3 mm; 1:20, 1:∞ their own).
    #[test]
    fn followed_search_agrees_with_the_exhaustive_one() {
        for beta in [1.0f64 / 40.0, 1.0 / 20.0, 0.0] {
            let ws = s1002_on_60e1(beta.atan());
            let mut gaps = Vec::new();
            let (mut guess, mut hint) = (0.0, None);
            let mut worst = [0.0f64; 3];
            for i in -200..=200 {
                let y = i as f64 * 5e-5;
                let full = ws.solve_exhaustive(y, 0.0, &mut gaps).unwrap();
                let cold = ws.solve_from(y, 0.0, &[], &mut gaps).unwrap();
                let warm = ws.solve_from(y, guess, hint.as_slice(), &mut gaps).unwrap();
                for got in [cold, warm] {
                    worst[0] = worst[0].max((got.psi - full.psi).abs());
                    worst[1] = worst[1].max((got.left.s_wheel - full.left.s_wheel).abs());
                    worst[2] = worst[2].max((got.right.s_wheel - full.right.s_wheel).abs());
                }
                (guess, hint) = (warm.psi, Some((warm.left.sample, warm.right.sample)));
            }
            // Measured: ψ within 5e-13 rad (the roll root's tolerance), S within 1.6e-8 m (the
            // round-off floor of the gap minimisation in close conformity). Asserted at a tenth
            // of the acceptance of the two-arc check (1e-6 m, 1e-5 rad).
            assert!(
                worst[0] < 1e-6 && worst[1] < 1e-7 && worst[2] < 1e-7,
                "β {beta}: {worst:?}"
            );
        }
    }
}
