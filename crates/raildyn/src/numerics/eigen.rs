//! Eigenvalues of small real matrices (state matrices of the linearised models), through faer.
//!
//! nalgebra's `complex_eigenvalues` can loop forever on some matrices (DESIGN.md); faer's
//! Hessenberg–Schur solver reports failure instead.

/// Balances the `n × n` row-major `a` in place by a diagonal similarity `D⁻¹·A·D` with powers of
/// two (exact: no rounding), equalising each row's and column's off-diagonal norms (Parlett and
/// Reinsch 1969, as LAPACK's `dgebal` does before `dgeev`); returns `D`. A state matrix whose
/// degrees of freedom differ in inertia by many orders (a yaw inertia of 1e-12 kg·m² beside a
/// 1500 kg mass) carries rows of 1e19 beside rows of 1; unbalanced, the QR iteration's
/// round-off of the largest entries swamps the small eigenvalues (a hunting pair at
/// −0.08 ± 7.6i came out as a real +3.0).
pub fn balance(a: &mut [f64], n: usize) -> Vec<f64> {
    let mut d = vec![1.0; n];
    let radix = 2.0f64;
    for _ in 0..100 {
        let mut converged = true;
        for i in 0..n {
            let (mut c, mut r) = (0.0f64, 0.0f64);
            for j in 0..n {
                if j != i {
                    c += a[j * n + i].abs();
                    r += a[i * n + j].abs();
                }
            }
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let (mut f, s) = (1.0f64, c + r);
            let (mut cc, mut rr) = (c, r);
            while cc < rr / radix {
                cc *= radix;
                rr /= radix;
                f *= radix;
            }
            while cc >= rr * radix {
                cc /= radix;
                rr *= radix;
                f /= radix;
            }
            if (cc + rr) < 0.95 * s {
                converged = false;
                d[i] *= f;
                for j in 0..n {
                    a[i * n + j] /= f;
                    a[j * n + i] *= f;
                }
            }
        }
        if converged {
            break;
        }
    }
    d
}

/// Eigenvalues `(re, im)` of the `n × n` row-major matrix `a` (balanced first, [`balance`]),
/// sorted by descending real part (ties by descending imaginary part). `None` if the solver
/// fails or an input is not finite.
pub fn eigenvalues(a: &[f64], n: usize) -> Option<Vec<(f64, f64)>> {
    if a.len() != n * n || a.iter().any(|x| !x.is_finite()) {
        return None;
    }
    let mut b = a.to_vec();
    balance(&mut b, n);
    let m = faer::Mat::<f64>::from_fn(n, n, |i, j| b[i * n + j]);
    let ev = m.eigenvalues().ok()?;
    let mut out: Vec<(f64, f64)> = ev.iter().map(|c| (c.re, c.im)).collect();
    out.sort_by(|x, y| y.0.total_cmp(&x.0).then(y.1.total_cmp(&x.1)));
    Some(out)
}

/// A complex number as `(re, im)`.
pub type Complex = (f64, f64);

/// An eigenvalue with its right eigenvector.
pub type EigenPair = (Complex, Vec<Complex>);

/// Eigenvalues and right eigenvectors (complex `(re, im)` per entry) of `a` (balanced first,
/// the vectors transformed back).
pub fn eigen(a: &[f64], n: usize) -> Option<Vec<EigenPair>> {
    if a.len() != n * n || a.iter().any(|x| !x.is_finite()) {
        return None;
    }
    let mut b = a.to_vec();
    let d = balance(&mut b, n);
    let m = faer::Mat::<f64>::from_fn(n, n, |i, j| b[i * n + j]);
    let e = m.eigen().ok()?;
    let (s, u) = (e.S(), e.U());
    let mut out: Vec<EigenPair> = (0..n)
        .map(|k| {
            let l = s[k];
            let v = (0..n)
                .map(|i| (d[i] * u[(i, k)].re, d[i] * u[(i, k)].im))
                .collect();
            ((l.re, l.im), v)
        })
        .collect();
    out.sort_by(|x, y| y.0.0.total_cmp(&x.0.0).then(y.0.1.total_cmp(&x.0.1)));
    Some(out)
}

#[cfg(test)]
mod tests {
    #[test]
    fn oscillator_and_rotation() {
        // ẍ + 2ζω ẋ + ω² x = 0, ω = 2, ζ = 0.1: λ = −0.2 ± 1.98997i.
        let a = [0.0, 1.0, -4.0, -0.4];
        let ev = super::eigenvalues(&a, 2).unwrap();
        assert!((ev[0].0 + 0.2).abs() < 1e-12);
        assert!((ev[0].1.abs() - (4.0f64 - 0.04).sqrt()).abs() < 1e-12);
        assert!(super::eigenvalues(&[f64::NAN, 0.0, 0.0, 0.0], 2).is_none());
        let (l, v) = &super::eigen(&a, 2).unwrap()[0];
        // A·v = λ·v for the first pair.
        let (vr, vi) = (v[0], v[1]);
        let lhs = (a[2] * vr.0 + a[3] * vi.0, a[2] * vr.1 + a[3] * vi.1);
        let rhs = (l.0 * vi.0 - l.1 * vi.1, l.0 * vi.1 + l.1 * vi.0);
        assert!((lhs.0 - rhs.0).abs() < 1e-12 && (lhs.1 - rhs.1).abs() < 1e-12);
    }
}
