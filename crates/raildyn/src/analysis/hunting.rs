//! The nonlinear critical speed: where hunting lives in the nonlinear equations of
//! [`super::simulation`], by the three methods Polach's studies of bogie stability assessment
//! compare — the limit-cycle amplitude against speed from constant-speed runs (a bifurcation
//! diagram), the initial-disturbance method (the speed above which a given disturbance no longer
//! decays, bracketed by bisection), and the ramp method (the speed falling slowly from above
//! the linear critical speed: where the limit cycle dies out). docs/model.md §13.2.
//!
//! What is measured of a run is the first wheelset's lateral displacement y (m).

use super::simulation::{SimulationError, SystemHistory, WheelsetRun, simulate_system};
use crate::invalid::InvalidInput;
use crate::model::Model;
use crate::numerics::bracket::{BisectOptions, BracketError, bisect, check};
use crate::numerics::ode::OdeOptions;
use crate::vehicle::StabilityModel;
use rayon::prelude::*;
use serde::Serialize;

/// One constant-speed run from a disturbance.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Amplitude {
    /// V, m/s.
    pub speed_m_s: f64,
    /// The largest |y| over the run's last quarter, m: the limit cycle's amplitude where the
    /// motion settled on one, about zero where it decayed.
    pub amplitude_m: f64,
    /// The largest |y| over the run's third quarter, m.
    pub previous_amplitude_m: f64,
    /// The envelope's rate σ over the run's second half, 1/s (from its peaks; `None` without
    /// an oscillation).
    pub envelope_rate_per_s: Option<f64>,
    /// The motion decays: its envelope falls faster than [`DECAY_RATE_PER_S`] over the second
    /// half (or, without an oscillation, the last quarter's largest |y| lies below the third
    /// quarter's); a limit cycle holds its amplitude.
    pub decays: bool,
    /// The time at which the run left the contact geometry (the wheel climbed its flange, the
    /// wheelset ran beyond the profile table's range of shifts, or in elastic contact a wheel
    /// lifted off its rail and the wheelset rolled over, or the height and roll found no
    /// balance in flange contact), s: such a run does not
    /// decay, and its amplitudes are NaN (no limit cycle to measure).
    pub left_geometry_at_s: Option<f64>,
}

/// A run decays when the envelope of its second half falls at a rate below −this, 1/s. A limit
/// cycle's envelope holds to better (|σ| ≤ 5e-4 1/s measured on the paper's bogie on its
/// flange at 52.5–60 m/s, 10 s runs); a motion near the critical speed that decays more slowly
/// counts as persisting, which moves the disturbance method's bracket down by this/(dσ/dV)
/// (about 0.03 m/s for the paper's bogie, dσ/dV ≈ 0.06 1/s per m/s near its Vc).
pub const DECAY_RATE_PER_S: f64 = 2e-3;

/// What the constant-speed runs share.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunSettings {
    /// The model.
    pub model: StabilityModel,
    /// The first wheelset's initial lateral displacement, m.
    pub disturbance_m: f64,
    /// Simulated time of each run, s.
    pub duration_s: f64,
    /// Output step, s (the amplitude is read off the samples).
    pub output_step_s: f64,
    /// Integrator tolerances.
    pub options: OdeOptions,
}

impl RunSettings {
    /// A run of `model` from `disturbance_m` for `duration_s`, sampled every 2 ms.
    pub fn new(model: StabilityModel, disturbance_m: f64, duration_s: f64) -> Self {
        Self {
            model,
            disturbance_m,
            duration_s,
            output_step_s: 0.002,
            options: OdeOptions::default(),
        }
    }

    fn run(&self, speed_m_s: f64, speed_to_m_s: Option<f64>) -> WheelsetRun {
        WheelsetRun {
            speed_m_s,
            speed_to_m_s,
            duration_s: self.duration_s,
            initial_lateral_m: self.disturbance_m,
            output_step_s: self.output_step_s,
            options: self.options,
        }
    }
}

fn lateral(h: &SystemHistory) -> Vec<f64> {
    let iy = h.wheelsets[0].0;
    h.states.iter().map(|s| s[iy]).collect()
}

/// When a run stopped because it left what the contact models (the wheel climbed its flange
/// past the profile table, a wheel lifted or climbed its flange in the elastic contact, or the
/// elastic balance failed otherwise), s; `None` for any other error.
pub fn left_geometry_at(e: &SimulationError) -> Option<f64> {
    use crate::vehicle::wheelset::dynamics::DynamicsError as D;
    match e {
        SimulationError::Integration(crate::numerics::ode::OdeError::Rhs {
            time_s,
            error: D::Geometry(_) | D::WheelLift { .. } | D::FlangeClimb { .. } | D::Balance(_),
        }) => Some(*time_s),
        _ => None,
    }
}

