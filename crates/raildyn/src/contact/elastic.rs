//! Elastic multi-point contact of a profile wheelset: for a pose of the wheelset (lateral y,
//! centre height z, roll ψ, yaw α) the interpenetration of each wheel with its rail, cut into
//! contact patches, and the normal force of each patch (docs/model.md §12).
//!
//! A semi-Hertzian strip method. Across the wheel (its coordinate S) the vertical
//! interpenetration `h(S) = −(g(S) + z)`, where positive, is the undeformed overlap of wheel and
//! rail; each strip dS carries the normal load `dN = c(r)·h·dS`, with `c(r) = (3/4)·K(1, r)·√r`
//! from Hertz's `N = K(A, B)·δ^{3/2}` for the strip's own relative curvatures A (rolling) and B
//! (lateral), `r = B/A` ([`StripStiffness`]). For a region of constant curvature this is Hertz
//! exactly: `∫h dS = (4/3)·δ^{3/2}/√B` over `h = δ − B·S²`. Where B is small or negative
//! (conformal flange-root contact), B is taken no smaller than [`MIN_CURVATURE_RATIO`]·A.
//!
//! A patch is a stretch of positive interpenetration, cut further at the valleys of `h` (the
//! local maxima of the gap inside a region) that are deeper than [`VALLEY_M`]: the tread, the
//! flange root and the flange are separate patches even where their overlaps touch. Its load is
//! the integral over it, its contact point the load-weighted mean of S, its contact angle the
//! load-weighted mean of the rail's slope angle. The load is continuous in the pose: a patch
//! grows from nothing as its overlap opens, and two patches that merge (or one that splits) keep
//! their total load and load-weighted point.
//!
//! The yaw enters to first order, as in the rigid table: it moves each contact longitudinally,
//! `X = ∓α·(e − r·tan δ)`, and leaves radii, angles and interpenetrations as at zero yaw.

use super::profile_gap::SCAN_STEP_M;
use super::profile_wheelset::ProfileWheelset;
use super::{ContactCurvatures, ContactError, WheelContact};
use crate::invalid::InvalidInput;
use serde::Serialize;

/// Patches per wheel at most (tread, flange root, flange, one to spare); beyond, the shallowest
/// valleys are not cut.
pub const MAX_PATCHES: usize = 4;

/// A valley of the interpenetration cuts a patch in two where it lies this far below the lower
/// of its two neighbouring peaks, m: 1 µm, twice the ±0.5 µm ripple of the UIC 519 reference
/// files (profiles.md), which would otherwise cut a measured tread into pieces.
pub const VALLEY_M: f64 = 1e-6;

/// The lateral relative curvature of a strip is taken no smaller than this times its rolling
/// one (conformal contact): the strip stiffness `c(r)` falls only logarithmically as `r → 0`
/// (the line contact), 2.5e10 at r = 1e-4 against 4.0e10 N/m² at r = 1e-2 for steel.
pub const MIN_CURVATURE_RATIO: f64 = 1e-2;

/// The patches are integrated by the trapezoid on points fixed along the wheel, this far apart,
/// m, with the two ends of a patch added: 0.025 mm, an eighth of the scan step (the trapezoid's
/// error on a 1 mm wide Hertzian patch ≈0.1 %). Fixed points keep the integral smooth in the pose
/// where the integrand varies fast (the strip stiffness in conformal contact). At 0.05 mm, on
/// the knots of the generated S1002, the load of a flange-root patch kinked every 50 µm of shift
/// by 0.3 % of its value.
const INTEGRATION_STEP_M: f64 = 2.5e-5;

/// A patch narrower than this is integrated on [`NARROW_POINTS`] equal intervals instead, m:
/// 1 mm, 20 fixed steps (a patch of a few µm, at a touch, keeps its point and load accurate).
const NARROW_M: f64 = 1e-3;
/// Intervals of a narrow patch's integration.
const NARROW_POINTS: usize = 20;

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

