//! The cubic smoothing spline (Reinsch 1967; Green & Silverman 1994, §2.3): of all twice
//! differentiable g, the one minimising `Σ (y_i − g(x_i))² + λ ∫ g''² dx` is the natural cubic
//! spline through `(x_i, g_i)` with
//!
//! `(R + λ QᵀQ) γ = Qᵀ y`,  `g = y − λ Q γ`,
//!
//! γ the second derivatives at the interior knots, h_i = x_{i+1} − x_i, Q the n × (n−2) band
//! with `q_{j−1,j} = 1/h_{j−1}`, `q_{j,j} = −1/h_{j−1} − 1/h_j`, `q_{j+1,j} = 1/h_j`, and R the
//! (n−2) × (n−2) tridiagonal with `r_jj = (h_{j−1} + h_j)/3`, `r_{j,j+1} = h_j/6`. `R + λQᵀQ` is
//! symmetric positive definite with bandwidth 2: an LDLᵀ elimination in O(n). λ = 0 interpolates;
//! λ → ∞ gives the least-squares straight line.

/// The smoothed values g at the knots x (strictly increasing, at least 3) for λ ≥ 0 (units of
/// `y²/(y/x²)²·x`, i.e. x³ for lengths). `None` for bad input.
pub fn smooth(x: &[f64], y: &[f64], lambda: f64) -> Option<Vec<f64>> {
    let n = x.len();
    if n < 3 || y.len() != n || !(lambda >= 0.0 && lambda.is_finite()) {
        return None;
    }
    if x.iter().chain(y).any(|v| !v.is_finite()) || x.windows(2).any(|w| w[1] <= w[0]) {
        return None;
    }
    let m = n - 2;
    let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    // Column j (0-based, interior knot j + 1) of Q: rows j, j+1, j+2.
    let q = |j: usize| [1.0 / h[j], -1.0 / h[j] - 1.0 / h[j + 1], 1.0 / h[j + 1]];
    // The band of A = R + λQᵀQ: a[j] = [A_jj, A_j,j+1, A_j,j+2].
    let mut a = vec![[0.0f64; 3]; m];
    for (j, row) in a.iter_mut().enumerate() {
        let qj = q(j);
        row[0] = (h[j] + h[j + 1]) / 3.0 + lambda * (qj[0] * qj[0] + qj[1] * qj[1] + qj[2] * qj[2]);
        if j + 1 < m {
            let qk = q(j + 1);
            // Columns j and j+1 overlap in rows j+1, j+2.
            row[1] = h[j + 1] / 6.0 + lambda * (qj[1] * qk[0] + qj[2] * qk[1]);
        }
        if j + 2 < m {
            let qk = q(j + 2);
            // Columns j and j+2 overlap in row j+2.
            row[2] = lambda * qj[2] * qk[0];
        }
    }
    let mut rhs: Vec<f64> = (0..m)
        .map(|j| {
            let qj = q(j);
            qj[0] * y[j] + qj[1] * y[j + 1] + qj[2] * y[j + 2]
        })
        .collect();
    // LDLᵀ of the symmetric band (bandwidth 2), in place: a[j][0] becomes d_j, a[j][1..] the
    // multipliers l_{j+1,j}, l_{j+2,j}.
    for j in 0..m {
        let d = a[j][0];
        if d.is_nan() || d <= 0.0 {
            return None;
        }
        let (l1, l2) = (a[j][1] / d, a[j][2] / d);
        if j + 1 < m {
            a[j + 1][0] -= l1 * l1 * d;
            a[j + 1][1] -= l1 * l2 * d;
        }
        if j + 2 < m {
            a[j + 2][0] -= l2 * l2 * d;
        }
        a[j][1] = l1;
        a[j][2] = l2;
    }
    for j in 0..m {
        let v = rhs[j];
        if j + 1 < m {
            rhs[j + 1] -= a[j][1] * v;
        }
        if j + 2 < m {
            rhs[j + 2] -= a[j][2] * v;
        }
    }
    for (r, row) in rhs.iter_mut().zip(&a) {
        *r /= row[0];
    }
    for j in (0..m).rev() {
        let mut v = rhs[j];
        if j + 1 < m {
            v -= a[j][1] * rhs[j + 1];
        }
        if j + 2 < m {
            v -= a[j][2] * rhs[j + 2];
        }
        rhs[j] = v;
    }
    let gamma = rhs;
    let mut g = y.to_vec();
    for (j, gj) in gamma.iter().enumerate() {
        let qj = q(j);
        g[j] -= lambda * qj[0] * gj;
        g[j + 1] -= lambda * qj[1] * gj;
        g[j + 2] -= lambda * qj[2] * gj;
    }
    Some(g)
}

