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
    /// The linear models' pre-stress of the static spin forces (`±f23·sin δ'0/r0` per wheel on
    /// the lever `e0·cos δ'0 − r0·sin δ'0` as the wheelset yaws: `K_αα += 2·f23·(e0·cos δ'0 −
    /// r0·sin δ'0)·sin δ'0/r0`), which the nonlinear equations of the time domain carry by
    /// themselves; off by default, as in the paper's model (docs/model.md §6.1.1).
    #[serde(default)]
    pub spin_prestress: bool,
}

impl Default for Effects {
    fn default() -> Self {
        Self {
            gravitational_stiffness: true,
            spin_creep: true,
            gyroscopic: true,
            spin_prestress: false,
        }
    }
}
