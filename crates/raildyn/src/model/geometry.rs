//! The contact geometry a config describes: the two-arc pair (linearised or exact), the cone, or
//! real profiles (loaded, checked, smoothed, placed on the track and tabulated); its central
//! constants; and a cache that builds each distinct geometry once across many configs.

use super::ModelError;
use crate::config::{Config, ContactModel};
use crate::contact::elastic::{ElasticProfileContact, StripStiffness};
use crate::contact::rigid_profile::wheelset::{ContactTable, ProfileWheelset, WheelOnRail};
use crate::contact::{
    Conical, ContactError, ContactGeometry, TreadShape, TwoArc, TwoArcConstants, TwoArcExact,
    TwoArcLinear,
};
use crate::profile;
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

/// The two-arc pair the config's parameters describe (whatever `contact.model` says).
pub fn two_arc(config: &Config) -> Result<TwoArc, ContactError> {
    let w = &config.wheelset;
    let c = &config.contact;
    TwoArc::from_tread(
        w.rolling_radius_m,
        w.contact_half_distance_m,
        c.rail_transverse_radius_m,
        config.effective_contact_angle_rad(),
        c.tread(),
    )
}

/// The contact geometry of `contact.model`.
pub fn contact_geometry(config: &Config) -> Result<Arc<dyn ContactGeometry>, ContactError> {
    Ok(match config.contact.model {
        ContactModel::Conical => Arc::new(Conical::new(
            config.wheelset.rolling_radius_m,
            config.wheelset.contact_half_distance_m,
            config.contact.equivalent_conicity.unwrap_or(f64::NAN),
        )?),
        ContactModel::TwoArcLinear => Arc::new(TwoArcLinear::new(two_arc(config)?)),
        ContactModel::TwoArcExact => Arc::new(TwoArcExact::new(two_arc(config)?)),
        ContactModel::Profiles => Arc::new(profile_table(config)?),
    })
}

