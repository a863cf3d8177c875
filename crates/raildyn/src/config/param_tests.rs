//! Tests of `config::param`.
use super::*;
use crate::config::assignment::{Assignment, Target, Unit, plain_number};

#[test]
fn every_key_round_trips_and_names_its_field() {
    let c = Config::default();
    for &p in Param::ALL {
        assert_eq!(p.key().parse::<Param>().unwrap(), p);
        // Setting a key to its own value leaves the config as it was.
        if let Some(v) = p.get(&c) {
            let mut d = c.clone();
            store(&mut d, p, v, p.key()).unwrap();
            assert_eq!(d, c, "{p}");
        }
    }
    // The TOML of the default config has exactly these keys.
    let t = toml::Table::try_from(&c).unwrap();
    let mut n = 0;
    for (section, v) in &t {
        for (k, _) in v.as_table().unwrap() {
            assert!(
                Param::from_key(&format!("{section}.{k}")).is_some(),
                "{section}.{k}"
            );
            n += 1;
        }
    }
    let unset = Param::ALL.iter().filter(|p| p.get(&c).is_none()).count();
    assert_eq!(n + unset, Param::ALL.len());
}

/// The fast path reads numbers as the TOML parser does (checked against it).
#[test]
fn plain_numbers_are_read_as_toml_reads_them() {
    for raw in [
        "0",
        "-0",
        "200",
        "-1",
        "1.5",
        "0.003",
        "1e5",
        "-2.5E-3",
        "1e+7",
        "12345678901234",
    ] {
        let toml: Value = format!("v = {raw}")
            .parse::<toml::Table>()
            .unwrap()
            .remove("v")
            .unwrap();
        assert_eq!(plain_number(raw), Some(toml), "{raw}");
    }
    for raw in [
        "007", ".5", "5.", "1e", "1_000", "+1", "inf", "nan", "1:40", "abc", "",
    ] {
        assert_eq!(plain_number(raw), None, "{raw}");
    }
}

#[test]
fn text_is_typed_in_one_place() {
    let a = Assignment::parse("track.gauge_mm=1435").unwrap();
    assert_eq!(
        (a.target, a.unit),
        (Target::Param(Param::TrackGaugeM), Unit::Millimetre)
    );
    assert_eq!(a.value, Value::Float(1.435));
    let e = Assignment::parse("track.curve_radius_m=abc").unwrap_err();
    assert_eq!(
        e.report(None),
        "--set track.curve_radius_m=abc: track.curve_radius_m: invalid type: string \"abc\", expected f64"
    );
    let e = Assignment::parse("wheelset.mass=1").unwrap_err();
    assert!(
        e.to_string()
            .starts_with("unknown key wheelset.mass; expected one of mass_kg, ")
    );
    let c = Config::default()
        .with(Param::ContactWheelTransverseRadiusM, 0.5)
        .unwrap();
    assert_eq!(c.contact.equivalent_conicity, None);
    let c = Config::default()
        .with(Param::CreepFastsimCellsX, 20usize)
        .unwrap();
    assert_eq!(c.creep.fastsim_cells_x, 20);
    assert!(
        Config::default()
            .with(Param::TrackCurveRadiusM, f64::NAN)
            .is_err()
    );
}
