//! Profiles: generators against the Manchester benchmark files (`crates/raildyn/data/profiles`),
//! readers against malformed input, profiles in contact.

use proptest::prelude::*;
use raildyn::profile::{Profile, ProfileError, read, s1002, uic60};

#[path = "../common/mod.rs"]
mod common;
mod contact;
mod shapes;

fn data(name: &str) -> String {
    common::data("profiles", name)
}
