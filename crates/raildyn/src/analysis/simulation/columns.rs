//! The names of a run's CSV columns: `<body>.<dof>_<unit>` from the vehicle's degrees of
//! freedom (each body's and wheelset's name and coordinate), then each wheelset's record's
//! fields.

use super::{SystemHistory, WheelsetRecord};

impl SystemHistory {
    /// Sample `k`'s wheel-force columns: each wheelset's record's fields in the order of
    /// [`WheelsetRecord::FIELDS`], the wheelsets from the front.
    pub fn wheel_force_values(&self, k: usize) -> impl Iterator<Item = f64> + '_ {
        self.wheel_forces[k].iter().flat_map(|w| w.values())
    }

    /// Every sample's [`SystemHistory::wheel_force_values`] (the JSON's rows).
    pub fn wheel_force_rows(&self) -> Vec<Vec<f64>> {
        (0..self.wheel_forces.len())
            .map(|k| self.wheel_force_values(k).collect())
            .collect()
    }

    /// The CSV columns: each state's `<body>.<dof>_<unit>` for the positions, then
    /// `<body>.<dof>_velocity_m_s` / `_rate_rad_s` (`wheelset1.lateral_m`, `bogie1.yaw_rad`,
    /// `car_body.roll_rate_rad_s`, …; wheelsets and bogies numbered from the front; on a track
    /// with a vertical level also `bogie1.bounce_m`, `car_body.pitch_rad`, …), then each
    /// wheelset's record, `wheelset1.` before each of [`WheelsetRecord`]'s fields
    /// ([`SystemHistory::wheel_forces`]).
    pub fn columns(&self) -> Vec<String> {
        let names: Vec<(&str, &'static str)> = self
            .coordinates
            .iter()
            .map(|(body, c)| (body.as_str(), c.as_str()))
            .collect();
        let mut out: Vec<String> = names
            .iter()
            .map(|(body, dof)| {
                let unit = if matches!(*dof, "lateral" | "bounce") {
                    "m"
                } else {
                    "rad"
                };
                format!("{body}.{dof}_{unit}")
            })
            .collect();
        out.extend(names.iter().map(|(body, dof)| {
            if matches!(*dof, "lateral" | "bounce") {
                format!("{body}.{dof}_velocity_m_s")
            } else {
                format!("{body}.{dof}_rate_rad_s")
            }
        }));
        for n in 1..=self.wheelsets.len() {
            out.extend(
                WheelsetRecord::FIELDS
                    .iter()
                    .map(|f| format!("wheelset{n}.{f}")),
            );
        }
        out
    }
}
