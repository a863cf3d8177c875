//! The designed track along the distance `s`: tangents, clothoid transitions and circular curves
//! with their cant, as the time domain runs through them.
//!
//! A layout is a chain of sections; within each the curvature `κ` (1/m, positive to the left)
//! and the cant `h` (m, signed: positive raises the right rail, so that a left-hand curve's cant
//! is positive) change linearly from the previous section's end to this one's: a tangent keeps
//! `κ = 0`, a clothoid ramps `κ` (and, as usual, the cant) linearly, a circular curve keeps both.
//! Before `s = 0` the track is straight and without cant; after the last section it keeps the
//! last section's curvature and cant.
//!
//! Besides `κ(s)` and `h(s)` a section gives, in closed form, the heading `θ(s) = ∫κ ds` (rad)
//! and its integral `Φ(s) = ∫θ ds` (m): with small angles over a vehicle's length, the track's
//! lateral position at `s` in the frame tangent to the track at `s0` is
//! `Φ(s) − Φ(s0) − (s − s0)·θ(s0)` (docs/model.md §13.3). `θ` may grow large over a long curve;
//! only differences over a vehicle length enter the equations.

use crate::invalid::InvalidInput;

/// One section: its length and the curvature and cant at its end, reached linearly from the
/// previous section's end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// Length along the track, m (> 0).
    pub length_m: f64,
    /// `κ` at the section's end, 1/m (positive to the left).
    pub curvature_end_per_m: f64,
    /// Cant at the section's end, m (positive raises the right rail).
    pub cant_end_m: f64,
}

/// The track's geometry at one station.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Station {
    /// `κ`, 1/m.
    pub curvature_per_m: f64,
    /// `dκ/ds`, 1/m².
    pub curvature_slope_per_m2: f64,
    /// `θ = ∫κ ds`, rad.
    pub heading_rad: f64,
    /// `Φ = ∫θ ds`, m.
    pub offset_m: f64,
    /// Cant, m (positive raises the right rail).
    pub cant_m: f64,
}

/// A designed track: sections from `s = 0`.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackLayout {
    sections: Vec<Section>,
    /// At each section's start: station `s`, and the geometry there.
    starts: Vec<(f64, Station)>,
}

impl TrackLayout {
    /// The layout of `sections`, from a straight track without cant at `s = 0`.
    pub fn new(sections: Vec<Section>) -> Result<Self, InvalidInput> {
        for s in &sections {
            if !(s.length_m.is_finite() && s.length_m > 0.0) {
                return Err(InvalidInput::new(
                    "section length_m",
                    s.length_m,
                    "must be positive",
                ));
            }
            if !(s.curvature_end_per_m.is_finite() && s.curvature_end_per_m.abs() <= 0.02) {
                return Err(InvalidInput::new(
                    "section curvature",
                    s.curvature_end_per_m,
                    "must lie within ±0.02 1/m (radius 50 m or more)",
                ));
            }
            if !(s.cant_end_m.is_finite() && s.cant_end_m.abs() < 0.3) {
                return Err(InvalidInput::new(
                    "section cant_m",
                    s.cant_end_m,
                    "must lie within ±0.3 m",
                ));
            }
        }
        let mut starts = Vec::with_capacity(sections.len());
        let (mut s0, mut at) = (0.0, Station::default());
        for sec in &sections {
            let slope = (sec.curvature_end_per_m - at.curvature_per_m) / sec.length_m;
            let here = Station {
                curvature_slope_per_m2: slope,
                ..at
            };
            starts.push((s0, here));
            at = Self::advance(&here, sec, sec.length_m);
            s0 += sec.length_m;
        }
        Ok(Self { sections, starts })
    }

    /// The usual curve entry: `tangent_m` of straight track, a clothoid of `transition_m` (> 0:
    /// an abrupt change of curvature is an impulse of the track frame's yaw rate that an adaptive
    /// integrator could step over) over which the curvature reaches `1/radius_m` and the cant `cant_m` (on the
    /// outer rail, ≥ 0) rises linearly, then the circular curve; `radius_m` positive for a
    /// left-hand curve.
    pub fn curve_entry(
        tangent_m: f64,
        transition_m: f64,
        radius_m: f64,
        cant_m: f64,
    ) -> Result<Self, InvalidInput> {
        if !(radius_m.is_finite() && radius_m.abs() >= 50.0) {
            return Err(InvalidInput::new(
                "radius_m",
                radius_m,
                "must be at least 50 m in magnitude",
            ));
        }
        if !(transition_m.is_finite() && transition_m >= 1.0) {
            return Err(InvalidInput::new(
                "transition_m",
                transition_m,
                "must be at least 1 m",
            ));
        }
        if !(tangent_m.is_finite() && tangent_m > 0.0) {
            return Err(InvalidInput::new(
                "tangent_m",
                tangent_m,
                "must be positive",
            ));
        }
        if !(cant_m.is_finite() && cant_m >= 0.0) {
            return Err(InvalidInput::new(
                "cant_m",
                cant_m,
                "must be zero or positive",
            ));
        }
        let k = 1.0 / radius_m;
        let h = cant_m * radius_m.signum();
        Self::new(vec![
            Section {
                length_m: tangent_m,
                curvature_end_per_m: 0.0,
                cant_end_m: 0.0,
            },
            Section {
                length_m: transition_m,
                curvature_end_per_m: k,
                cant_end_m: h,
            },
        ])
    }

