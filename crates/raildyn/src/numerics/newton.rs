//! Damped Newton's method for small fixed-size nonlinear systems `F(u) = 0`, with a backtracking
//! line search, optional chord steps (the Jacobian kept while full steps converge fast) and the
//! statistics of the run (iterations, evaluations, the residual after each iteration).
//!
//! The system supplies its residual and Jacobian ([`NewtonSystem`]); a residual evaluation may
//! keep data for the Jacobian at the same point (caches, partial results). Convergence is on the
//! largest absolute component of the residual, so the system scales its equations. Used by the
//! steady-curving equilibrium; written by hand rather than taken from a crate because the curving
//! equations need what general solvers do not offer together: residuals that may fail off the
//! geometry's domain (the line search then shortens the step), a per-evaluation cache handed to
//! the Jacobian, and fixed-size stack arrays in a loop run ~10⁵ times a second.

use super::dense;
use serde::Serialize;

/// A system `F(u) = 0` of N equations in N unknowns.
pub trait NewtonSystem<const N: usize> {
    /// What a residual evaluation keeps for the Jacobian at the same point.
    type Eval;
    /// Why an evaluation failed.
    type Error;

    /// `F(u)`, with what the Jacobian at `u` may reuse.
    fn residual(&self, u: &[f64; N]) -> Result<([f64; N], Self::Eval), Self::Error>;

    /// `∂F/∂u` at `u`, row-major, given the residual evaluation `at` of that point.
    fn jacobian(&self, u: &[f64; N], at: &Self::Eval) -> Result<[[f64; N]; N], Self::Error>;

    /// Whether a residual failure during the line search is worth reporting when the search
    /// stalls (a step that left the system's domain); by default every failure is.
    fn reportable(&self, _error: &Self::Error) -> bool {
        true
    }

    /// The round-off floor of each residual component at an evaluation: below it the
    /// components are noise, and the solution is taken as converged when every component lies
    /// within the larger of the tolerance and its floor (a stiff spring's force cancels to a
    /// small residual with the round-off of its large terms). Default: none.
    fn floor(&self, _at: &Self::Eval) -> [f64; N] {
        [0.0; N]
    }

    /// Whether Broyden's update ([`NewtonOptions::broyden`]) corrects the Jacobian's entry at
    /// (`row`, `col`): the entries the system computes exactly (linear couplings) or knows to be
    /// zero are left alone, and each row's update is spread over its other entries alone
    /// (Schubert's sparse update). Default: every entry.
    fn learned(&self, _row: usize, _col: usize) -> bool {
        true
    }
}

/// Options of [`solve`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonOptions {
    /// Converged when the largest absolute residual component is at most this.
    pub tolerance: f64,
    /// Iterations before giving up.
    pub max_iterations: usize,
    /// The line search halves the step down to this fraction of the Newton step, then gives up.
    pub min_step_fraction: f64,
    /// Chord steps: the Jacobian is kept for the next iteration while a full step cuts the
    /// residual below this fraction of the previous one (`None`: rebuilt every iteration). A
    /// step with a kept Jacobian that does not reduce the residual is retried with a fresh one.
    pub chord_ratio: Option<f64>,
    /// A kept Jacobian is corrected after each accepted step by Broyden's rank-one update
    /// `J += (ΔF − J·Δu)·Δuᵀ/(Δuᵀ·Δu)` (Broyden 1965, the "good" update), so that chord steps
    /// on a nearby system's Jacobian converge superlinearly instead of linearly.
    pub broyden: bool,
}

impl Default for NewtonOptions {
    /// Tolerance 1e-11, 100 iterations, steps down to 1e-6 of Newton's, chord steps while full
    /// steps cut the residual tenfold.
    fn default() -> Self {
        Self {
            tolerance: 1e-11,
            max_iterations: 100,
            min_step_fraction: 1e-6,
            chord_ratio: Some(0.1),
            broyden: false,
        }
    }
}

