//! The report's measured-profile section: S1002 on 60E1 at the config's gauge and back-to-back.
//! Without roll (EN 15302): Δr by 0.1 mm and tan γe at 3 mm by Annex B integration, and where the
//! flange takes the contact, at 1:20, 1:40 and 1:∞; with roll: the contact table's harmonic
//! linearisation at 3 mm and the bogie's critical speed on it; the contact angle versus y at 1:40.

use crate::config::{Config, Param};
use crate::contact::ContactGeometry;
use crate::contact::conicity::{ConicityMethod, DeltaR};
use crate::contact::rigid_profile::search::no_roll_delta_r;
use crate::contact::rigid_profile::wheelset::ContactTable;
use crate::model::{self, Model};
use crate::profile::track;
use crate::study::figure::{Colour, Line, Series};
use crate::study::paper::report::StudyError;
use crate::vehicle::StabilityModel;
use serde::Serialize;

/// One rail inclination of the profile section.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ProfileRow {
    /// "1:20", "1:40", "1:∞".
    pub inclination: &'static str,
    /// tan γe at 3 mm without roll (EN 15302 integration; `None`: not covered).
    pub conicity_3mm: Option<f64>,
    /// First shift with flange contact without roll, m (`None`: beyond 8 mm).
    pub flange_from_m: Option<f64>,
    /// With roll: γe of the harmonic linearisation at 3 mm.
    pub harmonic_conicity: f64,
    /// The bogie's critical speed on that linearisation, m/s (`None`: stable to 300 m/s).
    pub bogie_critical_speed_m_s: Option<f64>,
}

/// A jump of the left wheel's contact point at 1:40 with roll.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct JumpNote {
    /// Shift of the jump (middle of its bracket), m.
    pub y_m: f64,
    /// Lateral contact position before and after, m.
    pub position_from_m: f64,
    /// After, m.
    pub position_to_m: f64,
}

/// The measured-profile section.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ProfileSection {
    /// 1:20, 1:40, 1:∞.
    pub rows: Vec<ProfileRow>,
    /// The contact angle of both wheels versus y (mm) at 1:40 with roll.
    pub contact_angle: Vec<Series>,
    /// The left wheel's contact jumps at 1:40.
    pub jumps: Vec<JumpNote>,
}

fn bad(e: impl std::fmt::Display) -> StudyError {
    StudyError::Profiles(e.to_string())
}

/// One inclination's row.
fn row(cfg: &Config, name: &'static str, beta: f64) -> Result<ProfileRow, StudyError> {
    let wheel = track::s1002_profile().map_err(bad)?;
    let rail = track::uic60_profile(beta).map_err(bad)?;
    let (pts, flange) = no_roll_delta_r(
        &wheel,
        &rail,
        cfg.track.gauge_m,
        cfg.contact.back_to_back_m,
        80,
        1e-4,
    )
    .ok_or_else(|| bad(format!("{name}: the profiles do not touch at every shift")))?;
    let d = DeltaR::new(&pts).map_err(bad)?;
    let with_roll = cfg
        .with_all([
            (Param::ContactModel, "profiles".into()),
            (
                Param::TrackRailInclinationRad,
                crate::config::ParamValue::Number(beta),
            ),
        ])
        .map_err(|e| bad(e.report(None)))?;
    let with_roll = Model::new(with_roll).map_err(bad)?;
    let (centre, coefficients) = with_roll.linearisation().map_err(bad)?;
    let bogie_vc = with_roll
        .stability_system_of(StabilityModel::Bogie, &centre, &coefficients)
        .map_err(bad)?
        .critical_speed(1.0, 300.0, 40)
        .map_err(bad)?
        .critical_speed_m_s;
    Ok(ProfileRow {
        inclination: name,
        conicity_3mm: d.equivalent_conicity(3e-3, ConicityMethod::Integration),
        flange_from_m: flange,
        harmonic_conicity: centre.conicity,
        bogie_critical_speed_m_s: bogie_vc,
    })
}

/// The section on `cfg`'s gauge and back-to-back distance.
pub fn profile_section(cfg: &Config) -> Result<ProfileSection, StudyError> {
    let mut rows = Vec::new();
    for (name, beta) in [
        ("1:20", (1.0f64 / 20.0).atan()),
        ("1:40", (1.0f64 / 40.0).atan()),
        ("1:∞", 0.0),
    ] {
        rows.push(row(cfg, name, beta)?);
    }
    let c = cfg
        .with(Param::TrackRailInclinationRad, "1:40")
        .map_err(|e| bad(e.report(None)))?;
    // The contact table with roll (201 shifts at 0.1 mm, its rows computed at the nodes, the
    // jumps located between them).
    let ws = model::profile_wheelset(&c).map_err(bad)?;
    let ys: Vec<f64> = (-100..=100).map(|i| i as f64 * 1e-4).collect();
    let table = ContactTable::new(&ws, &ys).map_err(bad)?;
    let (mut left, mut right) = (Vec::new(), Vec::new());
    for &y in &ys {
        let r = table.evaluate(y, 0.0).map_err(bad)?;
        left.push((y * 1e3, r.left.contact_angle_rad));
        right.push((y * 1e3, r.right.contact_angle_rad));
    }
    let jumps = table
        .jumps()
        .iter()
        .filter(|j| j.wheel == "left")
        .map(|j| JumpNote {
            y_m: 0.5 * (j.y_from_m + j.y_to_m),
            position_from_m: j.position_from_m,
            position_to_m: j.position_to_m,
        })
        .collect();
    Ok(ProfileSection {
        rows,
        contact_angle: vec![
            Series::new("left wheel", left, Colour::Cycle(0), Line::Solid),
            Series::new("right wheel", right, Colour::Cycle(1), Line::Dashed),
        ],
        jumps,
    })
}
