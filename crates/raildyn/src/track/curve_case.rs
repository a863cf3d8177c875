//! The track a vehicle runs on, as the analyses see it: a curve of constant radius with its cant
//! (steady curving), and standard gravity.

/// Standard gravity `g`, m/s² (CGPM 1901).
pub const GRAVITY_M_S2: f64 = 9.80665;

/// One curve at one speed: what the steady-curving equilibrium (paper §2.3) is solved for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurveCase {
    /// `Rc`, m; positive for a left-hand curve.
    pub radius_m: f64,
    /// `V`, m/s.
    pub speed_m_s: f64,
    /// Cant (superelevation of the outer rail), m.
    pub cant_m: f64,
}

impl CurveCase {
    /// The cant that makes `a_q = 0` at this speed, m: `s·V²/(g·|Rc|)` with `s` the distance
    /// between the rail centres.
    pub fn balanced_cant_m(&self, rail_centre_distance_m: f64) -> f64 {
        rail_centre_distance_m * self.speed_m_s * self.speed_m_s
            / (GRAVITY_M_S2 * self.radius_m.abs())
    }

    /// Uncompensated lateral acceleration `a_q = V²/|Rc| − g·h/s`, outward, m/s².
    pub fn uncompensated_acceleration_m_s2(&self, rail_centre_distance_m: f64) -> f64 {
        self.speed_m_s * self.speed_m_s / self.radius_m.abs()
            - GRAVITY_M_S2 * self.cant_m / rail_centre_distance_m
    }
}
