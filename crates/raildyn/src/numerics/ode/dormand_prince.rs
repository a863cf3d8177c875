//! An explicit adaptive Runge–Kutta integrator: Dormand–Prince 5(4) (Hairer, Nørsett and
//! Wanner, *Solving Ordinary Differential Equations I*, §II.5, Table 5.2), the error of the
//! embedded 4th-order solution controlled per component by `atol + rtol·|y|` (RMS norm), the step
//! by Gustafsson's PI controller (ibid. §IV.2, exponents 0.7/5 and 0.4/5, safety 0.9, growth
//! limited to [0.2, 5]). First same as last: six evaluations per accepted step. Output times
//! between steps are filled by the method's continuous extension of order 4 (Shampine 1986, as in
//! Hairer's DOPRI5 code: no extra evaluation), so the output step does not bound the steps;
//! [`OdeOptions::land_on_outputs`] cuts the steps to land on them instead.

use super::control::{StepControl, starting_step};
use super::stiffness::StiffnessTest;
use super::{Method, OdeError, OdeOptions, OdeStatistics};

// Dormand–Prince 5(4) coefficients.
const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// The continuous extension's weights of k1, k3 … k7 (Shampine 1986; Hairer, Nørsett and Wanner,
/// §II.6, the dense output of DOPRI5), order 4.
const D: [f64; 7] = [
    -12_715_105_075.0 / 11_282_082_432.0,
    0.0,
    87_487_479_700.0 / 32_700_410_799.0,
    -10_690_763_975.0 / 1_880_347_072.0,
    701_980_252_875.0 / 199_316_789_632.0,
    -1_453_857_185.0 / 822_651_844.0,
    69_997_945.0 / 29_380_423.0,
];

/// The 5th-order weights minus the embedded 4th-order ones.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// [`super::integrate_active`] by Dormand–Prince; with [`Method::Auto`] the rest of a run that
/// turns stiff by BDF (`super::stiffness`).
#[allow(clippy::too_many_arguments)]
pub(super) fn integrate<const N: usize, E2>(
    mut f: impl FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E2>,
    t0: f64,
    t1: f64,
    y0: [f64; N],
    output_step: f64,
    options: &OdeOptions,
    mut observe: impl FnMut(f64, &[f64; N]),
    active: usize,
) -> Result<OdeStatistics, OdeError<E2>> {
    let mut stats = OdeStatistics::default();
    let mut t = t0;
    let mut y = y0;
    let mut k = [[0.0; N]; 7];
    let mut eval = |t: f64, y: &[f64; N], out: &mut [f64; N], stats: &mut OdeStatistics| {
        stats.evaluations += 1;
        f(t, y, out).map_err(|error| OdeError::Rhs { time_s: t, error })
    };
    eval(t, &y, &mut k[0], &mut stats)?;
    observe(t, &y);
    let h = first_step(&y, &k[0], options, active, t1 - t0, output_step);
    let mut outputs = Outputs {
        t0,
        t1,
        step: output_step,
        k: 1,
    };
    let mut control = StepControl {
        h,
        previous_error: 1e-4,
        after_reject: false,
    };
    let mut y_new;
    let auto = options.method == Method::Auto;
    let mut stiffness = StiffnessTest::default();
    let mut stiff = false;
    while t < t1 {
        if crate::interrupt::requested() {
            return Err(OdeError::Interrupted(t));
        }
        if stats.steps + stats.rejected >= options.max_steps {
            return Err(OdeError::TooManySteps(options.max_steps));
        }
        let (step, landing, target) = next_step(t, t1, &outputs, &control, options)?;
        // A stage the right-hand side refuses (a trial state beyond what the model takes, as a
        // step too long into a flange) rejects the step; the run fails only when the step has
        // shrunk to round-off.
        let (err, h_rho) = match stages(&mut eval, t, &y, step, &mut k, &mut stats, options, active)
        {
            Ok((next, err, h_rho)) => {
                y_new = next;
                (err, h_rho)
            }
            Err(e) => {
                if step <= 1e-12 * t.abs().max(1.0) {
                    return Err(e);
                }
                stats.rejected += 1;
                control.refused(step);
                continue;
            }
        };
        if !err.is_finite() {
            return Err(OdeError::NotFinite(t));
        }
        if err <= 1.0 {
            stats.steps += 1;
            let t_new = if landing { target } else { t + step };
            let started = t;
            outputs.passed(t, step, t_new, (&y, &y_new), &k, &mut observe);
            t = t_new;
            y = y_new;
            k[0] = k[6];
            control.accepted(err, step, landing, options.max_step);
            if auto && stiffness.accepted(h_rho, step, started) && t < t1 {
                stiff = true;
                break;
            }
        } else {
            stats.rejected += 1;
            control.rejected(err, step);
        }
    }
    if !stiff {
        return Ok(stats);
    }
    let grid = super::bdf::Grid {
        t0,
        step: output_step,
        next: outputs.k,
    };
    let (at, first_step) = ((t, y), control.h);
    super::stiffness::HandOver::<N> {
        at,
        grid,
        first_step,
        stats,
    }
    .finish(f, t1, options, observe, active)
}