/// One side's profile named by `spec` under `key`: built in or read from a file (the one place
/// where the library reads a file: a profile the config names by its path), checked for its
/// orientation and smoothed when asked.
fn side_profile(
    key: &'static str,
    spec: &str,
    beta: f64,
    smoothing: (Option<f64>, &'static str),
    wheel: bool,
) -> Result<profile::Profile, ContactError> {
    let bad = |message| ContactError::Profile { key, message };
    let p = profile::source::load(spec, beta).map_err(bad)?;
    let check = if wheel {
        profile::source::check_wheel(&p)
    } else {
        profile::source::check_rail(&p)
    };
    check.map_err(|e| bad(format!("{spec}: {e}")))?;
    match smoothing.0 {
        Some(rms) => p.smoothed(rms).map_err(|e| ContactError::Profile {
            key: smoothing.1,
            message: e.to_string(),
        }),
        None => Ok(p),
    }
}

/// The profile wheelset of `contact.model = "profiles"`: each side's wheel on its rail, placed at
/// the track gauge and the back-to-back distance.
pub fn profile_wheelset(config: &Config) -> Result<ProfileWheelset, ContactError> {
    let c = &config.contact;
    let beta = config.track.rail_inclination_rad.rad();
    let beta_right = config
        .track
        .rail_inclination_right_rad
        .map_or(beta, |b| b.rad());
    let side = |(wheel_key, wheel): (&'static str, &str),
                (rail_key, rail): (&'static str, &str),
                beta: f64,
                r0: f64|
     -> Result<WheelOnRail, ContactError> {
        let wheel = side_profile(
            wheel_key,
            wheel,
            beta,
            (
                c.wheel_profile_smoothing_m,
                "contact.wheel_profile_smoothing_m",
            ),
            true,
        )?;
        let rail = side_profile(
            rail_key,
            rail,
            beta,
            (
                c.rail_profile_smoothing_m,
                "contact.rail_profile_smoothing_m",
            ),
            false,
        )?;
        let offset = profile::track::centred_offset(&rail, config.track.gauge_m, c.back_to_back_m)
            .ok_or(ContactError::Profile {
                key: rail_key,
                message: "the rail head does not reach 14 mm below its top on the gauge side, \
                          so the gauge point is undefined"
                    .into(),
            })?;
        Ok(WheelOnRail {
            wheel,
            rail,
            rolling_radius_m: r0,
            rail_offset_m: offset,
        })
    };
    let r0 = config.wheelset.rolling_radius_m;
    let left = side(
        ("contact.wheel_profile", &c.wheel_profile),
        ("contact.rail_profile", &c.rail_profile),
        beta,
        r0,
    )?;
    let right_key = |given: bool, right: &'static str, left: &'static str| {
        if given { right } else { left }
    };
    let right = side(
        (
            right_key(
                c.wheel_profile_right.is_some(),
                "contact.wheel_profile_right",
                "contact.wheel_profile",
            ),
            c.wheel_profile_right.as_deref().unwrap_or(&c.wheel_profile),
        ),
        (
            right_key(
                c.rail_profile_right.is_some(),
                "contact.rail_profile_right",
                "contact.rail_profile",
            ),
            c.rail_profile_right.as_deref().unwrap_or(&c.rail_profile),
        ),
        beta_right,
        c.rolling_radius_right_m.unwrap_or(r0),
    )?;
    Ok(ProfileWheelset::asymmetric(left, right, c.back_to_back_m))
}

/// The contact table over ±`contact.profile_table_y_max_m` (`model = "profiles"`).
pub fn profile_table(config: &Config) -> Result<ContactTable, ContactError> {
    table_of(config, &profile_wheelset(config)?)
}

fn table_of(config: &Config, ws: &ProfileWheelset) -> Result<ContactTable, ContactError> {
    let c = &config.contact;
    let ys = crate::contact::symmetric_grid(c.profile_table_y_max_m, c.profile_table_step_m)?;
    ContactTable::new(ws, &ys)
}

/// Hertz's strip stiffness of the config's material (`creep.youngs_modulus_pa`,
/// `creep.poisson_ratio`).
pub fn strip_stiffness(config: &Config) -> Result<StripStiffness, ContactError> {
    let (e, nu) = (config.creep.youngs_modulus_pa, config.creep.poisson_ratio);
    StripStiffness::new(|r| {
        crate::creep::hertz(1.0, r, 1.0, e, nu)
            .map(|h| h.approach_m.powf(-1.5))
            .map_err(|e| e.to_string())
    })
}

/// The elastic multi-point contact of the config's profiles.
pub fn elastic_contact(config: &Config) -> Result<ElasticProfileContact, ContactError> {
    Ok(ElasticProfileContact::new(
        profile_wheelset(config)?,
        strip_stiffness(config)?,
        config.contact.penetration_reduction,
    )?
    .tabulated(config.contact.elastic_table))
}

/// The contact geometry of `contact.model` and, where `contact.normal` makes it elastic, the
/// elastic contact of the same profiles (one profile wheelset for both).
pub fn contact_models(config: &Config) -> Result<Geometries, ContactError> {
    if config.contact.model != ContactModel::Profiles {
        return Ok((contact_geometry(config)?, None));
    }
    let ws = profile_wheelset(config)?;
    let table: Arc<dyn ContactGeometry> = Arc::new(table_of(config, &ws)?);
    let elastic = if config.contact.is_elastic() {
        Some(Arc::new(
            ElasticProfileContact::new(
                ws,
                strip_stiffness(config)?,
                config.contact.penetration_reduction,
            )?
            .tabulated(config.contact.elastic_table),
        ))
    } else {
        None
    };
    Ok((table, elastic))
}

/// A contact geometry and, for elastic contact, the elastic model of the same profiles.
pub type Geometries = (Arc<dyn ContactGeometry>, Option<Arc<ElasticProfileContact>>);

/// The central constants of the configured geometry: the two-arc pair's closed forms, the
/// cone's, or for profiles those of its table ([`TwoArcConstants::of_geometry`]).
pub fn constants(
    config: &Config,
    geometry: &dyn ContactGeometry,
) -> Result<TwoArcConstants, ContactError> {
    Ok(match config.contact.model {
        ContactModel::Conical => {
            let g = config.contact.equivalent_conicity.unwrap_or(f64::NAN);
            TwoArcConstants {
                equivalent_conicity: g,
                roll_coefficient: 0.0,
                wheel_transverse_radius_m: f64::INFINITY,
                // The textbook cone's contact planes are horizontal (`contact::conical`).
                effective_contact_angle_rad: 0.0,
                tread_shape: TreadShape::Straight,
            }
        }
        ContactModel::Profiles => TwoArcConstants::of_geometry(geometry)?,
        ContactModel::TwoArcLinear | ContactModel::TwoArcExact => two_arc(config)?.constants(),
    })
}

/// What the contact geometry of a config depends on: configs with equal keys have the same
/// geometry.
#[derive(Debug, Clone, PartialEq)]
struct GeometryKey {
    contact: crate::config::Contact,
    inclination_rad: f64,
    inclination_right_rad: Option<f64>,
    gauge_m: f64,
    rolling_radius_m: f64,
    contact_half_distance_m: f64,
    /// The elastic contact's stiffness depends on the material.
    material: [f64; 2],
}

impl std::hash::Hash for GeometryKey {
    /// The fields that tell geometries apart most often; equal keys hash equally.
    fn hash<H: std::hash::Hasher>(&self, h: &mut H) {
        let c = &self.contact;
        c.wheel_profile.hash(h);
        c.rail_profile.hash(h);
        for x in [
            self.inclination_rad,
            self.inclination_right_rad.unwrap_or(f64::NAN),
            self.gauge_m,
            self.rolling_radius_m,
            c.back_to_back_m,
            c.profile_table_y_max_m,
            c.profile_table_step_m,
        ] {
            x.to_bits().hash(h);
        }
    }
}

impl GeometryKey {
    fn of(c: &Config) -> Self {
        Self {
            contact: c.contact.clone(),
            inclination_rad: c.track.rail_inclination_rad.rad(),
            inclination_right_rad: c.track.rail_inclination_right_rad.map(|b| b.rad()),
            gauge_m: c.track.gauge_m,
            rolling_radius_m: c.wheelset.rolling_radius_m,
            contact_half_distance_m: c.wheelset.contact_half_distance_m,
            material: [c.creep.youngs_modulus_pa, c.creep.poisson_ratio],
        }
    }
}

/// Whether `a` and `b` have the same contact geometry (everything it depends on equal).
pub fn same_geometry(a: &Config, b: &Config) -> bool {
    GeometryKey::of(a) == GeometryKey::of(b)
}

type Built = Result<Geometries, ModelError>;

/// Builds each distinct profile contact table once, however many configs (and threads) ask for
/// it: a sweep over the curve radius builds one table, a sweep over the rail inclination one per
/// inclination. A geometry is a pure function of its key, so which thread builds it does not
/// change the result. The analytic geometries cost less to build (≈0.1 µs) than to look up and
/// are built for each request, not kept.
#[derive(Default)]
pub struct GeometryCache {
    entries: Mutex<HashMap<GeometryKey, Arc<OnceLock<Built>>>>,
}

impl std::fmt::Debug for GeometryCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let n = self.entries.lock().map_or(0, |e| e.len());
        write!(f, "GeometryCache({n} geometries)")
    }
}

impl GeometryCache {
    /// An empty cache.
    pub fn new() -> Self {
        Self::default()
    }

    /// The geometry of `config` (and its elastic contact), built on first request.
    pub fn geometry(&self, config: &Config) -> Built {
        if config.contact.model != ContactModel::Profiles {
            return contact_models(config).map_err(ModelError::from);
        }
        let cell = self
            .entries
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .entry(GeometryKey::of(config))
            .or_default()
            .clone();
        cell.get_or_init(|| contact_models(config).map_err(ModelError::from))
            .clone()
    }
}

// Keys hold only validated, finite numbers: equality is an equivalence.
impl Eq for GeometryKey {}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Param;

    /// One profile table for configs that differ in what the geometry does not depend on, one
    /// per rail inclination.
    #[test]
    fn a_profile_table_is_built_once_per_geometry() {
        let base = Config::default()
            .with(Param::ContactModel, "profiles")
            .unwrap();
        let cache = GeometryCache::new();
        let a = cache.geometry(&base).unwrap().0;
        let b = cache
            .geometry(&base.with(Param::TrackCurveRadiusM, 500.0).unwrap())
            .unwrap()
            .0;
        let c = cache
            .geometry(&base.with(Param::TrackRailInclinationRad, "1:40").unwrap())
            .unwrap()
            .0;
        assert!(Arc::ptr_eq(&a, &b));
        assert!(!Arc::ptr_eq(&a, &c));
        // The analytic geometries are built for each request.
        let d = Config::default();
        assert!(!Arc::ptr_eq(
            &cache.geometry(&d).unwrap().0,
            &cache.geometry(&d).unwrap().0
        ));
    }
}
