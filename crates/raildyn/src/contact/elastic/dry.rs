//! The dry test of the elastic contact's strips (`contact::elastic::strips`, docs/model.md
//! §12.2): which stretches of a wheel's strip points may touch the rail at a pose, so that the
//! others are not evaluated.
//!
//! The points are grouped in blocks of [`BLOCK`], each block in sub-blocks of [`SUB`]. A group
//! is dry where the lowest corner of its points' extent (lateral, height) in track axes lies
//! above the highest rail in the bins of [`RAIL_BIN_M`] under that extent: a lower bound of the
//! gap at each of its points. A block that may be wet is tested again by its sub-blocks; a wet
//! range holds the sub-blocks that may be wet and the dry point on either side, so that the
//! cubic of every interval reaching a wet point is built from evaluated points.

use super::strips::WheelPose;
use crate::profile::Profile;

/// Points per block of the dry test.
const BLOCK: usize = 16;

/// Points per sub-block: a block that may be wet is tested again in parts of this many points.
/// 4 of 2, 4 and 8 the cheapest on cold curving solves (docs/PERFORMANCE.md, "Elastic
/// multi-point contact").
const SUB: usize = 4;

/// Width of the rail's bins for the dry test (the highest rail in each), m.
const RAIL_BIN_M: f64 = 5e-4;

/// Its inverse, 1/m (a product instead of a division per test; the bins' margin covers the
/// rounding at their edges).
const PER_BIN_M: f64 = 1.0 / RAIL_BIN_M;

/// The extents of one wheel's blocks and sub-blocks, and the rail's bins.
#[derive(Debug, Clone)]
pub(super) struct DryTest {
    /// Per block: lateral min, max, `z_w − r0` min, max.
    blocks: Vec<[f64; 4]>,
    /// The same per sub-block (a block holds `BLOCK / SUB` of them).
    subblocks: Vec<[f64; 4]>,
    /// The rail's local u of bin 0, and the highest rail height in each bin (with a margin
    /// for the spline between its samples), m.
    rail_u0: f64,
    rail_max: Vec<f64>,
    /// Number of points.
    n: usize,
}

/// The extent (lateral min, max, `z_w − r0` min, max) of each group of `size` points.
fn extents(points: &[[f64; 3]], size: usize) -> Vec<[f64; 4]> {
    let empty = [
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    ];
    points
        .chunks(size)
        .map(|c| {
            c.iter().fold(empty, |m, p| {
                [
                    m[0].min(p[0]),
                    m[1].max(p[0]),
                    m[2].min(p[1]),
                    m[3].max(p[1]),
                ]
            })
        })
        .collect()
}

impl DryTest {
    /// The test for the wheel's points `[e_w + S, z_w − r0, dz_w/dS]` over `rail`.
    pub(super) fn new(points: &[[f64; 3]], rail: &Profile) -> Self {
        let (u_lo, u_hi) = rail.range();
        let bins = ((u_hi - u_lo) / RAIL_BIN_M).ceil().max(1.0) as usize;
        let rail_max = (0..bins)
            .map(|j| {
                let lo = u_lo + j as f64 * RAIL_BIN_M;
                (0..=32)
                    .filter_map(|i| rail.height((lo + i as f64 * RAIL_BIN_M / 32.0).min(u_hi)))
                    .fold(f64::NEG_INFINITY, f64::max)
                    + 1e-8
            })
            .collect();
        Self {
            blocks: extents(points, BLOCK),
            subblocks: extents(points, SUB),
            rail_u0: u_lo,
            rail_max,
            n: points.len(),
        }
    }

