//! Nonlinear time-domain simulation of a wheelset on straight track (issue 13, first floor):
//! the equations of `vehicle::dynamics` integrated by `numerics::ode` (Dormand–Prince 5(4)),
//! from an initial lateral offset at constant speed, the free wheelset or the one restrained by
//! `[restraint]` springs to a frame moving at V.

use crate::model::{Model, ModelError, wheelset_inertia};
use crate::numerics::ode::{OdeError, OdeOptions, OdeStatistics, integrate};
use crate::vehicle::dynamics::{DynamicsError, WheelsetModel, WheelsetMotion};
use serde::Serialize;

/// A run: speed, duration, the initial disturbance and the output step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelsetRun {
    /// `V`, m/s.
    pub speed_m_s: f64,
    /// Simulated time, s.
    pub duration_s: f64,
    /// `y(0)`, m (the wheelset starts at rest in yaw and velocity).
    pub initial_lateral_m: f64,
    /// Time between output samples, s.
    pub output_step_s: f64,
    /// Solver tolerances.
    pub options: OdeOptions,
}

/// One output sample.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WheelsetSample {
    /// t, s.
    pub time_s: f64,
    /// Distance run, m.
    pub distance_m: f64,
    /// `y`, m.
    pub lateral_m: f64,
    /// `α`, rad.
    pub yaw_rad: f64,
    /// `ẏ`, m/s.
    pub lateral_velocity_m_s: f64,
    /// `α̇`, rad/s.
    pub yaw_rate_rad_s: f64,
}

/// A run's time history and what it cost.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WheelsetHistory {
    /// The samples, every `output_step_s`.
    pub samples: Vec<WheelsetSample>,
    /// Steps, rejections, evaluations.
    pub statistics: OdeStatistics,
}

/// Why a run failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SimulationError {
    /// The model could not be assembled.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// A parameter of the run breaks its rule.
    #[error(transparent)]
    Invalid(#[from] crate::invalid::InvalidInput),
    /// The integration stopped.
    #[error("the integration stopped: {0}")]
    Integration(#[from] OdeError<DynamicsError>),
}

impl WheelsetRun {
    fn check(&self) -> Result<(), crate::invalid::InvalidInput> {
        use crate::invalid::InvalidInput;
        for (name, v) in [
            ("speed_m_s", self.speed_m_s),
            ("duration_s", self.duration_s),
            ("output_step_s", self.output_step_s),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(InvalidInput::new(name, v, "must be positive"));
            }
        }
        if !(self.initial_lateral_m.is_finite() && self.initial_lateral_m.abs() < 0.05) {
            return Err(InvalidInput::new(
                "initial_lateral_m",
                self.initial_lateral_m,
                "must lie within ±50 mm",
            ));
        }
        if self.duration_s / self.output_step_s > 1e8 {
            return Err(InvalidInput::new(
                "output_step_s",
                self.output_step_s,
                "gives more than 10^8 samples",
            ));
        }
        Ok(())
    }
}

/// Simulates the model's wheelset (free, or on the `[restraint]` springs when they are set).
pub fn simulate_wheelset(
    model: &Model,
    run: &WheelsetRun,
) -> Result<WheelsetHistory, SimulationError> {
    simulate_wheelset_with_progress(model, run, &|_| {})
}

/// [`simulate_wheelset`], telling `progress` the simulated time (s) at every output sample.
pub fn simulate_wheelset_with_progress(
    model: &Model,
    run: &WheelsetRun,
    progress: &dyn Fn(f64),
) -> Result<WheelsetHistory, SimulationError> {
    run.check()?;
    let bogie = model.bogie()?;
    let config = model.config();
    let w = WheelsetModel {
        geometry: bogie.geometry.as_ref(),
        inertia: wheelset_inertia(config),
        rolling_radius_m: bogie.bogie.rolling_radius_m,
        creep: &bogie.creep,
        effects: bogie.effects,
        flange: bogie.flange_contact.as_ref(),
    };
    let (ky, kpsi) = (
        config.restraint.lateral_stiffness_n_m,
        config.restraint.yaw_stiffness_n_m_rad,
    );
    let v = run.speed_m_s;
    let mut caches = [None, None];
    let rhs = |_t: f64, s: &[f64; 4], d: &mut [f64; 4]| -> Result<(), DynamicsError> {
        let m = WheelsetMotion {
            y_m: s[0],
            yaw_rad: s[1],
            y_velocity_m_s: s[2],
            yaw_rate_rad_s: s[3],
        };
        let e = w.equations(&m, v, &mut caches)?;
        d[0] = s[2];
        d[1] = s[3];
        d[2] = (e.force[0] - ky * s[0]) / e.mass[0];
        d[3] = (e.force[1] - kpsi * s[1]) / e.mass[1];
        Ok(())
    };
    let mut samples = Vec::with_capacity((run.duration_s / run.output_step_s) as usize + 2);
    let statistics = integrate(
        rhs,
        0.0,
        run.duration_s,
        [run.initial_lateral_m, 0.0, 0.0, 0.0],
        run.output_step_s,
        &run.options,
        |t, s| {
            progress(t);
            samples.push(WheelsetSample {
                time_s: t,
                distance_m: v * t,
                lateral_m: s[0],
                yaw_rad: s[1],
                lateral_velocity_m_s: s[2],
                yaw_rate_rad_s: s[3],
            })
        },
    )?;
    Ok(WheelsetHistory {
        samples,
        statistics,
    })
}

