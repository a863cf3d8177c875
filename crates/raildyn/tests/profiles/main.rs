//! Profiles: generators against the Manchester benchmark files (`shared/data/profiles`), readers
//! against malformed input. Tests that need `../shared` skip with a message when it is absent.

use proptest::prelude::*;
use raildyn::profile::{Profile, ProfileError, read, s1002, uic60};

#[path = "../common/mod.rs"]
mod common;
mod contact;
mod shapes;

fn data(name: &str) -> Option<String> {
    common::shared_data("profiles", name)
}
