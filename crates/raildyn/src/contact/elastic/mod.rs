//! Elastic multi-point contact of a profile wheelset: for a pose of the wheelset (lateral y,
//! centre height z, roll ψ, yaw α) the interpenetration of each wheel with its rail, cut into
//! contact patches, and the normal force of each patch (docs/model.md §12).
//!
//! A semi-Hertzian strip method. Across the wheel (its coordinate S) the vertical
//! interpenetration `h(S) = −(g(S) + z)·ρ`, where positive, is the undeformed overlap of wheel
//! and rail (ρ the penetration reduction, 1 for Hertz); each strip dS carries the normal load
//! `dN = c(r)·h·dS` with Hertz's strip stiffness for the strip's own relative curvatures
//! ([`StripStiffness`]), along the normal of the rail there. For a region of constant curvature
//! this is Hertz exactly. The strips and their integrals are `contact::elastic::strips`.
//!
//! A patch is a stretch of positive interpenetration, cut further at the valleys of `h` by
//! degrees ([`CUT_FROM`], [`CUT_FULL`]): the tread, the flange root and the flange are separate
//! patches where their overlaps are distinct, one where a valley is shallow. A partly cut pair
//! carries, besides its two patches, their union ([`WheelPatches::merged`]) and the weight of the
//! cut ([`WheelPatches::cut_weight`]): forces computed per patch are blended between the two
//! (`vehicle::wheelset`), so that nothing jumps where a patch splits. Its load is the magnitude of
//! the resultant of its strips' normal forces, its contact angle that resultant's direction, its
//! contact point the load-weighted mean of S. Loads are continuous in the pose: a patch grows
//! from nothing as its overlap opens.
//!
//! The yaw enters to first order, as in the rigid table: it moves each contact longitudinally,
//! `X = ∓α·(e − r·tan δ)`, and leaves radii, angles and interpenetrations as at zero yaw.

mod dry;
pub mod grid;
mod interval;
mod patches;
pub mod stiffness;
mod strips;
mod table;
#[cfg(test)]
mod tests_support;
mod valleys;

use self::patches::longitudinal;
pub use self::patches::{Patch, WheelPatches};
pub use self::stiffness::{MIN_CURVATURE_RATIO, StripStiffness};
pub use self::strips::{CUT_FROM, CUT_FULL, ElasticScratch, STRIP_M};
use self::strips::{EDGE, Piece, WheelPose, WheelStrips};
pub use self::table::MAX_SPLITS;
use self::table::{Context, WheelTable};
use crate::contact::rigid_profile::wheelset::ProfileWheelset;
use crate::contact::{ContactCurvatures, ContactError, WheelContact};
use crate::invalid::InvalidInput;
use serde::Serialize;

/// Patches per wheel at most (tread, flange root, flange, one to spare); beyond, the weakest
/// cuts are undone.
pub const MAX_PATCHES: usize = 4;

/// The pose of a wheelset relative to its track.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WheelsetPose {
    /// `y`, lateral displacement (+ to the left), m.
    pub y_m: f64,
    /// `z`, height of the wheelset centre above its height in rigid centred contact, m (negative:
    /// the wheels sink into the rails).
    pub z_m: f64,
    /// `ψ`, roll (left wheel up), rad.
    pub roll_rad: f64,
    /// `α`, yaw (anticlockwise from above), rad.
    pub yaw_rad: f64,
}

/// Elastic contact of a profile wheelset: its rigid geometry, the reference of the centre
/// height, the strip stiffness, the penetration reduction factor and both wheels' strips.
#[derive(Debug, Clone)]
pub struct ElasticProfileContact {
    wheelset: ProfileWheelset,
    /// Raw centre height of the rigid centred contact, m (`z = 0` of a pose).
    z_centre: f64,
    stiffness: StripStiffness,
    reduction: f64,
    /// Left, right.
    strips: [WheelStrips; 2],
    /// Left, right: the tabulated contact (`contact::elastic::table`), where it is on.
    tables: Option<Box<[WheelTable; 2]>>,
}

/// How a wheel's patches are found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Route {
    /// The direct strip search, whether or not the contact is tabulated.
    Direct,
    /// The table where it has the pose (failing cells halved once), else the direct search:
    /// the time domain's (a contact built without a table searches directly).
    #[default]
    Table,
    /// The same with failing cells halved down to [`MAX_SPLITS`] times: the first stage of a
    /// cold curving solve (more poses from the table, with steps of its error between the
    /// parts that a time integrator's balance does not take; docs/model.md §12.9).
    Split,
}

