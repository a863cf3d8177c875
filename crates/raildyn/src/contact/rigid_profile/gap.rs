//! The gap between a profiled wheel and its rail, for a wheelset at shift y and roll ψ: the gap
//! at a wheel point, its derivatives along the wheel, a scan of the whole wheel for the smallest
//! gap, and the refinement of a local minimum to a touch (docs/model.md §11).

use super::wheelset::ProfileWheelset;

/// Spacing of the wheel points scanned for the smallest gap, m; the minimum is then refined
/// between the neighbours of the best point (Newton on the gap's slope). 0.2 mm: 4× the
/// 0.05 mm spacing of the generated S1002 (the benchmark's `.prw` has 399 points, ≈0.3 mm
/// apart), chosen for speed; two touches closer than ≈0.4 mm merge into one.
pub(super) const SCAN_STEP_M: f64 = 2e-4;

/// Touches within this of the deepest one are separate contact points (two-point contact), m.
/// 1 µm: twice the ±0.5 µm ripple of the UIC 519 reference files (profiles.md), inside which
/// the deeper of two touches is an accident of the measurement.
pub(super) const TWO_POINT_M: f64 = 1e-6;

/// One wheel's contact at a solved position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Touch {
    pub(super) s_wheel: f64,
    pub(super) gap: f64,
    pub(super) two_point: bool,
    /// Index of the deepest wheel sample.
    pub(super) sample: usize,
}

impl ProfileWheelset {
    /// Gap of wheel `sigma` (+1 left, −1 right) over its rail, without the centre height, at the
    /// body-frame wheel coordinate S.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub(super) fn gap_at(
        &self,
        sigma: f64,
        y: f64,
        sp: f64,
        cp: f64,
        s: f64,
        zw: f64,
    ) -> Option<f64> {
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
    pub(super) fn sample_gap(&self, sigma: f64, y: f64, sp: f64, cp: f64, k: usize) -> f64 {
        let (s, zw) = self.side(sigma).samples[k];
        self.gap_at(sigma, y, sp, cp, s, zw).unwrap_or(f64::MAX)
    }

    /// Every wheel sample's gap into `gaps`; the index of the deepest (the last of equals), or
    /// `None` when it lies on the edge of where both profiles are defined (the true touch may
    /// lie beyond a profile's end: refused rather than reported at the edge).
    pub(super) fn scan(
        &self,
        sigma: f64,
        y: f64,
        sp: f64,
        cp: f64,
        gaps: &mut Vec<f64>,
    ) -> Option<usize> {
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
    pub(super) fn refine(
        &self,
        sigma: f64,
        y: f64,
        sp: f64,
        cp: f64,
        k: usize,
        g: [f64; 3],
    ) -> (f64, f64) {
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
    pub(super) fn gap_derivatives(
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
    pub(super) fn touch(&self, sigma: f64, y: f64, psi: f64, gaps: &mut Vec<f64>) -> Option<Touch> {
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
}