/// One constant-speed run and its amplitudes.
pub fn amplitude_at(
    model: &Model,
    settings: &RunSettings,
    speed_m_s: f64,
) -> Result<Amplitude, SimulationError> {
    let h = match simulate_system(
        model,
        settings.model,
        &settings.run(speed_m_s, None),
        &|_| {},
    ) {
        Ok(h) => h,
        Err(e) => {
            let Some(time_s) = left_geometry_at(&e) else {
                return Err(e);
            };
            return Ok(Amplitude {
                speed_m_s,
                amplitude_m: f64::NAN,
                previous_amplitude_m: f64::NAN,
                envelope_rate_per_s: None,
                decays: false,
                left_geometry_at_s: Some(time_s),
            });
        }
    };
    let y = lateral(&h);
    let n = y.len();
    let q = (n / 4).max(1);
    let max_abs = |s: &[f64]| s.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let late = max_abs(&y[n.saturating_sub(q)..]);
    let previous = max_abs(&y[n.saturating_sub(2 * q)..n.saturating_sub(q)]);
    let rate = super::simulation::summarise(&h.time_s, &y).envelope_rate_per_s;
    let decays = match rate {
        Some(r) => r < -DECAY_RATE_PER_S,
        None => late < previous || late < super::simulation::RESOLUTION_M,
    };
    Ok(Amplitude {
        speed_m_s,
        amplitude_m: late,
        previous_amplitude_m: previous,
        envelope_rate_per_s: rate,
        decays,
        left_geometry_at_s: None,
    })
}

/// The limit-cycle amplitude at each speed (a bifurcation diagram's points), the runs in
/// parallel; the result in the order of `speeds` whatever the threads.
pub fn bifurcation(
    model: &Model,
    settings: &RunSettings,
    speeds: &[f64],
) -> Result<Vec<Amplitude>, SimulationError> {
    speeds
        .par_iter()
        .map(|&v| amplitude_at(model, settings, v))
        .collect()
}

/// The bifurcation diagram's nonlinear critical speed: the lowest speed run from which on no
/// run decays (the slowest run's if none decays; `None` if the fastest still decays).
pub fn persisting_from(points: &[Amplitude]) -> Option<f64> {
    let mut sorted: Vec<&Amplitude> = points.iter().collect();
    sorted.sort_by(|a, b| a.speed_m_s.total_cmp(&b.speed_m_s));
    match sorted.iter().rposition(|p| p.decays) {
        None => sorted.first().map(|p| p.speed_m_s),
        Some(i) => sorted.get(i + 1).map(|p| p.speed_m_s),
    }
}

/// The initial-disturbance method's answer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DisturbanceResult {
    /// The speed bracketed: the disturbance decays below it and does not above, m/s (the
    /// bracket's middle); `None` when it decays at `speed_max_m_s` or not at `speed_min_m_s`.
    pub critical_speed_m_s: Option<f64>,
    /// The bracket: the highest speed found to decay, m/s.
    pub decays_at_m_s: Option<f64>,
    /// The lowest speed found not to decay, m/s.
    pub persists_at_m_s: Option<f64>,
    /// Every run, in the order made.
    pub runs: Vec<Amplitude>,
}

/// Bisections of the initial-disturbance method at most: 60 halve any bracket of speeds below
/// its floats' spacing (a bracket of 300 m/s to 2.6e-16 m/s).
const MAX_BISECTIONS: usize = 60;

