//! Switches for individual physical effects, one set for every model (curving, the linear
//! models and, later, the time domain); the config's `[effects]` section is this type.

use serde::{Deserialize, Serialize};

/// Which physical effects enter the wheel–rail forces and the equations of motion (all on by
/// default).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Effects {
    /// Lateral and yaw components of the normal forces (gravitational stiffness); off: the
    /// normal forces are taken vertical (and the `1/cos²δ` factors of the linear model drop).
    pub gravitational_stiffness: bool,
    /// Spin creepage and the f23, f33 terms; off: φ = 0.
    pub spin_creep: bool,
    /// Gyroscopic coupling from the spin inertia `Iy` and `V/r0` (linear models).
    pub gyroscopic: bool,
}

impl Default for Effects {
    fn default() -> Self {
        Self {
            gravitational_stiffness: true,
            spin_creep: true,
            gyroscopic: true,
        }
    }
}
