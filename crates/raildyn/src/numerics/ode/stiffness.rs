//! Where a run turns stiff, and the hand-over of its rest from Dormand–Prince to BDF
//! ([`super::Method::Auto`]): the stiffness test of Hairer's DOPRI5 (Hairer and Wanner, *Solving
//! Ordinary Differential Equations II*, §IV.2), held over a stretch of simulated time so that
//! the short steps over a kink (a curve's transition beginning, a jump of the contact) are not
//! taken for it.

use super::bdf::{Grid, integrate_from};
use super::{OdeError, OdeOptions, OdeStatistics};

/// `h·ρ` beyond this is a step on Dormand–Prince's stability boundary (which crosses the
/// negative real axis near −3.3), ρ ≈ ‖k7 − k6‖/‖y₁ − y₆‖ the Jacobian's spectral radius along
/// the step (DOPRI5's test).
pub const STIFF_PRODUCT: f64 = 3.25;

/// Accepted steps in a row beyond [`STIFF_PRODUCT`] before a run can be stiff (DOPRI5's 15; six
/// steps within it in a row end the stretch).
pub const STIFF_STEPS: usize = 15;

/// Only steps shorter than this count, s: 10⁴ steps per simulated second. The creep modes of the
/// paper's vehicles (a real eigenvalue near −1,000 1/s at 20 m/s) hold Dormand–Prince near 3 ms,
/// which it takes as it is; a damper of 1e9 N·s/m held it near 1 µs (50 s of CPU for 0.3 s).
pub const AUTO_SWITCH_STEP_S: f64 = 1e-4;

/// And the stretch must last this long, s (raildyn's choice): DOPRI5's 15 steps alone took the
/// bogie's short steps through the start of a curve's transition on the elastic contact
/// (S1002/60E1, 1 000 m, t = 1 s) for stiffness; a stiff damper's stretch passes 1 ms within a
/// few thousand evaluations.
pub const AUTO_SWITCH_SPAN_S: f64 = 1e-3;

/// Hairer's test over the accepted steps, with [`AUTO_SWITCH_STEP_S`] and
/// [`AUTO_SWITCH_SPAN_S`].
#[derive(Debug, Default)]
pub(super) struct StiffnessTest {
    stiff: usize,
    not_stiff: usize,
    since_s: f64,
}

impl StiffnessTest {
    /// One accepted step of length `step` that started at `t` with its `h·ρ`: true once the
    /// run is stiff.
    pub(super) fn accepted(&mut self, h_rho: f64, step: f64, t: f64) -> bool {
        if h_rho > STIFF_PRODUCT && step < AUTO_SWITCH_STEP_S {
            if self.stiff == 0 {
                self.since_s = t;
            }
            self.not_stiff = 0;
            self.stiff += 1;
        } else {
            self.not_stiff += 1;
            if self.not_stiff == 6 || step >= AUTO_SWITCH_STEP_S {
                self.stiff = 0;
            }
        }
        self.stiff >= STIFF_STEPS && t + step - self.since_s >= AUTO_SWITCH_SPAN_S
    }
}

/// Where Dormand–Prince stops on a stiff run, for BDF to go on from.
pub(super) struct HandOver<const N: usize> {
    /// The time and state reached.
    pub at: (f64, [f64; N]),
    /// The run's outputs, the next one still to observe.
    pub grid: Grid,
    /// The step Dormand–Prince would take next: BDF's first.
    pub first_step: f64,
    /// What Dormand–Prince cost.
    pub stats: OdeStatistics,
}

impl<const N: usize> HandOver<N> {
    /// The rest of the run, to `t1`, by BDF within what is left of `options.max_steps`; the
    /// statistics of the whole.
    pub(super) fn finish<E2>(
        self,
        f: impl FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E2>,
        t1: f64,
        options: &OdeOptions,
        observe: impl FnMut(f64, &[f64; N]),
        active: usize,
    ) -> Result<OdeStatistics, OdeError<E2>> {
        let s = self.stats;
        let rest = OdeOptions {
            first_step: self.first_step,
            max_steps: options.max_steps.saturating_sub(s.steps + s.rejected),
            ..*options
        };
        let more = integrate_from(f, self.at, t1, self.grid, &rest, observe, active)?;
        Ok(OdeStatistics {
            steps: s.steps + more.steps,
            rejected: s.rejected + more.rejected,
            evaluations: s.evaluations + more.evaluations,
            bdf_from_s: Some(self.at.0),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stretch_of_short_stiff_steps_must_last_before_it_counts() {
        let mut s = StiffnessTest::default();
        // 1 µs steps beyond the boundary: stiff once 15 and 1 ms have passed.
        let mut t = 0.0;
        let mut at = None;
        for i in 0..2_000 {
            if s.accepted(4.0, 1e-6, t) && at.is_none() {
                at = Some((i, t));
            }
            t += 1e-6;
        }
        let (i, t) = at.expect("stiff");
        assert!(
            i >= STIFF_STEPS && (t - AUTO_SWITCH_SPAN_S).abs() < 2e-6,
            "{i} {t}"
        );
        // Long steps never count, nor do short ones within the boundary.
        let mut s = StiffnessTest::default();
        assert!((0..10_000).all(|i| !s.accepted(4.0, 1e-3, i as f64 * 1e-3)));
        assert!((0..10_000).all(|i| !s.accepted(1.0, 1e-6, i as f64 * 1e-6)));
    }
}
