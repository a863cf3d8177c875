//! The implicit integrator of the time domain: diffsol's variable-order BDF (NDF, after
//! ode15s; `diffsol::Bdf`, dense LU of nalgebra) behind [`super::integrate`]'s interface,
//! for the stiff creep modes (a real eigenvalue near −1 000 1/s at 20 m/s) that hold an explicit
//! method's steps near 3 ms. The Jacobian is diffsol's, from Jacobian–vector products that are
//! forward differences of the right-hand side (one extra evaluation per product, the
//! unperturbed one cached). Output at the times `t0 + k·Δt` by diffsol's interpolation, so the
//! steps are not cut to them. Measured against Dormand–Prince in docs/PERFORMANCE.md
//! ("Integrators compared").
//!
//! A right-hand side that refuses a state (a trial state off the contact geometry) answers NaN
//! to diffsol, which shrinks the step; when the run cannot go on, the refusal is what is
//! reported.

use super::{OdeError, OdeOptions, OdeStatistics};
use diffsol::{
    DiffsolError, NalgebraLU, NalgebraMat, OdeBuilder, OdeSolverMethod, OdeSolverStopReason, Vector,
};
use std::cell::{Cell, RefCell};

/// The last state the right-hand side was evaluated at and its derivative.
struct Last<const N: usize> {
    t: f64,
    y: [f64; N],
    dy: [f64; N],
    ok: bool,
}

/// The right-hand side as diffsol sees it: counted, its last evaluation remembered (diffsol
/// asks for the same point again for its Jacobian–vector products), a refusal kept to be
/// reported and answered with NaN.
struct Remembered<F, E2, const N: usize> {
    f: RefCell<F>,
    evaluations: Cell<usize>,
    failure: RefCell<Option<(f64, E2)>>,
    last: RefCell<Last<N>>,
}

impl<F, E2, const N: usize> Remembered<F, E2, N>
where
    F: FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E2>,
{
    fn new(f: F) -> Self {
        Remembered {
            f: RefCell::new(f),
            evaluations: Cell::new(0),
            failure: RefCell::new(None),
            last: RefCell::new(Last {
                t: f64::NAN,
                y: [f64::NAN; N],
                dy: [0.0; N],
                ok: false,
            }),
        }
    }

    /// `out = f(t, x)` (`x` the first `x.len()` states, the rest zero); false (and NaN in
    /// `out`) where `f` refused or gave a non-finite rate.
    fn eval(&self, t: f64, x: &[f64], out: &mut [f64; N]) -> bool {
        let mut y = [0.0; N];
        y[..x.len()].copy_from_slice(x);
        {
            let l = self.last.borrow();
            if l.t == t && l.y == y {
                *out = l.dy;
                return l.ok;
            }
        }
        self.evaluations.set(self.evaluations.get() + 1);
        let ok = match (self.f.borrow_mut())(t, &y, out) {
            Ok(()) => out.iter().all(|v| v.is_finite()),
            Err(e) => {
                self.failure.borrow_mut().get_or_insert((t, e));
                false
            }
        };
        if !ok {
            out.iter_mut().for_each(|v| *v = f64::NAN);
        }
        *self.last.borrow_mut() = Last { t, y, dy: *out, ok };
        ok
    }

    /// `y = J(t, x)·v` by a forward difference along `v`, its step relative to the state's
    /// size (at least `atol`).
    fn jacobian_times(&self, x: &[f64], t: f64, v: &[f64], y: &mut [f64], atol: f64) {
        let norm = v.iter().map(|a| a * a).sum::<f64>().sqrt();
        if norm == 0.0 || !norm.is_finite() {
            y.iter_mut().for_each(|a| *a = 0.0);
            return;
        }
        let scale = x.iter().map(|a| a.abs()).fold(atol.max(1e-8), f64::max);
        let h = 1.5e-8 * scale / norm;
        let mut base = [0.0; N];
        self.eval(t, x, &mut base);
        let n = x.len();
        let mut shifted = [0.0; N];
        for i in 0..n {
            shifted[i] = x[i] + h * v[i];
        }
        let mut moved = [0.0; N];
        self.eval(t, &shifted[..n], &mut moved);
        for i in 0..n {
            y[i] = (moved[i] - base[i]) / h;
        }
    }
}

/// The output times of a run: `t0 + k·step`, the last one the run's end.
#[derive(Debug, Clone, Copy)]
pub(super) struct Grid {
    /// The run's start, s.
    pub t0: f64,
    /// The output step, s.
    pub step: f64,
    /// The k of the first output still to observe (0: the start itself).
    pub next: u64,
}