    /// Whether the points of extent `bx` may be wet at the pose: the lowest of its corners
    /// against the highest rail in the bins under them.
    #[inline]
    fn maybe_wet(&self, pose: &WheelPose, ws_r_ref: f64, bx: &[f64; 4]) -> bool {
        let (sp, cp, sigma) = (pose.sin_roll, pose.cos_roll, pose.sigma);
        let bins = self.rail_max.len();
        // u = base + lat·cos ψ − σ·bz·sin ψ and zt = σ·lat·sin ψ + bz·cos ψ are linear in the
        // corner: each extreme lies at the corner the coefficients' signs pick.
        let pick = |coefficient: f64, lo: f64, hi: f64| {
            if coefficient >= 0.0 {
                (lo, hi)
            } else {
                (hi, lo)
            }
        };
        let (lat_lo, lat_hi) = pick(cp, bx[0], bx[1]);
        let (bz_lo, bz_hi) = pick(-sigma * sp, bx[2], bx[3]);
        let u_min = pose.base + lat_lo * cp - sigma * bz_lo * sp;
        let u_max = pose.base + lat_hi * cp - sigma * bz_hi * sp;
        let lat_z = pick(sigma * sp, bx[0], bx[1]).0;
        let bz_z = pick(cp, bx[2], bx[3]).0;
        let zt_min = sigma * lat_z * sp + bz_z * cp;
        // The bins' positions; `as` truncates (and takes a negative to 0), the floor where
        // they are not negative, without a call to `floor` on a target without SSE4.1.
        let x0 = (u_min - self.rail_u0) * PER_BIN_M;
        let x1 = (u_max - self.rail_u0) * PER_BIN_M;
        if x1 < 0.0 || x0 >= bins as f64 {
            return false;
        }
        let (j0, j1) = (x0 as usize, (x1 as usize).min(bins - 1));
        let top = self.rail_max[j0..=j1]
            .iter()
            .fold(f64::NEG_INFINITY, |m, &v| m.max(v));
        zt_min - (top - ws_r_ref) + pose.height < 0.0
    }

    /// The sub-blocks that may be wet (in blocks that may be), as point ranges (inclusive,
    /// with the dry point on either side), into `out`.
    pub(super) fn wet_ranges(
        &self,
        pose: &WheelPose,
        ws_r_ref: f64,
        out: &mut Vec<(usize, usize)>,
    ) {
        out.clear();
        let n = self.n;
        let per = BLOCK / SUB;
        let mut open: Option<usize> = None;
        for (b, bx) in self.blocks.iter().enumerate() {
            let block_wet = self.maybe_wet(pose, ws_r_ref, bx);
            let first = b * per;
            if !block_wet {
                // Dry throughout: a wet run open before it ends at its first sub-block.
                if let Some(s0) = open.take() {
                    out.push(((s0 * SUB).saturating_sub(1), (first * SUB).min(n - 1)));
                }
                continue;
            }
            let last = (first + per).min(self.subblocks.len());
            for (sb, sx) in self.subblocks[first..last].iter().enumerate() {
                let sb = first + sb;
                let wet = self.maybe_wet(pose, ws_r_ref, sx);
                match (wet, open) {
                    (true, None) => open = Some(sb),
                    (false, Some(s0)) => {
                        out.push(((s0 * SUB).saturating_sub(1), (sb * SUB).min(n - 1)));
                        open = None;
                    }
                    _ => {}
                }
            }
        }
        if let Some(s0) = open {
            out.push(((s0 * SUB).saturating_sub(1), n - 1));
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::contact::elastic::strips::{WheelStrips, pose_on_rigid};
    use crate::contact::elastic::tests_support::s1002_on_60e1_1_40;

    /// The dry test is a bound, not an estimate: over S1002/60E1 at 1:40 (both wheels, lateral
    /// shifts −10…10 mm, the rigid contact's roll ±4 mrad, the wheel sunk 0–0.3 mm below the
    /// rigid contact) every point whose interpenetration is positive lies in a range it keeps;
    /// and it keeps fewer than a third of the points.
    #[test]
    fn the_dry_test_never_drops_a_wet_point() {
        let e = s1002_on_60e1_1_40();
        let ws = e.wheelset();
        let (mut kept, mut all, mut wet) = (0usize, 0usize, 0usize);
        let mut ranges = Vec::new();
        for sigma in [1.0, -1.0] {
            let strips = WheelStrips::new(ws, sigma);
            for shift_mm in (-20..=20).map(|i| f64::from(i) * 0.5) {
                for (droll, sink) in [(0.0, 0.0), (4e-3, 1e-4), (-4e-3, 1e-4), (0.0, 3e-4)] {
                    let pose = pose_on_rigid(ws, sigma, shift_mm * 1e-3, droll, sink);
                    strips.dry().wet_ranges(&pose, ws.r_ref, &mut ranges);
                    for k in 0..strips.len() {
                        if strips.point(ws, &pose, k).h > 0.0 {
                            wet += 1;
                            assert!(
                                ranges.iter().any(|&(k0, k1)| k0 <= k && k <= k1),
                                "wheel {sigma}, y {shift_mm} mm, roll {droll}, sink {sink}: \
                                 point {k} (S {:.2} mm) is wet and dropped",
                                strips.s(k) * 1e3
                            );
                        }
                    }
                    kept += ranges.iter().map(|&(k0, k1)| k1 - k0 + 1).sum::<usize>();
                    all += strips.len();
                }
            }
        }
        assert!(wet > 1000, "{wet} wet points");
        assert!(3 * kept < all, "{kept} of {all} points kept");
    }
}
