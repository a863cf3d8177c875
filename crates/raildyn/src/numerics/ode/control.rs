//! Dormand–Prince's step control (`numerics::ode`): the PI controller of the step size on the
//! error estimate, and Hairer's starting step.

use super::OdeOptions;

/// Dormand–Prince's step size: a PI controller on the error estimate (Hairer's DOPRI5
/// constants: β = 0.04, safety 0.9, growth in [0.2, 5]).
pub(super) struct StepControl {
    /// The next step, s.
    pub(super) h: f64,
    /// The last accepted step's error (at least 1e-4).
    pub(super) previous_error: f64,
    /// After a rejection the next accepted step does not grow (Hairer's DOPRI5: facmax = 1
    /// after a reject), or it is rejected again at the same obstacle.
    pub(super) after_reject: bool,
}

impl StepControl {
    /// After an accepted `step` with error `err` (in tolerances); `landing` if it was cut to
    /// land on an output time.
    pub(super) fn accepted(&mut self, err: f64, step: f64, landing: bool, max_step: f64) {
        let factor = if err == 0.0 {
            5.0
        } else {
            0.9 * err.powf(-0.7 / 5.0) * self.previous_error.powf(0.4 / 5.0)
        };
        self.previous_error = err.max(1e-4);
        // A step cut to land on an output time does not shrink the next one.
        let base = if landing { self.h.max(step) } else { step };
        let most = if self.after_reject { 1.0 } else { 5.0 };
        self.after_reject = false;
        self.h = (base * factor.clamp(0.2, most)).min(max_step);
    }

    /// After a `step` rejected with error `err`.
    pub(super) fn rejected(&mut self, err: f64, step: f64) {
        self.after_reject = true;
        self.h = step * (0.9 * err.powf(-0.2)).clamp(0.2, 1.0);
    }

    /// After a `step` whose stage the right-hand side refused.
    pub(super) fn refused(&mut self, step: f64) {
        self.after_reject = true;
        self.h = 0.25 * step;
    }
}

/// Hairer's starting step: 1 % of |y|/|y'| in the tolerance's norm.
pub(super) fn starting_step<const N: usize>(
    y: &[f64; N],
    dy: &[f64; N],
    options: &OdeOptions,
    active: usize,
) -> f64 {
    let (mut d0, mut d1) = (0.0f64, 0.0f64);
    for i in 0..active {
        let s = options.atol + options.rtol * y[i].abs();
        d0 += (y[i] / s).powi(2);
        d1 += (dy[i] / s).powi(2);
    }
    let (d0, d1) = ((d0 / active as f64).sqrt(), (d1 / active as f64).sqrt());
    if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    }
}
