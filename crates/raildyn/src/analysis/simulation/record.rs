//! The time domain's typed output per wheelset and sample: one record whose field names are the
//! CSV, JSON and Parquet column names (`wheelset1.` before each), so that the names cannot
//! drift from the numbers.

use serde::Serialize;

/// The contact patches kept per wheel in a [`WheelsetRecord`]: the most loaded, by contact angle
/// from the tread (the tread, the flange root, the flange).
pub const PATCH_COLUMNS: usize = 3;

/// A struct of `f64` fields whose names are its columns, in the order written: `FIELDS` names
/// them, `values` reads them in that order, `field` reads one by its place (a columnar writer's
/// read, without copying the record), `NAN` is the record of a sample whose forces could not be
/// evaluated.
macro_rules! record {
    ($(#[$m:meta])* pub struct $name:ident { $($(#[$fm:meta])* $f:ident),* $(,)? }) => {
        $(#[$m])*
        #[derive(Debug, Clone, Copy, PartialEq, Serialize)]
        pub struct $name {
            $($(#[$fm])* #[doc = concat!("The column `", stringify!($f), "` (units in its name).")] pub $f: f64),*
        }

        impl $name {
            /// The field names, which are the column names, in order.
            pub const FIELDS: &'static [&'static str] = &[$(stringify!($f)),*];
            /// Every field NaN.
            pub const NAN: Self = Self { $($f: f64::NAN),* };

            /// The fields in the order of [`Self::FIELDS`].
            pub fn values(&self) -> [f64; [$(stringify!($f)),*].len()] {
                [$(self.$f),*]
            }

            /// The field at place `i` of [`Self::FIELDS`] (NaN past the last).
            pub fn field(&self, i: usize) -> f64 {
                let mut k = 0;
                $(
                    if i == k {
                        return self.$f;
                    }
                    k += 1;
                )*
                let _ = k;
                f64::NAN
            }
        }
    };
}

record! {
    /// One wheelset at one sample: the left and right wheels' Y/Q (Y toward the field side, as
    /// the derailment quotient takes it; 0 for a wheel off its rail), ΔQ/Q (the change of the
    /// vertical force over the static W/2; −1 for a wheel that lifted), the axle's ΣY (N, the
    /// wheelset's lateral force on the track, +y left), per wheel the rail's lateral and
    /// vertical force on it (N, track frame, +y left, +z up), its wear number Tγ (N, over its
    /// contact points) and the largest contact angle of its contact points (rad; the flange's
    /// where it touches), then each wheel's [`PATCH_COLUMNS`] patches' normal force (N) and
    /// contact angle (rad), by contact angle from the tread, zeros where it has fewer.
    pub struct WheelsetRecord {
        left_y_over_q,
        right_y_over_q,
        left_delta_q_over_q,
        right_delta_q_over_q,
        sum_y_n,
        left_lateral_force_n,
        left_vertical_force_n,
        left_t_gamma_n,
        left_contact_angle_rad,
        right_lateral_force_n,
        right_vertical_force_n,
        right_t_gamma_n,
        right_contact_angle_rad,
        left_patch1_normal_n,
        left_patch1_contact_angle_rad,
        left_patch2_normal_n,
        left_patch2_contact_angle_rad,
        left_patch3_normal_n,
        left_patch3_contact_angle_rad,
        right_patch1_normal_n,
        right_patch1_contact_angle_rad,
        right_patch2_normal_n,
        right_patch2_contact_angle_rad,
        right_patch3_normal_n,
        right_patch3_contact_angle_rad,
    }
}

/// One patch of a wheel in a [`WheelsetRecord`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PatchRecord {
    /// Normal force, N.
    pub normal_n: f64,
    /// Contact angle, rad.
    pub contact_angle_rad: f64,
}

impl WheelsetRecord {
    /// The patches of the left (`wheel` 0) or the right wheel (1), by contact angle from the
    /// tread.
    pub fn patches(&self, wheel: usize) -> [PatchRecord; PATCH_COLUMNS] {
        let p = |normal_n, contact_angle_rad| PatchRecord {
            normal_n,
            contact_angle_rad,
        };
        if wheel == 0 {
            [
                p(
                    self.left_patch1_normal_n,
                    self.left_patch1_contact_angle_rad,
                ),
                p(
                    self.left_patch2_normal_n,
                    self.left_patch2_contact_angle_rad,
                ),
                p(
                    self.left_patch3_normal_n,
                    self.left_patch3_contact_angle_rad,
                ),
            ]
        } else {
            [
                p(
                    self.right_patch1_normal_n,
                    self.right_patch1_contact_angle_rad,
                ),
                p(
                    self.right_patch2_normal_n,
                    self.right_patch2_contact_angle_rad,
                ),
                p(
                    self.right_patch3_normal_n,
                    self.right_patch3_contact_angle_rad,
                ),
            ]
        }
    }

    /// Sets the patches of the left (`wheel` 0) or the right wheel (1).
    pub fn set_patches(&mut self, wheel: usize, patches: [PatchRecord; PATCH_COLUMNS]) {
        let [a, b, c] = patches;
        let fields = if wheel == 0 {
            [
                (
                    &mut self.left_patch1_normal_n,
                    &mut self.left_patch1_contact_angle_rad,
                ),
                (
                    &mut self.left_patch2_normal_n,
                    &mut self.left_patch2_contact_angle_rad,
                ),
                (
                    &mut self.left_patch3_normal_n,
                    &mut self.left_patch3_contact_angle_rad,
                ),
            ]
        } else {
            [
                (
                    &mut self.right_patch1_normal_n,
                    &mut self.right_patch1_contact_angle_rad,
                ),
                (
                    &mut self.right_patch2_normal_n,
                    &mut self.right_patch2_contact_angle_rad,
                ),
                (
                    &mut self.right_patch3_normal_n,
                    &mut self.right_patch3_contact_angle_rad,
                ),
            ]
        };
        for ((n, a), p) in fields.into_iter().zip([a, b, c]) {
            *n = p.normal_n;
            *a = p.contact_angle_rad;
        }
    }

    /// Whether its forces could not be evaluated (a failed balance).
    pub fn failed(&self) -> bool {
        self.sum_y_n.is_nan()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The record's columns are its fields, the patches numbered per wheel as the field names
    /// say; `values` reads them in that order.
    #[test]
    fn the_columns_are_the_fields() {
        assert_eq!(WheelsetRecord::FIELDS.len(), 13 + 2 * 2 * PATCH_COLUMNS);
        let mut s = WheelsetRecord::NAN;
        s.sum_y_n = 4.0;
        let patch = |n| PatchRecord {
            normal_n: n,
            contact_angle_rad: -n,
        };
        s.set_patches(1, [patch(1.0), patch(2.0), patch(3.0)]);
        let v = s.values();
        let at = |name: &str| {
            v[WheelsetRecord::FIELDS
                .iter()
                .position(|f| *f == name)
                .unwrap()]
        };
        assert_eq!(at("sum_y_n"), 4.0);
        assert_eq!(at("right_patch2_normal_n"), 2.0);
        assert_eq!(at("right_patch3_contact_angle_rad"), -3.0);
        assert!(at("left_patch1_normal_n").is_nan());
        assert_eq!(s.patches(1)[1], patch(2.0));
        for (i, x) in v.iter().enumerate() {
            assert!(
                s.field(i) == *x || (x.is_nan() && s.field(i).is_nan()),
                "{i}"
            );
        }
    }
}
