//! The tests' elastic contact: steel's strip stiffness and S1002 on 60E1 at 1:40.

use super::*;
use crate::profile::track::{centred_offset, s1002_profile, uic60_profile};

/// Steel (E = 2.1e11 Pa, ν = 0.28): Hertz's K(1, r) from the approach under 1 N.
pub fn steel() -> StripStiffness {
    StripStiffness::new(|r| {
        crate::creep::hertz(1.0, r, 1.0, 2.1e11, 0.28)
            .map(|h| h.approach_m.powf(-1.5))
            .map_err(|e| e.to_string())
    })
    .unwrap()
}

pub fn s1002_on_60e1_1_40() -> ElasticProfileContact {
    let rail = uic60_profile((1.0f64 / 40.0).atan()).unwrap();
    let off = centred_offset(&rail, 1.435, 1.360).unwrap();
    let ws = ProfileWheelset::new(s1002_profile().unwrap(), rail, 0.45, 1.360, off);
    ElasticProfileContact::new(ws, steel(), 1.0).unwrap()
}

/// Wheel `sigma`'s patches at `pose` from the table where it has them (the time domain's
/// evaluation of one wheel).
pub fn wheel(
    e: &ElasticProfileContact,
    sigma: f64,
    pose: &WheelsetPose,
    scratch: &mut ElasticScratch,
) -> Result<WheelPatches, ContactError> {
    let mut out = [WheelPatches::NONE; 2];
    let how = Evaluation::one(sigma, Route::Table);
    e.evaluate(pose, &how, scratch, &mut out)?;
    Ok(out[usize::from(sigma < 0.0)])
}
