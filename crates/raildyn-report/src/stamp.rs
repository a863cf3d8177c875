//! What made an output: raildyn's version and commit, the time (UTC) and a fingerprint of the
//! configuration.

/// FNV-1a (64 bits), fed piece by piece.
pub struct Fnv(pub u64);

impl Default for Fnv {
    fn default() -> Self {
        Self::new()
    }
}

impl Fnv {
    /// The offset basis.
    pub fn new() -> Self {
        Self(0xcbf2_9ce4_8422_2325)
    }

    /// Feeds `bytes`.
    pub fn eat(&mut self, bytes: impl IntoIterator<Item = u8>) {
        for b in bytes {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
}

/// FNV-1a (64 bits) of `text`.
pub fn fingerprint(text: &str) -> u64 {
    let mut h = Fnv::new();
    h.eat(text.bytes());
    h.0
}

/// The current time as `YYYY-MM-DD hh:mm UTC`.
pub fn now_utc() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    let (days, rest) = ((secs / 86_400) as i64, secs % 86_400);
    let (y, m, d) = civil_from_days(days);
    format!(
        "{y:04}-{m:02}-{d:02} {:02}:{:02} UTC",
        rest / 3600,
        (rest % 3600) / 60
    )
}

/// The proleptic Gregorian date of a day count since 1970-01-01 (H. Hinnant's algorithm).
fn civil_from_days(z: i64) -> (i64, u32, u32) {
    let z = z + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let y = yoe + era * 400;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    (if m <= 2 { y + 1 } else { y }, m, d)
}

/// `raildyn 0.1.0 (commit …), 2026-12-16 10:32 UTC, configuration c0754679…`.
pub fn line(config_toml: &str) -> String {
    format!(
        "raildyn {} (commit {}), {}, configuration {:016x}",
        env!("CARGO_PKG_VERSION"),
        env!("RAILDYN_COMMIT"),
        now_utc(),
        fingerprint(config_toml)
    )
}

#[cfg(test)]
mod tests {
    #[test]
    fn civil_dates() {
        assert_eq!(super::civil_from_days(0), (1970, 1, 1));
        // 2026-12-16 is day 20 803 after the epoch.
        assert_eq!(super::civil_from_days(20_803), (2026, 12, 16));
        assert_eq!(super::civil_from_days(11_016), (2000, 2, 29));
    }
}
