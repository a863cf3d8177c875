//! Helpers shared by the integration tests (each test crate uses some of them).
#![allow(dead_code)]

/// The textbook simplifications of `shared/reference/wheelset-dynamics.md`'s closed forms, as
/// config overrides: given creep coefficients f11 = f22 = 10 MN and no spin coefficients, no
/// gravitational stiffness, no spin creep.
pub const TEXTBOOK_CREEP: [&str; 8] = [
    "creep.coefficients=given",
    "creep.f11_n=1e7",
    "creep.f22_n=1e7",
    "creep.f23_n_m=0",
    "creep.f33_n_m2=0",
    "effects.gravitational_stiffness=false",
    "effects.spin_creep=false",
    "effects.gyroscopic=false",
];

/// The text of `shared/data/{dir}/{name}` (the reference data outside the repository), or `None`
/// with a printed reason when it is absent (a user's clone has no shared data).
pub fn shared_data(dir: &str, name: &str) -> Option<String> {
    let path = format!(
        "{}/../../../shared/data/{dir}/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    match std::fs::read_to_string(&path) {
        Ok(t) => Some(t),
        Err(_) => {
            println!("skipped: {path} not found (the reference data live outside the repository)");
            None
        }
    }
}

/// The bogie of a (validated) config, for steady curving.
pub fn bogie(c: &raildyn::config::Config) -> raildyn::vehicle::BogieModel {
    raildyn::model::Model::new(c.clone())
        .unwrap()
        .bogie()
        .unwrap()
}

/// The assembled model of a (validated) config.
pub fn model(c: &raildyn::config::Config) -> raildyn::model::Model {
    raildyn::model::Model::new(c.clone()).unwrap()
}