/// Which wheels an evaluation writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Wheels {
    /// Both, left into `out[0]`, right into `out[1]`.
    #[default]
    Both,
    /// The left wheel (σ = +1) into `out[0]`; `out[1]` is left as it was.
    Left,
    /// The right wheel (σ = −1) into `out[1]`; `out[0]` is left as it was.
    Right,
}

impl Wheels {
    /// The one wheel of side `sigma` (+1 left, −1 right).
    pub fn of(sigma: f64) -> Self {
        if sigma > 0.0 { Self::Left } else { Self::Right }
    }
}

/// The options of [`ElasticProfileContact::evaluate`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Evaluation {
    /// How the patches are found (from the table by default).
    pub route: Route,
    /// Which wheels (both by default).
    pub wheels: Wheels,
    /// How much the track's gauge exceeds the nominal one, m (+ wider: each rail moved outward
    /// by half of it; 0 by default).
    pub widening_m: f64,
}

impl Evaluation {
    /// Wheel `sigma` (+1 left, −1 right) alone by `route`, on the nominal gauge.
    pub fn one(sigma: f64, route: Route) -> Self {
        Self {
            route,
            wheels: Wheels::of(sigma),
            widening_m: 0.0,
        }
    }
}

impl ElasticProfileContact {
    /// The elastic contact of `wheelset` with the strip stiffness of the material and the
    /// penetration reduction factor `reduction` (`contact.penetration_reduction`: 1 for Hertz,
    /// below 1 for the virtual-penetration correction of non-Hertzian patches).
    pub fn new(
        wheelset: ProfileWheelset,
        stiffness: StripStiffness,
        reduction: f64,
    ) -> Result<Self, ContactError> {
        if !(reduction.is_finite() && reduction > 0.0 && reduction <= 1.0) {
            return Err(ContactError::InvalidParameter(InvalidInput::new(
                "contact.penetration_reduction",
                reduction,
                "must lie in (0, 1]",
            )));
        }
        let centre = wheelset.row(0.0).ok_or(ContactError::OutsideDomain {
            y_m: 0.0,
            yaw_rad: 0.0,
            reason: "the profiles do not touch in the centred position",
        })?;
        let strips = [
            WheelStrips::new(&wheelset, 1.0),
            WheelStrips::new(&wheelset, -1.0),
        ];
        Ok(Self {
            z_centre: centre.centre_height_m,
            wheelset,
            stiffness,
            reduction,
            strips,
            tables: None,
        })
    }

    /// The same contact evaluated from a table over the wheels' lateral positions where a pose
    /// lies inside it (`on`; `contact.elastic_table`), by the direct strip search elsewhere
    /// (docs/model.md §12.9). The table's nodes are built on first use.
    pub fn tabulated(mut self, on: bool) -> Self {
        self.tables = on.then(|| {
            Box::new([
                WheelTable::new(&self.wheelset, 1.0),
                WheelTable::new(&self.wheelset, -1.0),
            ])
        });
        self
    }

    /// Whether poses inside the table are evaluated from it.
    pub fn is_tabulated(&self) -> bool {
        self.tables.is_some()
    }

    /// The rigid geometry.
    pub fn wheelset(&self) -> &ProfileWheelset {
        &self.wheelset
    }

    /// The raw centre height of the rigid centred contact, m (a pose's `z = 0`).
    pub fn centre_height_m(&self) -> f64 {
        self.z_centre
    }

    /// The one evaluation: the patches of the wheels `how` asks for at `pose` into `out` (left,
    /// right; a wheel's patches are about 1 kB, so a time integrator keeps them in a buffer),
    /// by `how`'s route on a gauge widened by `how.widening_m`; `scratch` is reused across calls.
    /// An interpenetration that reaches the end of a profile is an error (the contact would lie
    /// beyond what the profiles describe); on an error `out` holds no meaningful patches.
    pub fn evaluate(
        &self,
        pose: &WheelsetPose,
        how: &Evaluation,
        scratch: &mut ElasticScratch,
        out: &mut [WheelPatches; 2],
    ) -> Result<(), ContactError> {
        // The roll's sine and cosine taken once for both wheels.
        let roll = pose.roll_rad.sin_cos();
        let [left, right] = out;
        let at = (how.route, roll);
        if how.wheels != Wheels::Right {
            self.wheel_by(1.0, pose, how.widening_m, scratch, at, left)?;
        }
        if how.wheels != Wheels::Left {
            self.wheel_by(-1.0, pose, how.widening_m, scratch, at, right)?;
        }
        Ok(())
    }