/// The initial-disturbance method: bisection over `speed_min_m_s`–`speed_max_m_s` until the
/// bracket is narrower than `tolerance_m_s` (at least four float spacings at the upper speed;
/// 60 runs at most).
pub fn initial_disturbance(
    model: &Model,
    settings: &RunSettings,
    speed_min_m_s: f64,
    speed_max_m_s: f64,
    tolerance_m_s: f64,
) -> Result<DisturbanceResult, SimulationError> {
    if !(speed_min_m_s.is_finite() && speed_min_m_s > 0.0 && speed_max_m_s > speed_min_m_s) {
        return Err(InvalidInput::new(
            "speed_min_m_s",
            speed_min_m_s,
            "need 0 < speed_min_m_s < speed_max_m_s",
        )
        .into());
    }
    if !(tolerance_m_s.is_finite() && tolerance_m_s > 0.0) {
        return Err(InvalidInput::new("tolerance_m_s", tolerance_m_s, "must be positive").into());
    }
    let options = BisectOptions {
        tolerance: tolerance_m_s,
        max_iterations: MAX_BISECTIONS,
    };
    let refused = |e: BracketError<SimulationError>| match e {
        BracketError::Predicate(e) => e,
        other => SimulationError::from(InvalidInput::new(
            "tolerance_m_s",
            tolerance_m_s,
            other.to_string(),
        )),
    };
    // Refused before the runs at the ends, which may take long.
    check(speed_min_m_s, speed_max_m_s, &options).map_err(refused)?;
    let mut runs = Vec::new();
    // Both ends at once.
    let ends = bifurcation(model, settings, &[speed_min_m_s, speed_max_m_s])?;
    runs.extend_from_slice(&ends);
    let (lo, hi) = (ends[0], ends[1]);
    if !lo.decays || hi.decays {
        return Ok(DisturbanceResult {
            critical_speed_m_s: None,
            decays_at_m_s: hi.decays.then_some(speed_max_m_s),
            persists_at_m_s: (!lo.decays).then_some(speed_min_m_s),
            runs,
        });
    }
    // Below the lower speed the motion decays, above the upper it persists.
    let bracket = bisect(speed_min_m_s, speed_max_m_s, &options, |m| {
        let r = amplitude_at(model, settings, m)?;
        runs.push(r);
        Ok(r.decays)
    })
    .map_err(refused)?;
    let (a, b) = (bracket.a, bracket.b);
    Ok(DisturbanceResult {
        critical_speed_m_s: Some(0.5 * (a + b)),
        decays_at_m_s: Some(a),
        persists_at_m_s: Some(b),
        runs,
    })
}

/// How a ramp run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum RampOutcome {
    /// The limit cycle died out on the way down.
    DiesOut,
    /// The wheelset still hunts at the ramp's end speed.
    HuntsToTheEnd,
    /// No swing ever reached the threshold: no hunting at the start speed.
    NeverHunts,
    /// The last swing at or above the threshold lies within the first tenth of the ramp's
    /// speed range ([`START_SHARE`]): the initial disturbance decayed as the ramp began, and no
    /// limit cycle was established to die out (start the ramp higher). No critical speed.
    DecaysAtTheStart,
}

/// The share of a ramp's speed range within which a cycle "dying out" is the initial
/// disturbance's own decay ([`RampOutcome::DecaysAtTheStart`]): a convention of raildyn's, not
/// of the ramp method's literature.
pub const START_SHARE: f64 = 0.1;

/// The ramp method's answer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RampResult {
    /// The speed of the last swing of |y| at or above the threshold, m/s (where the limit cycle
    /// dies out), for [`RampOutcome::DiesOut`].
    pub critical_speed_m_s: Option<f64>,
    /// How the run ended.
    pub outcome: RampOutcome,
    /// The threshold on |y|, m.
    pub threshold_m: f64,
    /// Each swing's peak: (speed m/s, |y| m), in time order.
    pub peaks: Vec<(f64, f64)>,
    /// The run.
    #[serde(skip)]
    pub history: SystemHistory,
}

/// The ramp method: one run with the speed falling linearly from `speed_from_m_s` to
/// `speed_to_m_s` over `settings.duration_s`, from `settings.disturbance_m`; the critical speed
/// is the speed of the last peak of |y| at or above `threshold_m`.
pub fn ramp(
    model: &Model,
    settings: &RunSettings,
    speed_from_m_s: f64,
    speed_to_m_s: f64,
    threshold_m: f64,
) -> Result<RampResult, SimulationError> {
    if !(threshold_m.is_finite() && threshold_m > 0.0) {
        return Err(InvalidInput::new("threshold_m", threshold_m, "must be positive").into());
    }
    let h = simulate_system(
        model,
        settings.model,
        &settings.run(speed_from_m_s, Some(speed_to_m_s)),
        &|_| {},
    )?;
    let y = lateral(&h);
    // The peaks of |y|: local maxima of the samples' |y|.
    let peaks: Vec<(f64, f64)> = (1..y.len().saturating_sub(1))
        .filter(|&i| {
            let (a, b, c) = (y[i - 1].abs(), y[i].abs(), y[i + 1].abs());
            b > a && b >= c
        })
        .map(|i| (h.speed_m_s[i], y[i].abs()))
        .collect();
    let last_above = peaks.iter().rposition(|p| p.1 >= threshold_m);
    let (outcome, critical) = match last_above {
        None => (RampOutcome::NeverHunts, None),
        Some(i) if i + 1 == peaks.len() => (RampOutcome::HuntsToTheEnd, None),
        Some(i)
            if (speed_from_m_s - peaks[i].0).abs()
                < START_SHARE * (speed_from_m_s - speed_to_m_s).abs() =>
        {
            (RampOutcome::DecaysAtTheStart, None)
        }
        Some(i) => (RampOutcome::DiesOut, Some(peaks[i].0)),
    };
    Ok(RampResult {
        critical_speed_m_s: critical,
        outcome,
        threshold_m,
        peaks,
        history: h,
    })
}
