//! How a wheelset moves: the speed and the track's curvature, and its own velocities.

/// Speed and curvature, and the wheelset's own velocities in the track frame (zero in steady
/// motion; the time-domain equations set them).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motion {
    /// `V`, m/s.
    pub speed_m_s: f64,
    /// `1/Rc`, 1/m (0 on straight track; positive for a left-hand curve).
    pub curvature_per_m: f64,
    /// The centre's lateral and vertical velocities `(ẏ, ż)`, m/s.
    pub centre_velocity_m_s: [f64; 2],
    /// The body's roll and yaw rates `(ψ̇, α̇)`, rad/s.
    pub body_rates_rad_s: [f64; 2],
}

impl Motion {
    /// Steady motion at `V` on a track of curvature `1/Rc`: no velocity of the wheelset's own.
    pub fn steady(speed_m_s: f64, curvature_per_m: f64) -> Self {
        Self {
            speed_m_s,
            curvature_per_m,
            centre_velocity_m_s: [0.0; 2],
            body_rates_rad_s: [0.0; 2],
        }
    }
}