/// The next step from `t`: the controller's, cut to land on `t1` (or on the next output where
/// the steps land on them) where it reaches it; with whether it lands and where it aims. A step
/// below the round-off of t that does not land is the error.
fn next_step<E2>(
    t: f64,
    t1: f64,
    outputs: &Outputs,
    control: &StepControl,
    options: &OdeOptions,
) -> Result<(f64, bool, f64), OdeError<E2>> {
    let target = if options.land_on_outputs {
        outputs.next().min(t1)
    } else {
        t1
    };
    let step = control.h;
    if t + step >= target - 1e-12 * target.abs().max(1.0) {
        return Ok((target - t, true, target));
    }
    if step <= 1e-14 * t.abs().max(1.0) {
        return Err(OdeError::StepTooSmall {
            time_s: t,
            step_s: step,
        });
    }
    Ok((step, false, target))
}

/// The first step: as given, else Hairer's start; within the largest step, the run and (landing
/// on the outputs) the output step.
fn first_step<const N: usize>(
    y: &[f64; N],
    dy: &[f64; N],
    options: &OdeOptions,
    active: usize,
    span: f64,
    output_step: f64,
) -> f64 {
    let h = if options.first_step > 0.0 {
        options.first_step
    } else {
        starting_step(y, dy, options, active)
    };
    let h = h.min(options.max_step).min(span);
    if options.land_on_outputs {
        h.min(output_step)
    } else {
        h
    }
}

/// The output times `t0 + k·output_step` (not summed, so no drift), the last one `t1` itself.
struct Outputs {
    t0: f64,
    t1: f64,
    step: f64,
    /// The next one's k.
    k: u64,
}

impl Outputs {
    fn next(&self) -> f64 {
        let t = self.t0 + self.k as f64 * self.step;
        if t > self.t1 - 1e-9 * self.step {
            self.t1
        } else {
            t
        }
    }

    /// Observes the output times that the accepted step of length `step` (the one its stages
    /// took) from `(t, y)` to `(t_new, y_new)` passes, from its continuous extension (one at
    /// its end from its end point).
    fn passed<const N: usize>(
        &mut self,
        t: f64,
        step: f64,
        t_new: f64,
        (y, y_new): (&[f64; N], &[f64; N]),
        k: &[[f64; N]; 7],
        observe: &mut impl FnMut(f64, &[f64; N]),
    ) {
        let mut dense = None;
        while self.next() <= t_new {
            let at = self.next();
            if at == t_new {
                observe(t_new, y_new);
            } else {
                let d = dense.get_or_insert_with(|| Dense::of(y, y_new, k, step));
                observe(at, &d.at((at - t) / step));
            }
            if at >= self.t1 {
                break;
            }
            self.k += 1;
        }
    }
}

/// One step's continuous extension: `y(t + θh) = r1 + θ·(r2 + (1 − θ)·(r3 + θ·(r4 + (1 − θ)·r5)))`
/// (Hairer's CONTD5 form of Shampine's interpolant).
struct Dense<const N: usize> {
    r: [[f64; N]; 5],
}

impl<const N: usize> Dense<N> {
    fn of(y0: &[f64; N], y1: &[f64; N], k: &[[f64; N]; 7], h: f64) -> Self {
        let mut r = [[0.0; N]; 5];
        for i in 0..N {
            let dy = y1[i] - y0[i];
            let b = h * k[0][i] - dy;
            r[0][i] = y0[i];
            r[1][i] = dy;
            r[2][i] = b;
            r[3][i] = dy - h * k[6][i] - b;
            r[4][i] = h * D.iter().zip(k.iter()).map(|(d, kj)| d * kj[i]).sum::<f64>();
        }
        Self { r }
    }

    fn at(&self, theta: f64) -> [f64; N] {
        let t1 = 1.0 - theta;
        let r = &self.r;
        std::array::from_fn(|i| {
            r[0][i] + theta * (r[1][i] + t1 * (r[2][i] + theta * (r[3][i] + t1 * r[4][i])))
        })
    }
}

