//! What a run did, in a few numbers: the largest displacement, the RMS of the second half, and
//! from the peaks of the second half the envelope's rate, the frequency and whether the motion
//! decays, grows or holds.

use super::WheelsetRecord;
use serde::Serialize;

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
    /// limit cycle or a neutral motion), or `aperiodic` (no oscillation to judge). A motion that
    /// falls below [`RESOLUTION_M`] over the second half `decays`, without a rate or frequency;
    /// one that never reaches it is `aperiodic`.
    pub motion: &'static str,
}

/// The smallest lateral motion whose envelope a summary reads, m: 100 × the integrator's
/// default absolute tolerance of 1e-9 (`numerics::ode::OdeOptions`). Below it a sample's
/// digits are the integrator's error, not the motion's: the 17-DOF vehicle from 1 mm at 50 m/s
/// keeps 1e-10 m in its second half, whose envelope read −0.342 1/s at 0.487 Hz at one
/// tolerance and −0.646 1/s at 0.867 Hz at another (raildyn's own runs).
pub const RESOLUTION_M: f64 = 1e-7;

/// The summary of a lateral displacement `y` sampled at `t`.
pub(crate) fn summarise(t: &[f64], y: &[f64]) -> WheelsetSummary {
    let max_abs_lateral_m = y.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let half = t.last().map_or(0.0, |v| 0.5 * v);
    let late: Vec<(f64, f64)> = t
        .iter()
        .zip(y)
        .filter(|p| *p.0 >= half)
        .map(|(a, b)| (*a, *b))
        .collect();
    let rms = if late.is_empty() {
        0.0
    } else {
        (late.iter().map(|p| p.1 * p.1).sum::<f64>() / late.len() as f64).sqrt()
    };
    // Cycles between the up-crossings of zero; each cycle's largest y is its peak (a motion
    // that hits a flange has several local maxima per cycle).
    let mut crossings = Vec::new();
    for w in late.windows(2) {
        if w[0].1 < 0.0 && w[1].1 >= 0.0 {
            let f = w[0].1 / (w[0].1 - w[1].1);
            crossings.push(w[0].0 + f * (w[1].0 - w[0].0));
        }
    }
    let peaks: Vec<(f64, f64)> = crossings
        .windows(2)
        .map(|c| {
            late.iter()
                .filter(|p| p.0 >= c[0] && p.0 < c[1])
                .copied()
                .fold(
                    (c[0], f64::NEG_INFINITY),
                    |a, b| if b.1 > a.1 { b } else { a },
                )
        })
        .filter(|p| p.1 > 0.0)
        .collect();
    let late_max = late.iter().fold(0.0f64, |m, p| m.max(p.1.abs()));
    if late_max < RESOLUTION_M {
        // A motion that never reached the resolution (a run started centred whose track only
        // moves it vertically) has nothing to judge.
        return WheelsetSummary {
            max_abs_lateral_m,
            rms_lateral_second_half_m: rms,
            envelope_rate_per_s: None,
            frequency_hz: None,
            motion: if max_abs_lateral_m >= RESOLUTION_M {
                "decays"
            } else {
                "aperiodic"
            },
        };
    }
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
    // Over the second half the peaks change by more than 5 %: it decays or grows; else it holds
    // its amplitude (a limit cycle, or a neutral motion).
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

/// A wheelset's forces over a run: the EN 14363 quantities' extremes and when it flanged.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WheelsetForceSummary {
    /// Largest Y/Q of either wheel (Y toward the field side).
    pub max_y_over_q: f64,
    /// Largest |ΣY| of the axle, N.
    pub max_abs_sum_y_n: f64,
    /// Largest unloading −ΔQ/Q of either wheel (ΔQ over the static W/2).
    pub max_unloading: f64,
    /// The first sample time at which a wheel had a contact point at a contact angle of
    /// [`FLANGE_CONTACT_ANGLE_RAD`] or more, s; `None` if it never did.
    pub flange_contact_from_s: Option<f64>,
    /// The share of the samples with such a contact on either wheel.
    pub flange_contact_share: f64,
}