    /// The sections.
    pub fn sections(&self) -> &[Section] {
        &self.sections
    }

    /// The geometry `u` m into a section that starts with `at`.
    fn advance(at: &Station, sec: &Section, u: f64) -> Station {
        let (k, dk) = (at.curvature_per_m, at.curvature_slope_per_m2);
        let cant_slope = (sec.cant_end_m - at.cant_m) / sec.length_m;
        Station {
            curvature_per_m: k + dk * u,
            curvature_slope_per_m2: dk,
            heading_rad: at.heading_rad + u * (k + 0.5 * dk * u),
            offset_m: at.offset_m + u * (at.heading_rad + u * (0.5 * k + dk * u / 6.0)),
            cant_m: at.cant_m + cant_slope * u,
        }
    }

    /// The geometry at station `s`, m.
    pub fn at(&self, s: f64) -> Station {
        let i = self.starts.partition_point(|(s0, _)| *s0 <= s);
        if i == 0 {
            return Station::default();
        }
        let (s0, start) = &self.starts[i - 1];
        let sec = &self.sections[i - 1];
        let u = s - s0;
        if u <= sec.length_m || i < self.sections.len() {
            return Self::advance(start, sec, u);
        }
        // Beyond the last section: its end's curvature and cant held.
        let end = Self::advance(start, sec, sec.length_m);
        let held = Station {
            curvature_slope_per_m2: 0.0,
            ..end
        };
        let tail = Section {
            length_m: 1.0,
            curvature_end_per_m: end.curvature_per_m,
            cant_end_m: end.cant_m,
        };
        Self::advance(&held, &tail, u - sec.length_m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_clothoid_has_its_closed_forms() {
        // Clothoid from a tangent: κ = k·u/L, θ = k·u²/(2L), Φ = k·u³/(6L) (integrals of κ).
        let (l0, lt, r) = (20.0, 60.0, 300.0);
        let t = TrackLayout::curve_entry(l0, lt, r, 0.15).unwrap();
        let k = 1.0 / r;
        let u = 45.0;
        let st = t.at(l0 + u);
        assert!((st.curvature_per_m - k * u / lt).abs() < 1e-15);
        assert!((st.heading_rad - k * u * u / (2.0 * lt)).abs() < 1e-14);
        assert!((st.offset_m - k * u.powi(3) / (6.0 * lt)).abs() < 1e-12);
        assert!((st.cant_m - 0.15 * u / lt).abs() < 1e-15);
        // In the arc, 100 m past the transition: θ = k·L/2 + k·v, Φ continues as a parabola.
        let v = 100.0;
        let st = t.at(l0 + lt + v);
        let (th0, ph0) = (k * lt / 2.0, k * lt * lt / 6.0);
        assert!((st.heading_rad - (th0 + k * v)).abs() < 1e-13);
        assert!((st.offset_m - (ph0 + th0 * v + 0.5 * k * v * v)).abs() < 1e-11);
        assert_eq!(st.curvature_slope_per_m2, 0.0);
        assert_eq!(t.at(-5.0), Station::default());
        assert_eq!(t.at(10.0).curvature_per_m, 0.0);
    }

    #[test]
    fn a_right_hand_curve_has_negative_curvature_and_cant() {
        let t = TrackLayout::curve_entry(10.0, 1.0, -500.0, 0.1).unwrap();
        let st = t.at(100.0);
        assert!((st.curvature_per_m + 1.0 / 500.0).abs() < 1e-15);
        assert!((st.cant_m + 0.1).abs() < 1e-15);
    }

    #[test]
    fn bad_layouts_are_refused() {
        assert!(TrackLayout::curve_entry(10.0, 30.0, 20.0, 0.0).is_err());
        assert!(TrackLayout::curve_entry(10.0, 0.0, 300.0, 0.0).is_err());
        assert!(TrackLayout::curve_entry(0.0, 30.0, 300.0, 0.0).is_err());
        assert!(TrackLayout::curve_entry(10.0, 30.0, 300.0, f64::NAN).is_err());
        assert!(
            TrackLayout::new(vec![Section {
                length_m: f64::INFINITY,
                curvature_end_per_m: 0.0,
                cant_end_m: 0.0
            }])
            .is_err()
        );
    }
}