/// The six stages of one step of length `step` from `(t, y)` (`k[0]` = y'(t)), leaving the
/// stages' derivatives in `k` (`k[6]` = y'(t + step), first same as last): the 5th-order state,
/// the error estimate in the tolerance's RMS norm over the first `active` states, and Hairer's
/// stiffness estimate `h·‖k7 − k6‖/‖y₁ − y₆‖` (y₆ the sixth stage's state, y₁ the step's end).
#[allow(clippy::too_many_arguments)]
fn stages<const N: usize, E2>(
    eval: &mut impl FnMut(f64, &[f64; N], &mut [f64; N], &mut OdeStatistics) -> Result<(), OdeError<E2>>,
    t: f64,
    y: &[f64; N],
    step: f64,
    k: &mut [[f64; N]; 7],
    stats: &mut OdeStatistics,
    options: &OdeOptions,
    active: usize,
) -> Result<([f64; N], f64, f64), OdeError<E2>> {
    let mut stage = [0.0; N];
    let mut sixth = [0.0; N];
    for s in 1..7 {
        if s == 6 {
            sixth = stage;
        }
        for i in 0..N {
            let mut acc = 0.0;
            for (j, a) in A[s].iter().enumerate().take(s) {
                acc += a * k[j][i];
            }
            stage[i] = y[i] + step * acc;
        }
        eval(t + C[s] * step, &stage, &mut k[s], stats)?;
    }
    let mut err = 0.0;
    let (mut num, mut den) = (0.0, 0.0);
    for i in 0..active {
        let mut e = 0.0;
        for (j, w) in E.iter().enumerate() {
            e += w * k[j][i];
        }
        let s = options.atol + options.rtol * y[i].abs().max(stage[i].abs());
        err += (step * e / s).powi(2);
        num += (k[6][i] - k[5][i]).powi(2);
        den += (stage[i] - sixth[i]).powi(2);
    }
    let h_rho = if den > 0.0 {
        step * (num / den).sqrt()
    } else {
        0.0
    };
    Ok((stage, (err / active as f64).sqrt(), h_rho))
}

#[cfg(test)]
mod tests {
    use super::super::{OdeOptions, integrate};

    /// ẍ = −ω²x as a first-order system `(x, v)`.
    fn oscillator(w: f64) -> impl FnMut(f64, &[f64; 2], &mut [f64; 2]) -> Result<(), ()> {
        move |_, y, d| {
            d[0] = y[1];
            d[1] = -w * w * y[0];
            Ok(())
        }
    }

    #[test]
    fn an_undamped_oscillator_keeps_its_energy_and_phase() {
        // ẍ = −ω²x, ω = 2π: after 10 periods x = 1, v = 0 to the tolerance.
        let w = std::f64::consts::TAU;
        let mut last = [0.0; 2];
        let stats = integrate(
            oscillator(w),
            0.0,
            10.0,
            [1.0, 0.0],
            0.5,
            &OdeOptions {
                rtol: 1e-10,
                atol: 1e-12,
                ..OdeOptions::default()
            },
            |_, y| last = *y,
        )
        .unwrap();
        assert!(
            (last[0] - 1.0).abs() < 1e-8 && last[1].abs() < 1e-7,
            "{last:?}"
        );
        assert!(stats.evaluations == 1 + 6 * (stats.steps + stats.rejected));
    }

    /// Outputs between steps come from the continuous extension: on ẍ = −ω²x with ω = 2π and
    /// x(0) = 1, sampled every 2 ms, each within 1e-6 of cos ωt (closed form) with a fifth as
    /// many steps as outputs; landing on every output instead takes a step per output, to the
    /// same accuracy.
    #[test]
    fn outputs_between_steps_follow_the_solution() {
        let w = std::f64::consts::TAU;
        let run = |land_on_outputs: bool| {
            let mut worst = 0.0f64;
            let mut n = 0;
            let stats = integrate(
                oscillator(w),
                0.0,
                2.0,
                [1.0, 0.0],
                0.002,
                &OdeOptions {
                    rtol: 1e-8,
                    atol: 1e-10,
                    land_on_outputs,
                    ..OdeOptions::default()
                },
                |t, y| {
                    n += 1;
                    worst = worst.max((y[0] - (w * t).cos()).abs());
                },
            )
            .unwrap();
            (stats, worst, n)
        };
        let (dense, worst, n) = run(false);
        assert_eq!(n, 1001);
        assert!(worst < 1e-6, "{worst}");
        assert!(dense.steps < 250, "{dense:?}");
        let (landed, worst, n) = run(true);
        assert_eq!(n, 1001);
        assert!(worst < 1e-6, "{worst}");
        assert!(landed.steps >= 1000, "{landed:?}");
    }

    #[test]
    fn outputs_land_on_their_times() {
        let mut times = Vec::new();
        integrate(
            |_, y: &[f64; 1], d: &mut [f64; 1]| -> Result<(), ()> {
                d[0] = -y[0];
                Ok(())
            },
            0.0,
            1.0,
            [1.0],
            0.25,
            &OdeOptions::default(),
            |t, y| times.push((t, y[0])),
        )
        .unwrap();
        let t: Vec<f64> = times.iter().map(|p| p.0).collect();
        assert_eq!(t, [0.0, 0.25, 0.5, 0.75, 1.0]);
        assert!((times[4].1 - (-1.0f64).exp()).abs() < 1e-6);
    }

    #[test]
    fn output_times_do_not_drift_onto_the_end() {
        // 12.9 s by 0.1 s: 130 outputs, the last exactly at 12.9 (summing 0.1 would land a
        // 3e-14 s step before it).
        let mut n = 0;
        let mut last = 0.0;
        integrate(
            |_, y: &[f64; 1], d: &mut [f64; 1]| -> Result<(), ()> {
                d[0] = -y[0];
                Ok(())
            },
            0.0,
            12.9,
            [1.0],
            0.1,
            &OdeOptions::default(),
            |t, _| {
                n += 1;
                last = t;
            },
        )
        .unwrap();
        assert_eq!((n, last), (130, 12.9));
    }
}