/// [`super::integrate`] by BDF from `(t0, y0)`, on the first `active` of the `N` states (the
/// others are zero and stay so: diffsol sees a system of `active` states), part way along a run
/// whose outputs are `grid` (from its start, `grid.next = 0`; or where the explicit method hands
/// over when the run turns stiff, [`super::Method::Auto`]).
#[allow(clippy::too_many_arguments)]
pub(super) fn integrate_from<const N: usize, E2>(
    f: impl FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E2>,
    (t0, y0): (f64, [f64; N]),
    t1: f64,
    grid: Grid,
    options: &OdeOptions,
    mut observe: impl FnMut(f64, &[f64; N]),
    active: usize,
) -> Result<OdeStatistics, OdeError<E2>> {
    let r = Remembered::new(f);
    let failure = &r.failure;
    let rhs = |x: &[f64], _p: &[f64], t: f64, y: &mut [f64]| {
        let mut out = [0.0; N];
        r.eval(t, x, &mut out);
        y.copy_from_slice(&out[..active]);
    };
    let jac_mul = |x: &[f64], _p: &[f64], t: f64, v: &[f64], y: &mut [f64]| {
        r.jacobian_times(x, t, v, y, options.atol)
    };
    let fail = |error: DiffsolError, t: f64| -> OdeError<E2> {
        match failure.borrow_mut().take() {
            Some((time_s, error)) => OdeError::Rhs { time_s, error },
            None => OdeError::Solver {
                time_s: t,
                message: error.to_string(),
            },
        }
    };
    let mut builder = OdeBuilder::<NalgebraMat<f64>>::new()
        .t0(t0)
        .rtol(options.rtol)
        .atol([options.atol]);
    if options.first_step > 0.0 {
        builder = builder.h0(options.first_step);
    }
    let mut problem = builder
        .rhs_implicit(rhs, jac_mul)
        .init(
            move |_p: &[f64], _t: f64, y: &mut [f64]| y.copy_from_slice(&y0[..active]),
            active,
        )
        .build()
        .map_err(|e| fail(e, t0))?;
    problem.ode_options.max_number_timesteps = options.max_steps;
    let mut solver = problem.bdf::<NalgebraLU<f64>>().map_err(|e| fail(e, t0))?;
    solver.set_stop_time(t1).map_err(|e| fail(e, t0))?;
    if grid.next == 0 {
        observe(t0, &y0);
    }
    let output_time = |k: u64| {
        let t = grid.t0 + k as f64 * grid.step;
        if t > t1 - 1e-9 * grid.step { t1 } else { t }
    };
    let mut k_out = grid.next.max(1);
    let mut next = output_time(k_out);
    let mut y = [0.0; N];
    loop {
        let t_before = solver.state().t;
        if crate::interrupt::requested() {
            return Err(OdeError::Interrupted(t_before));
        }
        let reason = solver.step().map_err(|e| fail(e, t_before))?;
        let t = solver.state().t;
        // Refusals on the way were trial states the step control stepped back from.
        failure.borrow_mut().take();
        while next <= t {
            let at = if next >= t {
                solver.state().y.clone_as_vec()
            } else {
                solver
                    .interpolate(next)
                    .map_err(|e| fail(e, t))?
                    .clone_as_vec()
            };
            y[..active].copy_from_slice(&at);
            if !y.iter().all(|v| v.is_finite()) {
                return Err(OdeError::NotFinite(next));
            }
            observe(next, &y);
            if next >= t1 {
                break;
            }
            k_out += 1;
            next = output_time(k_out);
        }
        if matches!(reason, OdeSolverStopReason::TstopReached) || t >= t1 {
            break;
        }
    }
    let s = solver.get_statistics();
    Ok(OdeStatistics {
        steps: s.number_of_steps,
        rejected: s.number_of_error_test_failures + s.number_of_nonlinear_solver_fails,
        evaluations: r.evaluations.get(),
        bdf_from_s: Some(t0),
    })
}

#[cfg(test)]
mod tests {
    use super::super::{Method, OdeError, OdeOptions, integrate};

    fn options(method: Method) -> OdeOptions {
        OdeOptions {
            rtol: 1e-8,
            atol: 1e-10,
            method,
            ..OdeOptions::default()
        }
    }

    /// Prothero–Robinson: y' = −λ·(y − cos t) − sin t, y(0) = 1, exact y = cos t for any λ;
    /// with λ = 1e4 an explicit method is held to steps of ~3.3/λ, BDF is not.
    fn stiff(method: Method) -> (f64, usize, Vec<f64>) {
        let (y, stats, times) = stiff_at(method, 1e4);
        (y, stats.evaluations, times)
    }