    /// Wheel `sigma`'s patches at `pose` into `out` by `route` (the table where the route
    /// takes it and it has the pose, else the direct search); `(sin ψ, cos ψ)` of the pose's
    /// roll.
    fn wheel_by(
        &self,
        sigma: f64,
        pose: &WheelsetPose,
        widening_m: f64,
        scratch: &mut ElasticScratch,
        (route, (sin_roll, cos_roll)): (Route, (f64, f64)),
        out: &mut WheelPatches,
    ) -> Result<(), ContactError> {
        let outside = |reason| ContactError::OutsideDomain {
            y_m: pose.y_m,
            yaw_rad: pose.yaw_rad,
            reason,
        };
        if ![pose.y_m, pose.z_m, pose.roll_rad, pose.yaw_rad]
            .iter()
            .all(|v| v.is_finite())
        {
            return Err(ContactError::NonFiniteInput {
                y_m: pose.y_m,
                yaw_rad: pose.yaw_rad,
            });
        }
        let side = self.wheelset.side(sigma);
        let wheel_pose = WheelPose {
            sigma,
            base: sigma * pose.y_m - (side.y_rail + 0.5 * widening_m),
            sin_roll,
            cos_roll,
            height: pose.z_m + self.z_centre,
            reduction: self.reduction,
        };
        let i = usize::from(sigma < 0.0);
        let strips = &self.strips[i];
        let splits = if route == Route::Split { MAX_SPLITS } else { 1 };
        let tabulated = match self.tables.as_deref() {
            Some(tables) if route != Route::Direct => {
                let cx = Context {
                    ws: &self.wheelset,
                    strips,
                    stiffness: &self.stiffness,
                    reduction: self.reduction,
                };
                tables[i]
                    .evaluate(&cx, &wheel_pose, pose.roll_rad, splits, scratch)
                    .is_some()
            }
            _ => false,
        };
        if !tabulated {
            strips
                .evaluate(&self.wheelset, &self.stiffness, &wheel_pose, scratch)
                .map_err(outside)?;
        }
        let (pieces, cuts) = (&mut scratch.pieces, &mut scratch.cuts);
        // Beyond MAX_PATCHES the weakest cuts (the lightest pair among equals) are undone.
        while pieces.len() > MAX_PATCHES {
            let j = (0..cuts.len())
                .min_by(|&a, &b| {
                    let load = |j: usize| pieces[j].int.load + pieces[j + 1].int.load;
                    cuts[a]
                        .total_cmp(&cuts[b])
                        .then(load(a).total_cmp(&load(b)))
                })
                .unwrap_or(0);
            let next = pieces.remove(j + 1);
            pieces[j] = pieces[j].merged(&next);
            cuts.remove(j);
        }
        out.clear();
        for (i, piece) in pieces.iter().enumerate() {
            out.patches[i] = Some(
                self.patch(sigma, pose, (sin_roll, cos_roll), widening_m, piece)
                    .ok_or_else(|| outside(EDGE))?,
            );
            out.n = i + 1;
        }
        for (j, &w) in cuts.iter().enumerate() {
            out.cuts[j] = w;
            if w < 1.0 {
                let union = pieces[j].merged(&pieces[j + 1]);
                out.merged[j] = Some(
                    self.patch(sigma, pose, (sin_roll, cos_roll), widening_m, &union)
                        .ok_or_else(|| outside(EDGE))?,
                );
            }
        }
        Ok(())
    }

    /// The patch of a piece: its contact at the load-weighted S, the direction of its resultant.
    fn patch(
        &self,
        sigma: f64,
        pose: &WheelsetPose,
        roll_sin_cos: (f64, f64),
        widening_m: f64,
        piece: &Piece,
    ) -> Option<Patch> {
        let int = &piece.int;
        let s = int.moment / int.load;
        let (mut contact, rail_position_m) =
            self.contact_at(sigma, pose, roll_sin_cos, widening_m, s)?;
        // The components are forces (N): their squares overflow only beyond 1e154 N, so the
        // plain root needs none of `hypot`'s scaling.
        let normal = (int.sin * int.sin + int.cos * int.cos).sqrt();
        contact.contact_angle_rad = int.sin.atan2(int.cos);
        // Hertz for the load-weighted mean curvatures: A in the wheel's rolling curvature (the
        // rail's is zero), B split as the wheel's lateral curvature at the point and the rest.
        if let Some(k) = contact.curvatures.as_mut() {
            // B no smaller than MIN_CURVATURE_RATIO·A, as each strip takes it (the table's
            // interpolated integrals of a nearly empty patch can miss it by rounding).
            let (a, b) = (int.a / int.load, int.b / int.load);
            let b = b.max(MIN_CURVATURE_RATIO * a);
            k.wheel_rolling_per_m = 2.0 * a;
            k.rail_lateral_per_m = 2.0 * b - k.wheel_lateral_per_m;
        }
        contact.longitudinal_position_m =
            longitudinal(sigma, pose.yaw_rad, &contact, int.sin / int.cos);
        Some(Patch {
            wheel_position_m: s,
            rail_position_m,
            contact,
            angle_sin_cos: [int.sin / normal, int.cos / normal],
            normal_force_n: normal,
            interpenetration_m: piece.peak,
            width_m: piece.to - piece.from,
        })
    }

