//! What a wheelset's equations keep between calls: the rigid contact's ellipses and coefficients,
//! the elastic contact's last balance, and how closely it is solved.

use crate::vehicle::wheelset::ContactCache;

/// What a wheelset's equations keep between calls (start each run with the default): each
/// wheel's ellipse and coefficients, and in elastic contact the last balance, its warm start
/// (the balance is solved to round-off from wherever it starts), and how closely it is solved.
#[derive(Debug, Clone, Default)]
pub struct WheelsetCache {
    /// Left and right wheels' contact caches (the rigid contact's).
    pub wheels: [Option<ContactCache>; 2],
    pub(in crate::vehicle) elastic: Option<crate::vehicle::wheelset::dynamics_elastic::ElasticWarm>,
    pub(in crate::vehicle) precision: crate::vehicle::wheelset::dynamics_elastic::Precision,
}

impl WheelsetCache {
    /// The cache of a sampler of outputs, whose elastic balance is solved to the outputs'
    /// precision (`dynamics_elastic::Precision::Output`: 0.1 nm in height, 1e-10 in the spin)
    /// instead of the integrator's (round-off, so that the right-hand side is smooth for the
    /// step-size control). The rigid contact's equations are the same with either.
    pub fn for_output() -> Self {
        Self {
            precision: crate::vehicle::wheelset::dynamics_elastic::Precision::Output,
            ..Self::default()
        }
    }

    /// Takes the warm starts of `other` (another cache of the same wheelset, as the integrator's
    /// is to a sampler's), keeping the precision.
    pub fn warm_from(&mut self, other: &WheelsetCache) {
        *self = Self {
            precision: self.precision,
            ..other.clone()
        };
    }

    /// The cache of steady curving's equilibrium: the rigid contact's normal loads and spin
    /// balanced to round-off (the equations of motion take two passes).
    pub fn steady() -> Self {
        Self {
            precision: crate::vehicle::wheelset::dynamics_elastic::Precision::Steady,
            ..Self::default()
        }
    }

    /// Forgets the warm starts (a cold start next), keeping the precision.
    pub fn reset(&mut self) {
        *self = Self {
            precision: self.precision,
            ..Self::default()
        };
    }
}