/// What a run of [`solve`] did.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NewtonStats {
    /// Newton iterations (steps accepted or attempted).
    pub iterations: usize,
    /// Residual evaluations, line-search trials included.
    pub residual_evaluations: usize,
    /// Jacobian evaluations.
    pub jacobian_evaluations: usize,
    /// The largest absolute residual component at the start and after each accepted step.
    pub residual_history: Vec<f64>,
}

impl NewtonStats {
    /// The last residual (largest absolute component).
    pub fn residual(&self) -> f64 {
        self.residual_history.last().copied().unwrap_or(f64::NAN)
    }
}

/// A converged solution.
#[derive(Debug, Clone)]
pub struct NewtonSolution<const N: usize, E> {
    /// The unknowns.
    pub u: [f64; N],
    /// The residual there.
    pub residual: [f64; N],
    /// The residual evaluation at `u`.
    pub eval: E,
    /// How it went.
    pub stats: NewtonStats,
    /// The last Jacobian the iterations used (`None` where the start had converged): a chord
    /// start for a nearby system ([`solve_seeded`]).
    pub jacobian: Option<[[f64; N]; N]>,
}

/// Why [`solve`] stopped without converging; each carries the last iterate and the statistics.
#[derive(Debug, Clone)]
pub enum NewtonFailure<const N: usize, Err> {
    /// The residual at the start or a Jacobian could not be evaluated.
    Evaluation(Err),
    /// The Jacobian is singular at the iterate.
    Singular {
        /// Last iterate.
        u: [f64; N],
        /// Statistics.
        stats: NewtonStats,
    },
    /// `max_iterations` were used up.
    MaxIterations {
        /// Last iterate.
        u: [f64; N],
        /// Statistics.
        stats: NewtonStats,
    },
    /// No step down to `min_step_fraction` reduced the residual.
    LineSearch {
        /// Last iterate.
        u: [f64; N],
        /// Statistics.
        stats: NewtonStats,
        /// The last [`NewtonSystem::reportable`] failure of a trial step in that search.
        error: Option<Err>,
    },
}