/// The contact angle from which a contact point counts as the flange's, rad (0.5 rad, 28.6°), a
/// definition: on S1002/60E1 at 1:40 (the rigid table, `raildyn contact`) the tread reaches
/// 0.11 rad at 4.5 mm, the flange root 0.30–0.42 rad at 5–6 mm, the flank 0.81–1.20 rad from
/// 6.5 mm; the analytic flange is at `contact.flange_angle_rad` (70° by default).
pub const FLANGE_CONTACT_ANGLE_RAD: f64 = 0.5;

/// Per wheelset, from the `wheel_forces` of each sample at `t`.
pub(crate) fn force_summaries(
    t: &[f64],
    wheel_forces: &[Vec<WheelsetRecord>],
    wheelsets: usize,
) -> Vec<WheelsetForceSummary> {
    (0..wheelsets)
        .map(|n| {
            let at = |row: &Vec<WheelsetRecord>| row.get(n).copied().unwrap_or(WheelsetRecord::NAN);
            let finite_max = |f: &dyn Fn(&Vec<WheelsetRecord>) -> f64| {
                wheel_forces
                    .iter()
                    .map(f)
                    .filter(|v| v.is_finite())
                    .fold(f64::NEG_INFINITY, f64::max)
            };
            let flanged = |row: &Vec<WheelsetRecord>| {
                let w = at(row);
                w.left_contact_angle_rad >= FLANGE_CONTACT_ANGLE_RAD
                    || w.right_contact_angle_rad >= FLANGE_CONTACT_ANGLE_RAD
            };
            let first = t
                .iter()
                .zip(wheel_forces)
                .find(|(_, row)| flanged(row))
                .map(|(t, _)| *t);
            let count = wheel_forces.iter().filter(|row| flanged(row)).count();
            WheelsetForceSummary {
                max_y_over_q: finite_max(&|r| {
                    let w = at(r);
                    w.left_y_over_q.max(w.right_y_over_q)
                }),
                max_abs_sum_y_n: finite_max(&|r| at(r).sum_y_n.abs()),
                max_unloading: finite_max(&|r| {
                    let w = at(r);
                    (-w.left_delta_q_over_q).max(-w.right_delta_q_over_q)
                }),
                flange_contact_from_s: first,
                flange_contact_share: if wheel_forces.is_empty() {
                    0.0
                } else {
                    count as f64 / wheel_forces.len() as f64
                },
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `y = A·e^{σt}·sin 2πft` (closed form): its rate and frequency from the second half's
    /// peaks; once the second half lies below [`RESOLUTION_M`], none.
    #[test]
    fn reads_the_envelope_above_the_resolution_only() {
        let (sigma, f) = (-0.3, 0.5);
        let run = |a: f64, duration: f64| {
            let t: Vec<f64> = (0..=(duration * 200.0) as usize)
                .map(|k| k as f64 * 0.005)
                .collect();
            let y: Vec<f64> = t
                .iter()
                .map(|&t| a * (sigma * t).exp() * (std::f64::consts::TAU * f * t).sin())
                .collect();
            summarise(&t, &y)
        };
        let s = run(1e-3, 20.0);
        assert_eq!(s.motion, "decays");
        assert!((s.envelope_rate_per_s.unwrap() - sigma).abs() < 0.01 * sigma.abs());
        assert!((s.frequency_hz.unwrap() - f).abs() < 0.01 * f);
        // From 1 mm over 80 s: the second half starts at 1e-3·e^{−12} = 6.1e-9 m.
        let s = run(1e-3, 80.0);
        assert_eq!(s.motion, "decays");
        assert_eq!((s.envelope_rate_per_s, s.frequency_hz), (None, None));
    }
}
