//! Where a profile's curvature steps: the junctions of its arcs (used by the elastic contact's
//! strip stiffness, `contact::elastic::strips`).

use super::Profile;

/// Sampling of the profile for its curvature steps, m.
const JUNCTION_SAMPLE_M: f64 = 5e-6;
/// Half-width of the windows on either side of a candidate step, m.
const JUNCTION_WINDOW_M: f64 = 1e-4;

impl Profile {
    /// The steps of the profile's curvature (where its arcs meet): where the mean curvatures
    /// over 0.1 mm on the two sides of a point differ by more than a quarter of the larger plus
    /// 2 1/m, the most different point of each such stretch; `(y, sin θ(y))` with θ the slope
    /// angle, y ascending. The mean curvature over `[a, b]` is exactly
    /// `(sin θ(b) − sin θ(a))/(b − a)` (`d sin θ/dy = z''/(1 + z'²)^{3/2}`), so that a cubic
    /// spline's ringing at a junction of arcs is averaged out.
    pub fn curvature_steps(&self) -> Vec<(f64, f64)> {
        let rail = self;
        let (lo, hi) = rail.range();
        let n = ((hi - lo) / JUNCTION_SAMPLE_M) as usize;
        let sin: Vec<f64> = (0..=n)
            .map(|i| {
                let d = rail
                    .derivatives(lo + i as f64 * JUNCTION_SAMPLE_M)
                    .map_or(0.0, |v| v.1);
                d / (1.0 + d * d).sqrt()
            })
            .collect();
        let w = (JUNCTION_WINDOW_M / JUNCTION_SAMPLE_M) as usize;
        let mean = |a: usize, b: usize| (sin[b] - sin[a]) / ((b - a) as f64 * JUNCTION_SAMPLE_M);
        let step = |i: usize| {
            let (l, r) = (mean(i - w, i), mean(i, i + w));
            let d = (r - l).abs();
            (d > 0.25 * l.abs().max(r.abs()) + 2.0).then_some(d)
        };
        let mut out = Vec::new();
        let mut i = w;
        while i + w <= n {
            if step(i).is_none() {
                i += 1;
                continue;
            }
            // The stretch of steps; its most different point.
            let mut best = (0.0, i);
            while i + w <= n {
                match step(i) {
                    Some(d) => {
                        if d > best.0 {
                            best = (d, i);
                        }
                        i += 1;
                    }
                    None => break,
                }
            }
            out.push((lo + best.1 as f64 * JUNCTION_SAMPLE_M, sin[best.1]));
        }
        out
    }
}