fn norm<const N: usize>(r: &[f64; N]) -> f64 {
    r.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// Solves `F(u) = 0` from `u0`: Newton steps `J·Δu = −F`, each shortened by halving until the
/// largest residual component falls (or is within the tolerance).
pub fn solve<const N: usize, S: NewtonSystem<N>>(
    system: &S,
    u0: [f64; N],
    options: &NewtonOptions,
) -> Result<NewtonSolution<N, S::Eval>, NewtonFailure<N, S::Error>> {
    solve_seeded(system, u0, None, options)
}

/// [`solve`] with a Jacobian to start from (that of a nearby system, or of an earlier solve):
/// the first steps are chord steps on `seed`, kept while they converge as
/// [`NewtonOptions::chord_ratio`] asks, and the Jacobian is rebuilt where one does not reduce
/// the residual, so a poor seed costs one residual evaluation. Without chord steps
/// (`chord_ratio: None`) the seed is still used for the first step.
pub fn solve_seeded<const N: usize, S: NewtonSystem<N>>(
    system: &S,
    u0: [f64; N],
    seed: Option<[[f64; N]; N]>,
    options: &NewtonOptions,
) -> Result<NewtonSolution<N, S::Eval>, NewtonFailure<N, S::Error>> {
    let mut u = u0;
    let (mut r, mut eval) = system.residual(&u).map_err(NewtonFailure::Evaluation)?;
    let mut res = norm(&r);
    let mut stats = NewtonStats {
        iterations: 0,
        residual_evaluations: 1,
        jacobian_evaluations: 0,
        residual_history: vec![res],
    };
    let mut kept: Option<[[f64; N]; N]> = seed;
    let mut last = None;
    let converged = |r: &[f64; N], eval: &S::Eval| {
        let floor = system.floor(eval);
        r.iter()
            .zip(&floor)
            .all(|(x, f)| x.abs() <= options.tolerance.max(*f))
    };
    while !converged(&r, &eval) {
        if stats.iterations == options.max_iterations {
            return Err(NewtonFailure::MaxIterations { u, stats });
        }
        stats.iterations += 1;
        let fresh = kept.is_none();
        let j = match kept {
            Some(j) => j,
            None => {
                stats.jacobian_evaluations += 1;
                system
                    .jacobian(&u, &eval)
                    .map_err(NewtonFailure::Evaluation)?
            }
        };
        last = Some(j);
        let mut step = r.map(|x| -x);
        if dense::solve(j, &mut step).is_none() {
            if !fresh {
                // A singular seed: rebuild the Jacobian at this iterate.
                stats.iterations -= 1;
                kept = None;
                continue;
            }
            return Err(NewtonFailure::Singular { u, stats });
        }
        let mut lambda = 1.0;
        let mut error = None;
        let previous = res;
        let previous_r = r;
        let accepted = loop {
            let mut trial = u;
            for (t, s) in trial.iter_mut().zip(&step) {
                *t += lambda * s;
            }
            stats.residual_evaluations += 1;
            match system.residual(&trial) {
                Ok((tr, te)) => {
                    let tres = norm(&tr);
                    if tres < res || converged(&tr, &te) {
                        (u, r, eval, res) = (trial, tr, te, tres);
                        stats.residual_history.push(res);
                        break true;
                    }
                }
                Err(e) if system.reportable(&e) => error = Some(e),
                Err(_) => {}
            }
            if !fresh {
                // A kept Jacobian: rebuild it before searching along its direction.
                break false;
            }
            lambda *= 0.5;
            if lambda < options.min_step_fraction {
                return Err(NewtonFailure::LineSearch { u, stats, error });
            }
        };
        kept = match options.chord_ratio {
            Some(ratio) if accepted && lambda == 1.0 && res < ratio * previous => {
                Some(if options.broyden {
                    broyden(system, j, &step, &previous_r, &r)
                } else {
                    j
                })
            }
            _ => None,
        };
    }
    Ok(NewtonSolution {
        u,
        residual: r,
        eval,
        stats,
        jacobian: last,
    })
}

/// Broyden's update of `j` after the step `du` took the residual from `r0` to `r1`, row by row
/// over the entries the system learns ([`NewtonSystem::learned`]; Schubert 1970).
fn broyden<const N: usize, S: NewtonSystem<N>>(
    system: &S,
    mut j: [[f64; N]; N],
    du: &[f64; N],
    r0: &[f64; N],
    r1: &[f64; N],
) -> [[f64; N]; N] {
    for (i, row) in j.iter_mut().enumerate() {
        let dd: f64 = (0..N)
            .filter(|&k| system.learned(i, k))
            .map(|k| du[k] * du[k])
            .sum();
        if !(dd > 0.0 && dd.is_finite()) {
            continue;
        }
        let predicted: f64 = row.iter().zip(du).map(|(x, d)| x * d).sum();
        let c = ((r1[i] - r0[i]) - predicted) / dd;
        for (k, x) in row.iter_mut().enumerate() {
            if system.learned(i, k) {
                *x += c * du[k];
            }
        }
    }
    j
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `x² + y² = 4`, `x = y`: the root (√2, √2) from (3, 1).
    struct Circle;

    impl NewtonSystem<2> for Circle {
        type Eval = ();
        type Error = ();
        fn residual(&self, u: &[f64; 2]) -> Result<([f64; 2], ()), ()> {
            Ok(([u[0] * u[0] + u[1] * u[1] - 4.0, u[0] - u[1]], ()))
        }
        fn jacobian(&self, u: &[f64; 2], _: &()) -> Result<[[f64; 2]; 2], ()> {
            Ok([[2.0 * u[0], 2.0 * u[1]], [1.0, -1.0]])
        }
    }

    #[test]
    fn converges_quadratically_and_reports_its_history() {
        // With chord steps (the default) it converges too, with fewer Jacobians.
        let chord = solve(&Circle, [3.0, 1.0], &NewtonOptions::default()).unwrap();
        assert!(chord.stats.residual() <= 1e-11);
        let full = NewtonOptions {
            chord_ratio: None,
            ..NewtonOptions::default()
        };
        let s = solve(&Circle, [3.0, 1.0], &full).unwrap();
        assert_eq!(s.stats.jacobian_evaluations, s.stats.iterations);
        assert!(chord.stats.jacobian_evaluations <= s.stats.jacobian_evaluations);
        // Closed form: x = y = √2.
        assert!((s.u[0] - 2f64.sqrt()).abs() < 1e-12 && (s.u[1] - 2f64.sqrt()).abs() < 1e-12);
        let h = &s.stats.residual_history;
        assert_eq!(h.len(), s.stats.iterations + 1);
        assert!(s.stats.residual() <= 1e-11);
        // Quadratic convergence: each residual at most ~ the square of the last (order 1).
        for w in h.windows(2).skip(1) {
            assert!(w[1] <= 2.0 * w[0] * w[0] + 1e-12, "{h:?}");
        }
    }

    /// Seeded with a Jacobian 5 % off the root's, the solve takes chord steps on it alone;
    /// Broyden's update makes them converge in fewer steps; a singular seed is rebuilt.
    #[test]
    fn a_seeded_solve_takes_chord_steps_and_broyden_shortens_them() {
        let root = 2f64.sqrt();
        let u0 = [root + 1e-3, root - 2e-3];
        let exact = Circle.jacobian(&[root, root], &()).unwrap();
        let seed = exact.map(|row| row.map(|x| 1.05 * x));
        let chord = solve_seeded(&Circle, u0, Some(seed), &NewtonOptions::default()).unwrap();
        assert_eq!(chord.stats.jacobian_evaluations, 0);
        let with_broyden = NewtonOptions {
            broyden: true,
            ..NewtonOptions::default()
        };
        let b = solve_seeded(&Circle, u0, Some(seed), &with_broyden).unwrap();
        assert_eq!(b.stats.jacobian_evaluations, 0);
        assert!(
            b.stats.iterations < chord.stats.iterations,
            "{b:?} {chord:?}"
        );
        for s in [&chord, &b] {
            assert!((s.u[0] - root).abs() < 1e-11 && (s.u[1] - root).abs() < 1e-11);
        }
        let singular =
            solve_seeded(&Circle, u0, Some([[1.0, 1.0], [1.0, 1.0]]), &with_broyden).unwrap();
        assert!(singular.stats.jacobian_evaluations >= 1);
        assert!((singular.u[0] - root).abs() < 1e-11);
    }

    /// `F(x) = x² + 1` has no root: the line search stalls (or the Jacobian vanishes).
    struct NoRoot;

    impl NewtonSystem<1> for NoRoot {
        type Eval = ();
        type Error = &'static str;
        fn residual(&self, u: &[f64; 1]) -> Result<([f64; 1], ()), &'static str> {
            if u[0] > 10.0 {
                return Err("outside the domain");
            }
            Ok(([u[0] * u[0] + 1.0], ()))
        }
        fn jacobian(&self, u: &[f64; 1], _: &()) -> Result<[[f64; 1]; 1], &'static str> {
            Ok([[2.0 * u[0]]])
        }
    }

    #[test]
    fn fails_with_the_last_iterate_and_statistics() {
        match solve(&NoRoot, [0.5], &NewtonOptions::default()) {
            Err(NewtonFailure::LineSearch { u, stats, .. }) => {
                assert!(u[0].abs() < 10.0);
                assert!(stats.iterations >= 1);
            }
            Err(NewtonFailure::Singular { .. } | NewtonFailure::MaxIterations { .. }) => {}
            other => panic!("{:?}", other.map(|s| s.u)),
        }
        // From x = 0 the Jacobian is zero at once.
        assert!(matches!(
            solve(&NoRoot, [0.0], &NewtonOptions::default()),
            Err(NewtonFailure::Singular { .. })
        ));
    }
}