/// What a run did, in a few numbers.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WheelsetSummary {
    /// Largest |y|, m.
    pub max_abs_lateral_m: f64,
    /// RMS of y over the run's second half, m.
    pub rms_lateral_second_half_m: f64,
    /// The envelope's rate σ from the peaks of y over the run's second half, 1/s (`None`:
    /// fewer than two peaks there).
    pub envelope_rate_per_s: Option<f64>,
    /// The mean frequency of those peaks, Hz.
    pub frequency_hz: Option<f64>,
    /// `decays`, `grows` (the peaks of the second half change by more than 5 %), `steady` (a
    /// limit cycle or a neutral motion), or `aperiodic` (no oscillation to judge).
    pub motion: &'static str,
}

impl WheelsetHistory {
    /// The run's summary.
    pub fn summary(&self) -> WheelsetSummary {
        let s = &self.samples;
        let max_abs_lateral_m = s.iter().map(|p| p.lateral_m.abs()).fold(0.0, f64::max);
        let half = s.last().map_or(0.0, |p| 0.5 * p.time_s);
        let late: Vec<&WheelsetSample> = s.iter().filter(|p| p.time_s >= half).collect();
        let rms = if late.is_empty() {
            0.0
        } else {
            (late.iter().map(|p| p.lateral_m * p.lateral_m).sum::<f64>() / late.len() as f64).sqrt()
        };
        // Cycles between the up-crossings of zero; each cycle's largest y is its peak (a motion
        // that hits a flange has several local maxima per cycle).
        let mut crossings = Vec::new();
        for w in late.windows(2) {
            if w[0].lateral_m < 0.0 && w[1].lateral_m >= 0.0 {
                let f = w[0].lateral_m / (w[0].lateral_m - w[1].lateral_m);
                crossings.push(w[0].time_s + f * (w[1].time_s - w[0].time_s));
            }
        }
        let peaks: Vec<(f64, f64)> = crossings
            .windows(2)
            .map(|c| {
                late.iter()
                    .filter(|p| p.time_s >= c[0] && p.time_s < c[1])
                    .map(|p| (p.time_s, p.lateral_m))
                    .fold(
                        (c[0], f64::NEG_INFINITY),
                        |a, b| if b.1 > a.1 { b } else { a },
                    )
            })
            .filter(|p| p.1 > 0.0)
            .collect();
        let (rate, freq, change) = match (peaks.as_slice(), crossings.as_slice()) {
            ([first, .., last], [c0, .., cn]) if last.0 > first.0 => {
                let change = (last.1 / first.1).ln();
                (
                    Some(change / (last.0 - first.0)),
                    Some((crossings.len() - 1) as f64 / (cn - c0)),
                    change,
                )
            }
            _ => (None, None, 0.0),
        };
        // Over the second half the peaks change by more than 5 %: it decays or grows; else it
        // holds its amplitude (a limit cycle, or a neutral motion).
        let motion = match rate {
            Some(_) if change < -0.05 => "decays",
            Some(_) if change > 0.05 => "grows",
            Some(_) => "steady",
            None => "aperiodic",
        };
        WheelsetSummary {
            max_abs_lateral_m,
            rms_lateral_second_half_m: rms,
            envelope_rate_per_s: rate,
            frequency_hz: freq,
            motion,
        }
    }
}
