//! The rigid contact of a profile wheelset at a shift: the roll ψ that makes both wheels touch
//! (a bracketed root of the gap difference), each wheel's contact followed as up to four
//! branches of local minima from iterate to iterate and from shift to shift, checked by a scan of
//! the whole wheel, and the location of a jump of the contact point between two shifts
//! (docs/model.md §11).

use super::gap::Touch;
use super::table::JUMP_LOCATION_M;
use super::wheelset::ProfileWheelset;

/// Half-width of the first roll bracket around a guess of no particular quality (no roll), rad:
/// 0.5 mrad, the roll of a 1.5 cm shift on the paper's two-arc pair (dψ/dy ≈ 0.03 rad/m).
pub(super) const COLD_BRACKET_RAD: f64 = 5e-4;

/// Half-width of the first roll bracket around a roll extrapolated from the two previous shifts
/// of a table, rad: 20 µrad, above the extrapolation's error on a tread (a 0.05–0.1 mm step,
/// `ψ'' Δy²` < 1e-7 rad) and widened fourfold where the roll turns faster (flange contact).
pub(super) const WARM_BRACKET_RAD: f64 = 2e-5;

/// The contacts of one wheel followed while the roll is iterated: the samples of up to four
/// local minima of the gap (the previous contact, and touches found deeper by a check).
#[derive(Debug, Clone, Copy)]
pub(super) struct Branches {
    k: [usize; 4],
    n: usize,
}

impl Branches {
    pub(super) fn one(k: usize) -> Self {
        Self { k: [k; 4], n: 1 }
    }

    /// Follows sample k too (if new; when full, in place of the oldest after the first).
    pub(super) fn add(&mut self, k: usize) {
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
pub(super) struct Solved {
    pub(super) psi: f64,
    pub(super) z: f64,
    pub(super) left: Touch,
    pub(super) right: Touch,
}

impl Solved {
    pub(super) fn new(psi: f64, left: Touch, right: Touch) -> Self {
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

impl ProfileWheelset {
    /// The deepest of the followed contacts of wheel `sigma`, each walked by
    /// [`ProfileWheelset::touch_near`] from its own seed (the seeds stay: two walks that meet
    /// at one roll may part at another), and its sample.
    pub(super) fn touch_branches(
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
    pub(super) fn touch_near(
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
    pub(super) fn solve(&self, y: f64) -> Option<Solved> {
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
    pub(super) fn solve_from(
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
    pub(super) fn solve_exhaustive(
        &self,
        y: f64,
        guess: f64,
        gaps: &mut Vec<f64>,
    ) -> Option<Solved> {
        let psi = roll_root(guess, COLD_BRACKET_RAD, |psi| {
            Some(self.touch(1.0, y, psi, gaps)?.gap - self.touch(-1.0, y, psi, gaps)?.gap)
        })?;
        let (l, r) = (
            self.touch(1.0, y, psi, gaps)?,
            self.touch(-1.0, y, psi, gaps)?,
        );
        Some(Solved::new(psi, l, r))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::profile::track::{centred_offset, s1002_profile, uic60_profile};
    pub(super) fn s1002_on_60e1(beta: f64) -> ProfileWheelset {
        let rail = uic60_profile(beta).unwrap();
        let off = centred_offset(&rail, 1.435, 1.360).unwrap();
        ProfileWheelset::new(s1002_profile().unwrap(), rail, 0.45, 1.360, off)
    }

    /// The followed search (contacts walked from a hint, checked by a whole-wheel scan) finds
    /// what the exhaustive one finds (a whole-wheel scan at every roll iterate), at every shift
    /// of the default table, with and without hints, including across the jumps of S1002 on
    /// 60E1 (1:40: 0.2, 5.0, 6.3 mm; 1:20, 1:∞ their own).
    #[test]
    pub(super) fn followed_search_agrees_with_the_exhaustive_one() {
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