    /// The contact at wheel coordinate `s` of wheel `sigma` at `pose` (roll's sine and cosine
    /// `roll_sin_cos`; curvatures with B raised to [`MIN_CURVATURE_RATIO`]·A where it is
    /// smaller; the contact angle left to the patch, from its resultant), and its rail
    /// coordinate.
    fn contact_at(
        &self,
        sigma: f64,
        pose: &WheelsetPose,
        (sp, cp): (f64, f64),
        widening_m: f64,
        s: f64,
    ) -> Option<(WheelContact, f64)> {
        let ws = &self.wheelset;
        let side = ws.side(sigma);
        let (zw, dzw, kw) = side.wheel.eval(s)?;
        let (by, bz) = (sigma * (ws.e_w + s), -side.r0 + zw);
        let local = sigma * (pose.y_m + by * cp - bz * sp) - (side.y_rail + 0.5 * widening_m);
        let (_, _, kr) = side.rail.eval(local)?;
        let r = side.r0 - zw;
        // cos(atan z') = 1/√(1 + z'²).
        let wheel_rolling = 1.0 / ((1.0 + dzw * dzw).sqrt() * r);
        // 2B ≥ MIN_CURVATURE_RATIO·2A: the rail's lateral curvature raised where needed.
        let rail_lateral = (-kr).max(MIN_CURVATURE_RATIO * wheel_rolling - kw);
        Some((
            WheelContact {
                rolling_radius_m: r,
                lateral_position_m: ws.e_w + s,
                contact_angle_rad: 0.0,
                longitudinal_position_m: 0.0,
                curvatures: Some(ContactCurvatures {
                    wheel_rolling_per_m: wheel_rolling,
                    wheel_lateral_per_m: kw,
                    rail_rolling_per_m: 0.0,
                    rail_lateral_per_m: rail_lateral,
                }),
            },
            local,
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::tests_support::*;
    use super::*;
    use crate::profile::Profile;

    /// One patch of constant curvatures is Hertz's: the paper's two-arc pair (R from γe = 0.2,
    /// R' = 0.3 m, δ'0 = 0.1 rad) sampled as profiles, sunk by δ_v at the centre, carries
    /// N = K(A, B)·(δ_v·cos δ'0)^{3/2} with A, B the pair's relative curvatures (Hertz,
    /// contact-mechanics.md), here within 0.5 %.
    #[test]
    fn a_patch_of_constant_curvature_is_hertz() {
        let (r0, e0, rp, delta0) = (0.45, 0.75, 0.3, 0.1f64);
        let arc = crate::contact::TwoArc::from_conicity(r0, e0, rp, delta0, 0.2).unwrap();
        let r = arc.wheel_radius();
        let (s, c) = delta0.sin_cos();
        let wheel_profile: Vec<(f64, f64)> = (-600..=600)
            .map(|i| {
                let sw = i as f64 * 5e-5;
                (sw, -r * c + (r * r - (sw - r * s).powi(2)).sqrt())
            })
            .collect();
        let rail: Vec<(f64, f64)> = (-1200..=1200)
            .map(|i| {
                let sr = i as f64 * 5e-5;
                (sr, -rp * c + (rp * rp - sr * sr).sqrt())
            })
            .collect();
        let ws = ProfileWheelset::new(
            Profile::new(&wheel_profile).unwrap(),
            Profile::new(&rail).unwrap(),
            r0,
            2.0 * (e0 - 0.070),
            -rp * s,
        );
        let e = ElasticProfileContact::new(ws, steel(), 1.0).unwrap();
        let mut gaps = ElasticScratch::default();
        for dv in [2e-5, 6e-5, 1.2e-4] {
            let pose = WheelsetPose {
                y_m: 0.0,
                z_m: -dv,
                roll_rad: 0.0,
                yaw_rad: 0.0,
            };
            let p = wheel(&e, 1.0, &pose, &mut gaps).unwrap();
            assert_eq!(p.len(), 1);
            let patch = p.iter().next().unwrap();
            // A = cos δ'0/(2 r0), B = (1/R' − 1/R)/2 at the centred contact.
            let (a, b) = (0.5 * c / r0, 0.5 * (1.0 / rp - 1.0 / r));
            let want = crate::creep::hertz_at_approach(a, b, dv * c, 2.1e11, 0.28)
                .unwrap()
                .normal_load_n();
            let got = patch.normal_force_n;
            assert!((got - want).abs() < 5e-3 * want, "δv {dv}: {got} vs {want}");
            assert!((patch.contact.contact_angle_rad - delta0).abs() < 1e-4);
        }
    }

    /// The stiff limit: sunk by 10 nm below the rigid contact at the rigid roll, each wheel
    /// touches where the rigid contact does (within 10 µm of S, 1e-4 rad).
    #[test]
    fn a_shallow_pose_touches_where_the_rigid_contact_does() {
        let e = s1002_on_60e1_1_40();
        let mut gaps = ElasticScratch::default();
        for y in [2e-3, 3e-3, -4e-3, 5.5e-3] {
            let rigid = e.wheelset().row(y).unwrap();
            let pose = WheelsetPose {
                y_m: y,
                z_m: rigid.centre_height_m - e.centre_height_m() - 1e-8,
                roll_rad: rigid.roll_rad,
                yaw_rad: 0.0,
            };
            for (sigma, w) in [(1.0, &rigid.left), (-1.0, &rigid.right)] {
                let p = wheel(&e, sigma, &pose, &mut gaps).unwrap();
                let main = p
                    .iter()
                    .max_by(|a, b| a.normal_force_n.total_cmp(&b.normal_force_n))
                    .unwrap();
                assert!(
                    (main.wheel_position_m - w.wheel_position_m).abs() < 1e-5,
                    "y {y} σ {sigma}: {} vs {}",
                    main.wheel_position_m,
                    w.wheel_position_m
                );
                // The peak over the integration points, at most the depth of the minimum and
                // the cubic's error between strip points (`elastic::grid::GRID_TOLERANCE_M`).
                assert!(
                    main.interpenetration_m <= 1e-8 + self::grid::GRID_TOLERANCE_M
                        && main.interpenetration_m > 5e-9,
                    "{}",
                    main.interpenetration_m
                );
                assert!(
                    (main.contact.contact_angle_rad - w.contact.contact_angle_rad).abs() < 1e-4
                );
            }
        }
    }

    /// Across the jumps of the rigid contact of S1002 on 60E1 at 1:40 (on the tread at y = 0.226
    /// mm, from the tread to the flange root at 4.995 mm: `raildyn contact`), the elastic contact
    /// of the left wheel at the height and roll of the rigid contact at the jump, sunk 30 µm,
    /// carries two patches, and its load moves without a jump: at 1 µm steps each step of the
    /// load is like its neighbours.
    #[test]
    fn load_passes_between_patches_without_a_jump() {
        let e = s1002_on_60e1_1_40();
        let mut gaps = ElasticScratch::default();
        for jump in [0.226e-3, 4.995e-3] {
            let r = e.wheelset().row(jump).unwrap();
            let (z0, roll) = (r.centre_height_m - e.centre_height_m(), r.roll_rad);
            let mut loads = Vec::new();
            let mut two = 0;
            for i in -200..=200 {
                let y = jump + i as f64 * 1e-6;
                let pose = WheelsetPose {
                    y_m: y,
                    z_m: z0 - 3e-5,
                    roll_rad: roll,
                    yaw_rad: 0.0,
                };
                let p = wheel(&e, 1.0, &pose, &mut gaps).unwrap();
                if p.len() >= 2 {
                    two += 1;
                }
                loads.push(p.normal_force_n());
            }
            assert!(two > 0, "jump {jump}: no two-patch pose");
            // A jump would be a step unlike its neighbours: each step within 10 % of the mean
            // of the two around it, give or take 1e-3 of the load (the trapezoid's kinks as the
            // patch's edges cross its fixed points: measured ≤ 20 N of 20 kN).
            for w in loads.windows(4) {
                let (a, b, c) = (w[1] - w[0], w[2] - w[1], w[3] - w[2]);
                let mean = 0.5 * (a + c);
                assert!(
                    (b - mean).abs() <= 0.1 * mean.abs() + 1e-3 * w[2],
                    "jump {jump}: steps {a} {b} {c} N at {} N",
                    w[2]
                );
            }
        }
    }
}