/// The smoothing spline whose values stay `rms` (root mean square, in y's unit) from the data:
/// λ found by bisection on log λ (the residual grows monotonically with λ). `(g, λ)`; `None` for
/// bad input, or when even the straight line (λ → ∞) stays closer than `rms` to the data.
pub fn smooth_to_rms(x: &[f64], y: &[f64], rms: f64) -> Option<(Vec<f64>, f64)> {
    if !(rms > 0.0 && rms.is_finite()) {
        return None;
    }
    let residual = |g: &[f64]| {
        (g.iter().zip(y).map(|(a, b)| (a - b).powi(2)).sum::<f64>() / y.len() as f64).sqrt()
    };
    let span = x.last()? - x.first()?;
    // λ in x³: from (1e-12·span)³ (interpolation) to (1e3·span)³ (the straight line).
    let (mut lo, mut hi) = ((1e-12 * span).powi(3).ln(), (1e3 * span).powi(3).ln());
    if residual(&smooth(x, y, hi.exp())?) < rms {
        return None;
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if residual(&smooth(x, y, mid.exp())?) < rms {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo < 1e-9 {
            break;
        }
    }
    let lambda = (0.5 * (lo + hi)).exp();
    Some((smooth(x, y, lambda)?, lambda))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_smoothing_interpolates_and_infinite_smoothing_is_the_regression_line() {
        let x: Vec<f64> = (0..40)
            .map(|i| i as f64 * 0.1 + 0.01 * (i % 3) as f64)
            .collect();
        let y: Vec<f64> = x.iter().map(|v| (2.0 * v).sin() + 0.3 * v).collect();
        let g = smooth(&x, &y, 0.0).unwrap();
        assert!(g.iter().zip(&y).all(|(a, b)| (a - b).abs() < 1e-12));
        // λ → ∞: ∫g''² must vanish, so g is the least-squares line through the data.
        let g = smooth(&x, &y, 1e12).unwrap();
        let n = x.len() as f64;
        let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
        let b = x
            .iter()
            .zip(&y)
            .map(|(a, c)| (a - mx) * (c - my))
            .sum::<f64>()
            / x.iter().map(|a| (a - mx).powi(2)).sum::<f64>();
        for (xi, gi) in x.iter().zip(&g) {
            assert!((gi - (my + b * (xi - mx))).abs() < 1e-6, "{gi}");
        }
        assert!(smooth(&x[..2], &y[..2], 1.0).is_none());
        assert!(smooth(&x, &y, -1.0).is_none());
    }

    #[test]
    fn a_noisy_arc_is_smoothed_to_the_asked_deviation_and_nearer_the_arc() {
        // A 300 mm arc sampled every 0.5 mm with a ±2 µm deterministic ripple (a measured head):
        // smoothed to an RMS of 1.4 µm from the data, the curve is nearer the true arc than the
        // data are, and its curvature is the arc's to 10 % instead of the ripple's.
        let r = 0.3;
        let x: Vec<f64> = (-60..=60).map(|i| i as f64 * 5e-4).collect();
        let truth: Vec<f64> = x.iter().map(|v| r - (r * r - v * v).sqrt()).collect();
        let noise = |i: usize| 2e-6 * ((i as f64 * 2.399).sin());
        let y: Vec<f64> = truth
            .iter()
            .enumerate()
            .map(|(i, t)| t + noise(i))
            .collect();
        let rms_noise =
            ((0..y.len()).map(|i| noise(i).powi(2)).sum::<f64>() / y.len() as f64).sqrt();
        let (g, lambda) = smooth_to_rms(&x, &y, rms_noise).unwrap();
        let dev = |a: &[f64], b: &[f64]| {
            (a.iter().zip(b).map(|(p, q)| (p - q).powi(2)).sum::<f64>() / a.len() as f64).sqrt()
        };
        assert!(
            (dev(&g, &y) / rms_noise - 1.0).abs() < 1e-6,
            "{}",
            dev(&g, &y)
        );
        assert!(
            dev(&g, &truth) < 0.5 * rms_noise,
            "{} vs {rms_noise}",
            dev(&g, &truth)
        );
        assert!(lambda > 0.0);
        let curvature_error = |values: &[f64]| {
            let s = crate::numerics::spline::CubicSpline::new(&x, values).unwrap();
            [-0.02, 0.0, 0.015]
                .iter()
                .map(|&v| {
                    let (_, d1, d2) = s.eval(v).unwrap();
                    (d2 / (1.0 + d1 * d1).powf(1.5) * r - 1.0).abs()
                })
                .fold(0.0f64, f64::max)
        };
        // Measured: 0.072 smoothed against 15 interpolated (the ripple's curvature, 2 µm at a
        // 1.3 mm wavelength, is 14 times the arc's).
        let (smoothed, raw) = (curvature_error(&g), curvature_error(&y));
        assert!(
            smoothed < 0.1 && raw > 10.0 * smoothed,
            "{smoothed} vs {raw}"
        );
    }
}
