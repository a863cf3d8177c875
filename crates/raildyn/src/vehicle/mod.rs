//! The vehicle: the description (`topology`: bodies, wheelsets, force elements, DOFs),
//! the force elements (`suspension`), each wheelset's wheel–rail forces and equations of motion
//! (`wheelset`), the bogie and car body, their linear systems and the effects switches.

pub mod bogie;
pub mod effects;
pub mod linear;
pub mod suspension;
pub mod systems;
pub mod topology;
pub mod vertical;
pub mod wheelset;

pub use bogie::{BogieModel, BogieParameters};
pub use effects::Effects;
pub use systems::{StabilityModel, VehicleParameters};
pub use wheelset::elastic::{ElasticState, elastic_wheelset_forces};
pub use wheelset::{
    CoefficientSource, ContactCache, CreepModel, Motion, WheelForces, WheelResult,
    WheelsetCreepError, WheelsetError, WheelsetForces, WheelsetState, wheelset_forces,
};
