//! The contact mechanics a config describes: the creep-force law, where the coefficients come
//! from, and the Hertz ellipse and Kalker coefficients of one contact.

use crate::config::{CoefficientsFrom, Config, CreepLawName};
use crate::creep::kalker::shear_modulus;
use crate::creep::{
    CreepCoefficients, CreepError, CreepLaw, Fastsim, HertzContact, KalkerCoefficients,
    LinearKalker, Polach, ShenHedrickElkins, hertz, kalker_coefficients,
};
use crate::vehicle::{CoefficientSource, CreepModel};

/// The creep-force law in use ([`Config::creep_law`]).
pub fn creep_law(config: &Config) -> Result<Box<dyn CreepLaw>, CreepError> {
    Ok(match config.creep_law() {
        CreepLawName::Linear => Box::new(LinearKalker),
        CreepLawName::ShenHedrickElkins => Box::new(ShenHedrickElkins),
        CreepLawName::Polach => Box::new(polach(config)?),
        CreepLawName::Fastsim => Box::new(fastsim(config)?),
    })
}

/// Polach's law with the config's parameters.
pub fn polach(config: &Config) -> Result<Polach, CreepError> {
    let c = &config.creep;
    Polach::new(
        c.polach_ka,
        c.polach_ks,
        c.polach_friction_ratio,
        c.polach_friction_decay_s_m,
    )
}

/// FASTSIM with the config's grid.
pub fn fastsim(config: &Config) -> Result<Fastsim, CreepError> {
    let c = &config.creep;
    Fastsim::new(
        c.fastsim_cells_x,
        c.fastsim_cells_y,
        c.fastsim_bound,
        c.fastsim_grid_layout,
    )
    .map(|f| f.with_flexibility(c.fastsim_flexibility))
}

/// The contact mechanics of one contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactMechanics {
    /// The Hertz ellipse.
    pub ellipse: HertzContact,
    /// Kalker's coefficients (`None` when the f's are given).
    pub kalker: Option<KalkerCoefficients>,
    /// The f-coefficients used.
    pub coefficients: CreepCoefficients,
}

/// Hertz ellipse, Kalker's coefficients (with `coefficients = "hertz"`) and the f-coefficients
/// of one contact with curvature half-sums `A`, `B` (1/m) and normal load `N`.
pub fn contact_mechanics(
    config: &Config,
    a_per_m: f64,
    b_per_m: f64,
    normal_load_n: f64,
) -> Result<ContactMechanics, CreepError> {
    let c = &config.creep;
    let ellipse = hertz(
        a_per_m,
        b_per_m,
        normal_load_n,
        c.youngs_modulus_pa,
        c.poisson_ratio,
    )?;
    Ok(match c.coefficients {
        CoefficientsFrom::Hertz => {
            let k = kalker_coefficients(ellipse.a_m / ellipse.b_m, c.poisson_ratio)?;
            let g = shear_modulus(c.youngs_modulus_pa, c.poisson_ratio);
            ContactMechanics {
                ellipse,
                kalker: Some(k),
                coefficients: CreepCoefficients::from_kalker(ellipse.a_m, ellipse.b_m, g, &k)?,
            }
        }
        CoefficientsFrom::Given => ContactMechanics {
            ellipse,
            kalker: None,
            coefficients: c.given_coefficients(),
        },
    })
}

/// The creep model (law, coefficient source, friction) the vehicle analyses use.
pub fn creep_model(config: &Config) -> Result<CreepModel, CreepError> {
    let c = &config.creep;
    let source = match c.coefficients {
        CoefficientsFrom::Hertz => CoefficientSource::Hertz {
            youngs_modulus_pa: c.youngs_modulus_pa,
            poisson_ratio: c.poisson_ratio,
        },
        CoefficientsFrom::Given => CoefficientSource::Given {
            coefficients: c.given_coefficients(),
            youngs_modulus_pa: c.youngs_modulus_pa,
            poisson_ratio: c.poisson_ratio,
        },
    };
    Ok(CreepModel {
        law: creep_law(config)?,
        source,
        friction: c.friction_coefficient,
    })
}