    /// [`stiff`] at any λ, with the run's statistics.
    fn stiff_at(method: Method, lambda: f64) -> (f64, super::super::OdeStatistics, Vec<f64>) {
        let mut times = Vec::new();
        let mut last = 0.0;
        let stats = integrate(
            |t, y: &[f64; 1], d: &mut [f64; 1]| -> Result<(), ()> {
                d[0] = -lambda * (y[0] - t.cos()) - t.sin();
                Ok(())
            },
            0.0,
            10.0,
            [1.0],
            0.25,
            &options(method),
            |t, y| {
                times.push(t);
                last = y[0];
            },
        )
        .unwrap();
        (last, stats, times)
    }

    #[test]
    fn auto_hands_a_run_to_bdf_where_stiffness_holds_its_steps_below_the_threshold() {
        // λ = 1e6 holds Dormand–Prince to steps near 3.3e-6 s (3 million for the run): Hairer's
        // test finds it stiff from its first steps, BDF takes the rest once that has lasted
        // AUTO_SWITCH_SPAN_S, on the same output times, exact to the tolerance.
        let (y, stats, times) = stiff_at(Method::Auto, 1e6);
        assert!((y - 10.0f64.cos()).abs() < 1e-6, "{y}");
        let from = stats.bdf_from_s.expect("handed to BDF");
        let span = super::super::AUTO_SWITCH_SPAN_S;
        assert!(from >= span && from < 1.1 * span, "{from}");
        assert!(stats.evaluations < 5_000, "{stats:?}");
        assert_eq!(times.len(), 41);
        for (k, t) in times.iter().enumerate() {
            assert!((t - 0.25 * k as f64).abs() < 1e-12, "{t}");
        }
        // λ = 1e4 holds it near 3.3e-4 s, above the threshold: Dormand–Prince's run to the bit.
        let (y_auto, auto, _) = stiff_at(Method::Auto, 1e4);
        let (y_dp, dp, _) = stiff_at(Method::DormandPrince, 1e4);
        assert_eq!((y_auto, auto), (y_dp, dp));
        assert_eq!(auto.bdf_from_s, None);
    }

    #[test]
    fn bdf_follows_a_stiff_problem_with_far_fewer_evaluations() {
        let (y_bdf, n_bdf, times) = stiff(Method::Bdf);
        let (y_dp, n_dp, _) = stiff(Method::DormandPrince);
        let exact = 10.0f64.cos();
        assert!((y_bdf - exact).abs() < 1e-6, "{y_bdf} vs {exact}");
        assert!((y_dp - exact).abs() < 1e-6, "{y_dp} vs {exact}");
        assert!(
            n_bdf * 20 < n_dp,
            "BDF {n_bdf} against DP5 {n_dp} evaluations"
        );
        // Output at 0, 0.25, …, 10 exactly.
        assert_eq!(times.len(), 41);
        for (k, t) in times.iter().enumerate() {
            assert!((t - 0.25 * k as f64).abs() < 1e-12, "{t}");
        }
    }

    #[test]
    fn an_oscillator_keeps_its_phase_under_bdf() {
        // ẍ = −ω²x, ω = 2π, 5 periods: BDF damps a little; at rtol 1e-8 x(5) = 1 to 1e-4.
        let w = std::f64::consts::TAU;
        let mut last = [0.0; 2];
        integrate(
            |_, y: &[f64; 2], d: &mut [f64; 2]| -> Result<(), ()> {
                d[0] = y[1];
                d[1] = -w * w * y[0];
                Ok(())
            },
            0.0,
            5.0,
            [1.0, 0.0],
            0.5,
            &options(Method::Bdf),
            |_, y| last = *y,
        )
        .unwrap();
        assert!((last[0] - 1.0).abs() < 1e-4, "{last:?}");
    }

    #[test]
    fn a_right_hand_side_that_refuses_for_good_stops_the_run_with_its_reason() {
        let r = integrate(
            |t, y: &[f64; 1], d: &mut [f64; 1]| {
                if t > 0.5 {
                    return Err("off the contact geometry");
                }
                d[0] = -y[0];
                Ok(())
            },
            0.0,
            2.0,
            [1.0],
            0.1,
            &options(Method::Bdf),
            |_, _| {},
        );
        match r {
            Err(OdeError::Rhs { time_s, error }) => {
                assert_eq!(error, "off the contact geometry");
                assert!(time_s > 0.5, "{time_s}");
            }
            other => panic!("{other:?}"),
        }
    }
}