/// Hertz's strip stiffness `c(r) = (3/4)·K(1, r)·√r` (N/m²) against `r = B/A`, tabulated on
/// `ln r` for one material: the normal load per unit width and unit interpenetration of a strip
/// whose relative curvatures are A (rolling) and B = r·A (lateral). `K` is Hertz's
/// `N = K·δ^{3/2}`; scaling both curvatures by λ scales K by `λ^{−1/2}`, so that c depends on the
/// ratio alone.
#[derive(Debug, Clone, PartialEq)]
pub struct StripStiffness {
    ln_c: Vec<f64>,
}

/// The range of `ln r` of [`StripStiffness`]: r from [`MIN_CURVATURE_RATIO`] to 1e4.
const LN_R_MAX: f64 = 9.210_340_371_976_184;
const STRIP_NODES: usize = 241;

impl StripStiffness {
    /// The table from `k(r)`, Hertz's K for the curvatures (1, r) of the material
    /// (`creep::hertz` gives it: `k(r) = 1/δ1^{3/2}` with δ1 the approach under 1 N).
    pub fn new(mut k: impl FnMut(f64) -> Result<f64, String>) -> Result<Self, ContactError> {
        let ln_min = MIN_CURVATURE_RATIO.ln();
        let ln_c = (0..STRIP_NODES)
            .map(|i| {
                let lr = ln_min + (LN_R_MAX - ln_min) * i as f64 / (STRIP_NODES - 1) as f64;
                let r = lr.exp();
                let kk = k(r).map_err(|message| ContactError::Profile {
                    key: "creep",
                    message,
                })?;
                Ok((0.75 * kk * r.sqrt()).ln())
            })
            .collect::<Result<Vec<_>, ContactError>>()?;
        Ok(Self { ln_c })
    }

    /// `c` for the relative curvatures `a` (rolling) and `b` (lateral), 1/m, N/m².
    pub fn at(&self, a: f64, b: f64) -> f64 {
        let ln_min = MIN_CURVATURE_RATIO.ln();
        let lr = (b / a).max(MIN_CURVATURE_RATIO).ln().min(LN_R_MAX);
        let t = (lr - ln_min) / (LN_R_MAX - ln_min) * (STRIP_NODES - 1) as f64;
        let i = (t.floor() as usize).min(STRIP_NODES - 2);
        let f = t - i as f64;
        (self.ln_c[i] * (1.0 - f) + self.ln_c[i + 1] * f).exp()
    }
}

/// One contact patch of a wheel.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Patch {
    /// The load-weighted S on the wheel profile (UIC 519 frame, from the tape circle), m.
    pub wheel_position_m: f64,
    /// s of that point on the rail profile (its local inclined frame, from its top), m.
    pub rail_position_m: f64,
    /// The contact there: rolling radius, lateral and longitudinal position, the load-weighted
    /// contact angle, and the curvatures for Hertz (B no smaller than
    /// [`MIN_CURVATURE_RATIO`]·A).
    pub contact: WheelContact,
    /// Normal load, N.
    pub normal_force_n: f64,
    /// The largest vertical interpenetration in the patch (after the reduction factor), m.
    pub interpenetration_m: f64,
    /// Extent across the wheel, m.
    pub width_m: f64,
}

/// The patches of one wheel, ordered along the wheel (S ascending: flange first).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelPatches {
    n: usize,
    patches: [Option<Patch>; MAX_PATCHES],
}

impl WheelPatches {
    /// The patches.
    pub fn iter(&self) -> impl Iterator<Item = &Patch> {
        self.patches[..self.n].iter().flatten()
    }

    /// Number of patches.
    pub fn len(&self) -> usize {
        self.n
    }

    /// No patch: the wheel is off its rail.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// The total normal load, N.
    pub fn normal_force_n(&self) -> f64 {
        self.iter().map(|p| p.normal_force_n).sum()
    }
}

/// Elastic contact of a profile wheelset: its rigid geometry, the reference of the centre
/// height, the strip stiffness and the penetration reduction factor.
#[derive(Debug, Clone)]
pub struct ElasticProfileContact {
    wheelset: ProfileWheelset,
    /// Raw centre height of the rigid centred contact, m (`z = 0` of a pose).
    z_centre: f64,
    stiffness: StripStiffness,
    reduction: f64,
    /// Each wheel (left, right) at the integration points `k·INTEGRATION_STEP_M`: `(S, z_w,
    /// dz_w/dS, curvature)`.
    fine: [Vec<[f64; 4]>; 2],
}

