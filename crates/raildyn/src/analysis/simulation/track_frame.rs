//! The track-following frame of a run through a designed layout (docs/model.md §13.3).
//!
//! Every body's lateral displacement and yaw are taken relative to the track at its own station
//! `s_i` (the distance run less its distance behind the leading axle). The suspensions' linear
//! springs and dampers then act on `q − q_ref`, where `q_ref` is where each body would sit, in
//! these coordinates, on a straight reference line: the tangent at the car body's centre for the
//! 17-DOF vehicle and at the wheelset for the restrained wheelset's frame; for the bogie, whose
//! body moves along the track, the chord through the track at the two bogie centres (the body of
//! steady curving, eq. 12). In a circular curve this gives each spring the curve's geometric
//! deflection (a primary seat at `x²/(2Rc)` and `x/Rc`, as steady curving has it), and in a
//! transition the deflection's change along the track.
//!
//! The frame turns and the track tilts: each body carries the lateral load
//! `−m_i·(V²·κ(s_i) − g·h(s_i)/s)` (centrifugal and the cant's gravity, `s` the distance between
//! the rail centres; the bogie's frame also its share of the body's, as in steady curving) and
//! the yaw load `−I_z,i·(V²·κ'(s_i) + V̇·κ(s_i))` of the frame's angular acceleration. A cross
//! level irregularity c(s) adds to h at each body's station (on straight track too: a straight
//! layout then carries the frame).

use crate::track::GRAVITY_M_S2;
use crate::track::irregularity::LateralAlignment;
use crate::track::layout::TrackLayout;
use crate::vehicle::topology::BodyOnTrack;

/// The track a run goes along: its designed layout (straight when `None`) and its lateral
/// alignment irregularity (none when `None`), both along the distance of the leading axle from
/// its position at the start.
#[derive(Debug, Clone, Copy, Default)]
pub struct TrackInput<'a> {
    /// Tangents, transitions and curves with their cant.
    pub layout: Option<&'a TrackLayout>,
    /// The lateral alignment irregularity.
    pub alignment: Option<&'a LateralAlignment>,
}

/// The straight line the suspensions' deflections are measured from.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Reference {
    /// The tangent to the track at the station this far behind the leading axle, m.
    Tangent { behind_m: f64 },
    /// The chord through the track at the two stations this far behind the leading axle, m.
    Chord {
        front_behind_m: f64,
        rear_behind_m: f64,
    },
}

/// A model's bodies in a layout.
#[derive(Debug, Clone)]
pub(crate) struct TrackFrame<'a> {
    pub layout: &'a TrackLayout,
    /// The cross level irregularity, which adds to each body's cant at its station.
    pub cross_level: Option<&'a LateralAlignment>,
    pub bodies: Vec<BodyOnTrack>,
    pub reference: Reference,
    /// `s`, m.
    pub rail_centre_distance_m: f64,
}

impl TrackFrame<'_> {
    /// At the leading axle's distance `distance` (m), speed `v` (m/s) and acceleration `dv`
    /// (m/s²): each body's `q_ref` and `q̇_ref` written into `reference` (the positions, then
    /// the velocities, as a state) and the curvature
    /// at its station into `curvature`, all at its lateral DOF (the other entries left as they
    /// are), and its curve loads added to `force`.
    pub fn apply(
        &self,
        distance: f64,
        v: f64,
        dv: f64,
        reference: &mut [f64],
        curvature: &mut [f64],
        force: &mut [f64],
    ) {
        let (q_ref, qd_ref) = reference.split_at_mut(reference.len() / 2);
        let l = self.layout;
        let s0 = match self.reference {
            Reference::Tangent { behind_m } => distance - behind_m,
            Reference::Chord { front_behind_m, .. } => distance - front_behind_m,
        };
        let at0 = l.at(s0);
        // The track at s in the frame tangent at s0, and its rate as both stations move at V.
        let local = |s: f64| {
            let st = l.at(s);
            let u = s - s0;
            let y = st.offset_m - at0.offset_m - u * at0.heading_rad;
            let yd = v * (st.heading_rad - at0.heading_rad - u * at0.curvature_per_m);
            (st, y, yd)
        };
        let (beta, beta_rate) = match self.reference {
            Reference::Tangent { .. } => (0.0, 0.0),
            Reference::Chord {
                front_behind_m,
                rear_behind_m,
            } => {
                let span = rear_behind_m - front_behind_m;
                let (_, y2, yd2) = local(distance - rear_behind_m);
                (-y2 / span, -yd2 / span)
            }
        };
        let lateral_gravity = GRAVITY_M_S2 / self.rail_centre_distance_m;
        for b in &self.bodies {
            let s = distance - b.behind_m;
            let (st, y, yd) = local(s);
            let u = s - s0;
            curvature[b.lateral] = st.curvature_per_m;
            q_ref[b.lateral] = beta * u - y;
            qd_ref[b.lateral] = beta_rate * u - yd;
            q_ref[b.yaw] = beta - (st.heading_rad - at0.heading_rad);
            qd_ref[b.yaw] = beta_rate - v * (st.curvature_per_m - at0.curvature_per_m);
            let cant = st.cant_m + self.cross_level.map_or(0.0, |c| c.cross_level_at(s));
            force[b.lateral] -=
                b.load_mass_kg * (v * v * st.curvature_per_m - lateral_gravity * cant);
            force[b.yaw] -=
                b.yaw_inertia_kg_m2 * (v * v * st.curvature_slope_per_m2 + dv * st.curvature_per_m);
        }
    }

    /// The curvature at the station `behind_m` behind the leading axle at `distance`, 1/m.
    pub fn curvature(&self, distance: f64, behind_m: f64) -> f64 {
        self.layout.at(distance - behind_m).curvature_per_m
    }
}
