//! Time integration of `y' = f(t, y)` behind one interface ([`integrate`]): Dormand–Prince 5(4)
//! written here (`dormand_prince`, its step control in `control`), diffsol's variable-order BDF
//! (`bdf`), and the default [`Method::Auto`], which runs Dormand–Prince and hands the rest of a
//! run to BDF where the run turns stiff (`stiffness`: Hairer's test).
//!
//! Dormand–Prince is written here, and kept as the explicit method, for what docs/model.md §13
//! measured: it costs what diffsol's explicit TSIT45 costs per step and agrees with it to seven
//! digits; the implicit alternative for stiff, smooth runs is diffsol's BDF ([`Method::Bdf`]),
//! 14–15× fewer evaluations on the wheelset below its critical speed.

mod bdf;
mod control;
mod dormand_prince;
mod stiffness;

pub use stiffness::{AUTO_SWITCH_SPAN_S, AUTO_SWITCH_STEP_S, STIFF_PRODUCT, STIFF_STEPS};

/// Tolerances and limits of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OdeOptions {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance, per component (the state's units).
    pub atol: f64,
    /// The first step, s (0: chosen from the derivative).
    pub first_step: f64,
    /// The largest step, s.
    pub max_step: f64,
    /// Refuse to go on after this many steps.
    pub max_steps: usize,
    /// The method.
    pub method: Method,
    /// Dormand–Prince: cut the steps to land on every output time (each output then a step's
    /// own end point) instead of interpolating the outputs between steps (the default, `false`:
    /// the output step no longer bounds the step, and a run whose step the stability of its
    /// stiffest mode bounds takes the steps that bound allows).
    pub land_on_outputs: bool,
}

/// The integration method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum Method {
    /// Dormand–Prince 5(4), handing the rest of the run to BDF where it turns stiff: Hairer's
    /// test of DOPRI5 (`h·ρ` beyond [`STIFF_PRODUCT`] on [`STIFF_STEPS`] accepted steps in a
    /// row: the step held on the method's stability boundary) with steps below
    /// [`AUTO_SWITCH_STEP_S`] over [`AUTO_SWITCH_SPAN_S`] of the run. Where no step is that
    /// short the run is Dormand–Prince's to the bit.
    #[default]
    Auto,
    /// Dormand–Prince 5(4), explicit (this module), throughout.
    DormandPrince,
    /// Variable-order BDF (NDF), implicit, by diffsol (`bdf`): for stiff runs;
    /// `max_step` does not bound its steps.
    Bdf,
}

impl Method {
    /// `auto`, `dopri5` or `bdf`.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Auto => "auto",
            Self::DormandPrince => "dopri5",
            Self::Bdf => "bdf",
        }
    }

    /// From [`Method::as_str`]'s names.
    pub fn parse(text: &str) -> Option<Self> {
        match text {
            "auto" => Some(Self::Auto),
            "dopri5" => Some(Self::DormandPrince),
            "bdf" => Some(Self::Bdf),
            _ => None,
        }
    }
}

impl Default for OdeOptions {
    fn default() -> Self {
        Self {
            rtol: 1e-6,
            atol: 1e-9,
            first_step: 0.0,
            max_step: f64::INFINITY,
            max_steps: 10_000_000,
            method: Method::Auto,
            land_on_outputs: false,
        }
    }
}

/// What a run cost.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct OdeStatistics {
    /// Accepted steps.
    pub steps: usize,
    /// Rejected steps.
    pub rejected: usize,
    /// Evaluations of the right-hand side.
    pub evaluations: usize,
    /// Where BDF took the run from, s (`None`: Dormand–Prince throughout; the start for
    /// [`Method::Bdf`]; where it turned stiff for [`Method::Auto`]).
    pub bdf_from_s: Option<f64>,
}

/// Why a run stopped early.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum OdeError<E> {
    /// The right-hand side failed.
    #[error("at t = {time_s} s: {error}")]
    Rhs {
        /// Time, s.
        time_s: f64,
        /// Why.
        error: E,
    },
    /// The step fell below the round-off of t.
    #[error("at t = {time_s} s the step fell to {step_s:e} s: the motion is too stiff or singular")]
    StepTooSmall {
        /// Time, s.
        time_s: f64,
        /// Step, s.
        step_s: f64,
    },
    /// Too many steps.
    #[error("more than {0} steps")]
    TooManySteps(usize),
    /// The state left the finite numbers.
    #[error("at t = {0} s the state is not finite")]
    NotFinite(f64),
    /// The caller asked the run to stop ([`crate::interrupt`]).
    #[error("interrupted at t = {0} s")]
    Interrupted(f64),
    /// The implicit solver stopped (its own message).
    #[error("at t = {time_s} s the BDF solver stopped: {message}")]
    Solver {
        /// Time, s.
        time_s: f64,
        /// diffsol's message.
        message: String,
    },
}

/// Integrates `y' = f(t, y)` from `t0` to `t1` (> t0) with `y0`, calling `observe(t, y)` at
/// `t0` and at every output time `t0 + k·output_step` (between steps from the continuous
/// extension, or, with [`OdeOptions::land_on_outputs`], at steps cut to land on them) and at
/// `t1`. `f` writes the derivative into its last argument; state of `N` components.
pub fn integrate<const N: usize, E2>(
    f: impl FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E2>,
    t0: f64,
    t1: f64,
    y0: [f64; N],
    output_step: f64,
    options: &OdeOptions,
    observe: impl FnMut(f64, &[f64; N]),
) -> Result<OdeStatistics, OdeError<E2>> {
    integrate_active(f, t0, t1, y0, output_step, options, observe, N)
}

/// [`integrate`] of a system of `active` states held in the first `active` of `N` (a size
/// the compiler knows; the others are zero, and `f` must leave their rates zero): the error
/// norms are those of the `active` states, so that the steps are those of the system itself.
#[allow(clippy::too_many_arguments)]
pub fn integrate_active<const N: usize, E2>(
    f: impl FnMut(f64, &[f64; N], &mut [f64; N]) -> Result<(), E2>,
    t0: f64,
    t1: f64,
    y0: [f64; N],
    output_step: f64,
    options: &OdeOptions,
    observe: impl FnMut(f64, &[f64; N]),
    active: usize,
) -> Result<OdeStatistics, OdeError<E2>> {
    let active = active.clamp(1, N);
    match options.method {
        Method::Bdf => {
            let grid = bdf::Grid {
                t0,
                step: output_step,
                next: 0,
            };
            bdf::integrate_from(f, (t0, y0), t1, grid, options, observe, active)
        }
        _ => dormand_prince::integrate(f, t0, t1, y0, output_step, options, observe, active),
    }
}