/// The integrals of a patch over S: load, first moment, load-weighted angle.
#[derive(Debug, Clone, Copy, Default)]
struct Integral {
    load: f64,
    moment: f64,
    angle: f64,
}

/// A local minimum of the gap below the surface: its sample, its refined S and depth.
#[derive(Debug, Clone, Copy)]
struct Minimum {
    sample: usize,
    s: f64,
    depth: f64,
}

/// A piece of wheel that is one patch: from S to S, and its deepest minimum's depth.
#[derive(Debug, Clone, Copy)]
struct Piece {
    from: f64,
    to: f64,
    peak: f64,
}

/// A sample within this of penetrating is examined, m: its refined minimum may lie below the
/// surface while the sample does not (by at most `g''·h²/8`, 1e-6 m for a 5 mm relative radius
/// at the 0.2 mm scan step).
const CANDIDATE_MARGIN_M: f64 = 2e-6;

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
        let fine = [1.0, -1.0].map(|sigma| {
            let wheel = &wheelset.side(sigma).wheel;
            let (a, b) = wheel.range();
            let first = (a / INTEGRATION_STEP_M).ceil() as i64;
            let last = (b / INTEGRATION_STEP_M).floor() as i64;
            (first..=last)
                .filter_map(|k| {
                    let s = k as f64 * INTEGRATION_STEP_M;
                    wheel.eval(s).map(|(z, d, c)| [s, z, d, c])
                })
                .collect()
        });
        Ok(Self {
            z_centre: centre.centre_height_m,
            wheelset,
            stiffness,
            reduction,
            fine,
        })
    }

    /// The rigid geometry.
    pub fn wheelset(&self) -> &ProfileWheelset {
        &self.wheelset
    }

    /// The raw centre height of the rigid centred contact, m (a pose's `z = 0`).
    pub fn centre_height_m(&self) -> f64 {
        self.z_centre
    }

    /// The patches of wheel `sigma` (+1 left, −1 right) at `pose`; `gaps` is scratch, reused
    /// across calls. An interpenetration that reaches the end of a profile is an error: the
    /// contact would lie beyond what the profiles describe.
    pub fn wheel(
        &self,
        sigma: f64,
        pose: &WheelsetPose,
        gaps: &mut Vec<f64>,
    ) -> Result<WheelPatches, ContactError> {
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
        let ws = &self.wheelset;
        let (sp, cp) = pose.roll_rad.sin_cos();
        let z = pose.z_m + self.z_centre;
        let _ = ws.scan(sigma, pose.y_m, sp, cp, gaps);
        let minima = self.minima(sigma, pose, z, gaps);
        let pieces = self
            .pieces(sigma, pose, z, &minima, gaps)
            .map_err(outside)?;
        let mut out = WheelPatches {
            n: 0,
            patches: [None; MAX_PATCHES],
        };
        for piece in pieces {
            let Some(int) = self.integrate(sigma, pose, z, piece.from, piece.to) else {
                return Err(outside("a contact point lies beyond the rail profile"));
            };
            if int.load <= 0.0 {
                continue;
            }
            let s = int.moment / int.load;
            let Some((mut contact, rail_position_m)) = self.contact_at(sigma, pose, s) else {
                return Err(outside("a contact point lies beyond the rail profile"));
            };
            contact.contact_angle_rad = int.angle / int.load;
            contact.longitudinal_position_m = -sigma
                * pose.yaw_rad
                * (contact.lateral_position_m
                    - contact.rolling_radius_m * contact.contact_angle_rad.tan());
            out.patches[out.n] = Some(Patch {
                wheel_position_m: s,
                rail_position_m,
                contact,
                normal_force_n: int.load,
                interpenetration_m: piece.peak * self.reduction,
                width_m: piece.to - piece.from,
            });
            out.n += 1;
        }
        Ok(out)
    }

    /// The pieces of wheel that are patches: each interpenetration region from zero to zero,
    /// cut at the valleys between its minima that lie more than [`VALLEY_M`] below the shallower
    /// of the two; beyond [`MAX_PATCHES`] the cuts at the highest valleys are undone.
    fn pieces(
        &self,
        sigma: f64,
        pose: &WheelsetPose,
        z: f64,
        minima: &[Minimum],
        gaps: &[f64],
    ) -> Result<Vec<Piece>, &'static str> {
        let mut pieces: Vec<Piece> = Vec::new();
        // The gap at each cut, for undoing the highest ones.
        let mut cut_gaps: Vec<f64> = Vec::new();
        for (i, m) in minima.iter().enumerate() {
            if i > 0 {
                let prev = &minima[i - 1];
                let (sv, gv) = self.valley(sigma, pose, prev.sample, m.sample, gaps);
                let hv = -(gv + z);
                if hv > 0.0 {
                    let last = pieces.len() - 1;
                    if prev.depth.min(m.depth) - hv > VALLEY_M {
                        pieces[last].to = sv;
                        cut_gaps.push(gv);
                        pieces.push(Piece {
                            from: sv,
                            to: f64::NAN,
                            peak: m.depth,
                        });
                    } else {
                        pieces[last].peak = pieces[last].peak.max(m.depth);
                    }
                    continue;
                }
                let last = pieces.len() - 1;
                pieces[last].to = self.zero(sigma, pose, z, prev.s, 1.0, gaps)?;
                cut_gaps.push(f64::INFINITY);
            }
            let from = self.zero(sigma, pose, z, m.s, -1.0, gaps)?;
            pieces.push(Piece {
                from,
                to: f64::NAN,
                peak: m.depth,
            });
        }
        if let (Some(last), Some(m)) = (pieces.last_mut(), minima.last()) {
            last.to = self.zero(sigma, pose, z, m.s, 1.0, gaps)?;
        }
        // Undo the cuts at the highest valleys (never a dry gap) beyond MAX_PATCHES.
        while pieces.len() > MAX_PATCHES {
            let i = (0..cut_gaps.len())
                .min_by(|&a, &b| cut_gaps[a].total_cmp(&cut_gaps[b]).then(a.cmp(&b)))
                .unwrap_or(0);
            let next = pieces.remove(i + 1);
            pieces[i].to = next.to;
            pieces[i].peak = pieces[i].peak.max(next.peak);
            cut_gaps.remove(i);
        }
        Ok(pieces)
    }

    /// The local minima of the gap below the surface, refined (Newton on the gap's slope), in
    /// order along the wheel: the samples that are local minima within [`CANDIDATE_MARGIN_M`] of
    /// the surface, their refined minima kept where they lie below it.
    fn minima(&self, sigma: f64, pose: &WheelsetPose, z: f64, gaps: &[f64]) -> Vec<Minimum> {
        let (sp, cp) = pose.roll_rad.sin_cos();
        let n = gaps.len();
        let mut out = Vec::new();
        for k in 1..n.saturating_sub(1) {
            let (a, g, b) = (gaps[k - 1], gaps[k], gaps[k + 1]);
            if g == f64::MAX || a == f64::MAX || b == f64::MAX || !(g <= a && g < b) {
                continue;
            }
            if -(g + z) <= -CANDIDATE_MARGIN_M {
                continue;
            }
            let (s, gap) = self.wheelset.refine(sigma, pose.y_m, sp, cp, k, [a, g, b]);
            let depth = -(gap + z);
            if depth > 0.0 {
                out.push(Minimum {
                    sample: k,
                    s,
                    depth,
                });
            }
        }
        out
    }

    /// The highest gap between the samples `a` and `b` (local minima): `(S, gap)` of its refined
    /// maximum (Newton on the gap's slope from the highest sample's parabola vertex).
    fn valley(
        &self,
        sigma: f64,
        pose: &WheelsetPose,
        a: usize,
        b: usize,
        gaps: &[f64],
    ) -> (f64, f64) {
        let ws = &self.wheelset;
        let side = ws.side(sigma);
        let k = (a + 1..b)
            .max_by(|&i, &j| gaps[i].total_cmp(&gaps[j]))
            .unwrap_or(a);
        if k == a || k + 1 >= gaps.len() {
            return (side.samples[k].0, gaps[k]);
        }
        let (lo, sk, hi) = (
            side.samples[k - 1].0,
            side.samples[k].0,
            side.samples[k + 1].0,
        );
        let (g0, g1, g2) = (gaps[k - 1], gaps[k], gaps[k + 1]);
        let (p, q) = ((sk - lo) * (g1 - g2), (sk - hi) * (g1 - g0));
        let mut s = if p != q {
            let v = sk - 0.5 * ((sk - lo) * p - (sk - hi) * q) / (p - q);
            if v > lo && v < hi { v } else { sk }
        } else {
            sk
        };
        let (sp, cp) = pose.roll_rad.sin_cos();
        for _ in 0..12 {
            let Some((_, d1, d2)) = ws.gap_derivatives(sigma, pose.y_m, sp, cp, s) else {
                break;
            };
            if d2 >= 0.0 || d2.is_nan() {
                break;
            }
            let next = s - d1 / d2;
            if !(next > lo && next < hi) {
                break;
            }
            let step = (next - s).abs();
            s = next;
            if step < 1e-13 {
                break;
            }
        }
        let g = side
            .wheel
            .height(s)
            .and_then(|zw| ws.gap_at(sigma, pose.y_m, sp, cp, s, zw))
            .unwrap_or(g1);
        (s, g.max(g1))
    }

    /// The edge of the interpenetration that holds the wet point `s` (a refined minimum) toward
    /// `dir` (−1: smaller S): the zero of h between the last wet point and the first dry sample,
    /// by the Illinois method to 1e-10 m. An error where the wet region reaches the end of the
    /// profiles' overlap.
    fn zero(
        &self,
        sigma: f64,
        pose: &WheelsetPose,
        z: f64,
        s: f64,
        dir: f64,
        gaps: &[f64],
    ) -> Result<f64, &'static str> {
        const EDGE: &str = "the wheel sinks into its rail at the end of a profile";
        let ws = &self.wheelset;
        let side = ws.side(sigma);
        let (sp, cp) = pose.roll_rad.sin_cos();
        let n = gaps.len();
        let h = |s: f64| {
            side.wheel
                .height(s)
                .and_then(|zw| ws.gap_at(sigma, pose.y_m, sp, cp, s, zw))
                .map(|g| -(g + z))
        };
        // From the first sample beyond s toward dir, outward to the first dry sample.
        let below = ((s - side.samples[0].0) / SCAN_STEP_M).floor().max(0.0) as usize;
        let mut k = if dir < 0.0 {
            below.min(n - 1)
        } else {
            (below + 1).min(n - 1)
        };
        while (side.samples[k].0 - s) * dir <= 0.0 {
            if (dir < 0.0 && k == 0) || (dir > 0.0 && k + 1 == n) {
                return Err(EDGE);
            }
            k = if dir < 0.0 { k - 1 } else { k + 1 };
        }
        let mut wet = s;
        loop {
            if gaps[k] == f64::MAX {
                return Err(EDGE);
            }
            if -(gaps[k] + z) <= 0.0 {
                break;
            }
            wet = side.samples[k].0;
            if (dir < 0.0 && k == 0) || (dir > 0.0 && k + 1 == n) {
                return Err(EDGE);
            }
            k = if dir < 0.0 { k - 1 } else { k + 1 };
        }
        let (mut a, mut b) = (wet, side.samples[k].0);
        let (mut fa, mut fb) = (h(a).ok_or(EDGE)?, h(b).ok_or(EDGE)?);
        let mut last = 0i8;
        for _ in 0..60 {
            if (b - a).abs() < 1e-10 {
                break;
            }
            let m = if fa != fb {
                a - fa * (b - a) / (fb - fa)
            } else {
                0.5 * (a + b)
            };
            let m = if (m - a) * (m - b) < 0.0 {
                m
            } else {
                0.5 * (a + b)
            };
            let fm = h(m).ok_or(EDGE)?;
            if fm > 0.0 {
                (a, fa) = (m, fm);
                if last == -1 {
                    fb *= 0.5;
                }
                last = -1;
            } else {
                (b, fb) = (m, fm);
                if last == 1 {
                    fa *= 0.5;
                }
                last = 1;
            }
        }
        Ok(if fa.abs() < fb.abs() { a } else { b })
    }

    /// The load, moment and weighted angle of the piece of wheel from S = `s0` to `s1`, by the
    /// trapezoid on the points `k·`[`INTEGRATION_STEP_M`] inside it and its two ends, or, for a
    /// piece narrower than [`NARROW_M`], on [`NARROW_POINTS`] equal intervals, blended
    /// smoothly between the two over widths from 3/4 to 5/4 of [`NARROW_M`].
    fn integrate(
        &self,
        sigma: f64,
        pose: &WheelsetPose,
        z: f64,
        s0: f64,
        s1: f64,
    ) -> Option<Integral> {
        let width = s1 - s0;
        let t = ((width / NARROW_M - 0.75) / 0.5).clamp(0.0, 1.0);
        let blend = t * t * (3.0 - 2.0 * t);
        let fixed = if blend > 0.0 {
            let side = self.wheelset.side(sigma);
            let end = |s: f64| side.wheel.eval(s).map(|(z, d, c)| [s, z, d, c]);
            let fine = &self.fine[usize::from(sigma < 0.0)];
            let first = fine.partition_point(|p| p[0] <= s0);
            let last = fine.partition_point(|p| p[0] < s1);
            let inner = fine[first..last].iter().copied();
            self.trapezoid(
                sigma,
                pose,
                z,
                std::iter::once(end(s0)?)
                    .chain(inner)
                    .chain(std::iter::once(end(s1)?)),
            )?
        } else {
            Integral::default()
        };
        let uniform = if blend < 1.0 {
            let side = self.wheelset.side(sigma);
            let points = (0..=NARROW_POINTS)
                .map(|i| {
                    let s = s0 + width * i as f64 / NARROW_POINTS as f64;
                    side.wheel.eval(s).map(|(z, d, c)| [s, z, d, c])
                })
                .collect::<Option<Vec<_>>>()?;
            self.trapezoid(sigma, pose, z, points.into_iter())?
        } else {
            Integral::default()
        };
        let mix = |a: f64, b: f64| blend * a + (1.0 - blend) * b;
        Some(Integral {
            load: mix(fixed.load, uniform.load),
            moment: mix(fixed.moment, uniform.moment),
            angle: mix(fixed.angle, uniform.angle),
        })
    }

    /// The trapezoid of the load density, its moment and its weighted angle over the wheel
    /// points `points` (`[S, z_w, dz_w/dS, curvature]`, ascending in S).
    fn trapezoid(
        &self,
        sigma: f64,
        pose: &WheelsetPose,
        z: f64,
        points: impl Iterator<Item = [f64; 4]>,
    ) -> Option<Integral> {
        let ws = &self.wheelset;
        let side = ws.side(sigma);
        let (sp, cp) = pose.roll_rad.sin_cos();
        let mut int = Integral::default();
        let mut prev: Option<(f64, f64, f64)> = None;
        for [s, zw, dzw, kw] in points {
            // The gap as `gap_at` has it, with the rail's slope and curvature from one
            // evaluation.
            let (lateral, bz) = (ws.e_w + s, zw - side.r0);
            let u = (sigma * pose.y_m - side.y_rail) + lateral * cp - sigma * bz * sp;
            let (zr, dzr, kr) = side.rail.eval(u)?;
            let g = sigma * lateral * sp + bz * cp - (zr - ws.r_ref);
            let hv = (-(g + z) * self.reduction).max(0.0);
            let (w, angle) = if hv > 0.0 {
                let a_rel = 0.5 * dzw.atan().cos() / (side.r0 - zw);
                let b_rel = 0.5 * (kw - kr);
                (self.stiffness.at(a_rel, b_rel) * hv, dzr.atan())
            } else {
                (0.0, 0.0)
            };
            if let Some((s_prev, w_prev, angle_prev)) = prev {
                let ds = s - s_prev;
                int.load += 0.5 * (w + w_prev) * ds;
                int.moment += 0.5 * (w * s + w_prev * s_prev) * ds;
                int.angle += 0.5 * (w * angle + w_prev * angle_prev) * ds;
            }
            prev = Some((s, w, angle));
        }
        Some(int)
    }

    /// The contact at wheel coordinate `s` of wheel `sigma` at `pose` (contact angle there,
    /// curvatures with B raised to [`MIN_CURVATURE_RATIO`]·A where it is smaller), and its rail
    /// coordinate.
    fn contact_at(&self, sigma: f64, pose: &WheelsetPose, s: f64) -> Option<(WheelContact, f64)> {
        let ws = &self.wheelset;
        let side = ws.side(sigma);
        let (zw, dzw, kw) = side.wheel.eval(s)?;
        let (sp, cp) = pose.roll_rad.sin_cos();
        let (by, bz) = (sigma * (ws.e_w + s), -side.r0 + zw);
        let local = sigma * (pose.y_m + by * cp - bz * sp) - side.y_rail;
        let (_, dzr, kr) = side.rail.eval(local)?;
        let r = side.r0 - zw;
        let wheel_rolling = dzw.atan().cos() / r;
        // 2B ≥ MIN_CURVATURE_RATIO·2A: the rail's lateral curvature raised where needed.
        let rail_lateral = (-kr).max(MIN_CURVATURE_RATIO * wheel_rolling - kw);
        Some((
            WheelContact {
                rolling_radius_m: r,
                lateral_position_m: ws.e_w + s,
                contact_angle_rad: dzr.atan(),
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
mod tests_support {
    use super::*;
    use crate::profile::track::{centred_offset, s1002_profile, uic60_profile};

    /// Steel (E = 2.1e11 Pa, ν = 0.28): Hertz's K(1, r) from the approach under 1 N.
    pub fn steel() -> StripStiffness {
        StripStiffness::new(|r| {
            crate::creep::hertz(1.0, r, 1.0, 2.1e11, 0.28)
                .map(|h| h.approach_m.powf(-1.5))
                .map_err(|e| e.to_string())
        })
        .unwrap()
    }

    pub fn s1002_on_60e1_1_40() -> ElasticProfileContact {
        let rail = uic60_profile((1.0f64 / 40.0).atan()).unwrap();
        let off = centred_offset(&rail, 1.435, 1.360).unwrap();
        let ws = ProfileWheelset::new(s1002_profile().unwrap(), rail, 0.45, 1.360, off);
        ElasticProfileContact::new(ws, steel(), 1.0).unwrap()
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
        let wheel: Vec<(f64, f64)> = (-600..=600)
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
            Profile::new(&wheel).unwrap(),
            Profile::new(&rail).unwrap(),
            r0,
            2.0 * (e0 - 0.070),
            -rp * s,
        );
        let e = ElasticProfileContact::new(ws, steel(), 1.0).unwrap();
        let mut gaps = Vec::new();
        for dv in [2e-5, 6e-5, 1.2e-4] {
            let pose = WheelsetPose {
                y_m: 0.0,
                z_m: -dv,
                roll_rad: 0.0,
                yaw_rad: 0.0,
            };
            let p = e.wheel(1.0, &pose, &mut gaps).unwrap();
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
        let mut gaps = Vec::new();
        for y in [2e-3, 3e-3, -4e-3, 5.5e-3] {
            let rigid = e.wheelset().row(y).unwrap();
            let pose = WheelsetPose {
                y_m: y,
                z_m: rigid.centre_height_m - e.centre_height_m() - 1e-8,
                roll_rad: rigid.roll_rad,
                yaw_rad: 0.0,
            };
            for (sigma, w) in [(1.0, &rigid.left), (-1.0, &rigid.right)] {
                let p = e.wheel(sigma, &pose, &mut gaps).unwrap();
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
                // The peak over the integration points, at most the depth of the minimum.
                assert!(main.interpenetration_m <= 1e-8 + 1e-15 && main.interpenetration_m > 5e-9);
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
        let mut gaps = Vec::new();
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
                let p = e.wheel(1.0, &pose, &mut gaps).unwrap();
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
