//! The contact table of a [`ProfileWheelset`] over the lateral shift: rows solved at the
//! requested shifts, the jumps of the contact point between them located, and each stretch
//! between two jumps interpolated by its own cubic splines — a [`ContactGeometry`] whose values
//! step where the contact point jumps (docs/model.md §11).

use super::wheelset::ProfileWheelset;
use crate::contact::{
    ContactCurvatures, ContactError, ContactGeometry, WheelContact, WheelsetContact, check_input,
};
use crate::invalid::InvalidInput;
use crate::numerics::spline::CubicSpline;

/// A contact table over the shift: rows solved at the requested shifts, the jumps of the contact
/// point between them located by bisection, and each stretch between two jumps interpolated by
/// its own cubic splines. A [`ContactGeometry`] whose values step where the contact point jumps:
/// nothing is interpolated across a jump.
#[derive(Debug, Clone)]
pub struct ContactTable {
    ys: Vec<f64>,
    segments: Vec<Segment>,
    two_point: Vec<(bool, bool)>,
    jumps: Vec<ContactJump>,
    z_centre: f64,
    /// The wheels' flank angles (left, right), rad, where both profiles have a flange.
    flank_angles: Option<[f64; 2]>,
}

/// The table between two jumps (or a table end and a jump).
#[derive(Debug, Clone)]
struct Segment {
    /// First and last shift, m.
    lo: f64,
    hi: f64,
    columns: Columns,
}

/// A segment's values: one spline per column, or the row itself for a segment of one row.
#[derive(Debug, Clone)]
enum Columns {
    Splines(Vec<CubicSpline>),
    Row([f64; COLUMNS]),
}

impl Segment {
    fn value(&self, j: usize, y: f64) -> f64 {
        match &self.columns {
            Columns::Splines(c) => c[j].value(y.clamp(self.lo, self.hi)).unwrap_or(f64::NAN),
            Columns::Row(row) => row[j],
        }
    }

    /// Every column at `y`: the splines share their knots, so the interval is found once.
    fn values(&self, y: f64) -> [f64; COLUMNS] {
        match &self.columns {
            Columns::Splines(c) => {
                let y = y.clamp(self.lo, self.hi);
                match c.first().and_then(|s| s.interval(y)) {
                    // A loop, not `array::from_fn`, whose closure the compiler does not
                    // always inline here (docs/PERFORMANCE.md).
                    Some(i) => {
                        let mut v = [0.0; COLUMNS];
                        for (x, s) in v.iter_mut().zip(c) {
                            *x = s.value_in(i, y);
                        }
                        v
                    }
                    None => [f64::NAN; COLUMNS],
                }
            }
            Columns::Row(row) => *row,
        }
    }

    /// Columns 0 and 1 (roll, height) of [`Segment::values`], the same numbers. Its own
    /// function: [`Segment::some`] with `[0, 1]` costs the time domain more (docs/PERFORMANCE.md).
    fn roll_and_height(&self, y: f64) -> (f64, f64) {
        match &self.columns {
            Columns::Splines(c) => {
                let y = y.clamp(self.lo, self.hi);
                match c.first().and_then(|s| s.interval(y)) {
                    Some(i) => (c[0].value_in(i, y), c[1].value_in(i, y)),
                    None => (f64::NAN, f64::NAN),
                }
            }
            Columns::Row(row) => (row[0], row[1]),
        }
    }

    /// Columns `which` of [`Segment::values`], the same numbers.
    fn some<const K: usize>(&self, y: f64, which: [usize; K]) -> [f64; K] {
        match &self.columns {
            Columns::Splines(c) => {
                let y = y.clamp(self.lo, self.hi);
                match c.first().and_then(|s| s.interval(y)) {
                    Some(i) => which.map(|j| c[j].value_in(i, y)),
                    None => [f64::NAN; K],
                }
            }
            Columns::Row(row) => which.map(|j| row[j]),
        }
    }
}

const COLUMNS: usize = 14;

/// Two table rows between which a contact point moves more than this many times the shift are
/// examined for a jump. On a tread the contact moves by `R/(R − R')` times the shift (≈2 for the
/// paper's pair, up to ≈10 for close conformity); faster, it is either a jump or a fast roll-over
/// (seen up to ≈30 on the field side of S1002 on a vertical rail), which halving tells apart: a
/// continuous move keeps its rate in the halves, a jump doubles it in the half that holds it.
pub const JUMP_RATE: f64 = 10.0;

/// The smallest move of a contact point that is reported as a jump, m: 0.1 mm across a bracket of
/// [`JUMP_LOCATION_M`], a rate of 100, three times the fastest roll-over seen.
pub const JUMP_M: f64 = 1e-4;

/// A jump is located to a bracket of this width, m: 1 µm, a fiftieth of the default table step
/// (0.05 mm) and a thousandth of the smallest EN 15302 amplitude (1 mm). Each halving of the
/// bracket costs a roll solve; 0.1 µm would add three per jump for nothing a user of the table
/// can see.
pub const JUMP_LOCATION_M: f64 = 1e-6;

/// A jump of one wheel's contact point, located between two shifts at most
/// [`JUMP_LOCATION_M`] apart.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactJump {
    /// `"left"` or `"right"`.
    pub wheel: &'static str,
    /// Last shift on the contact before the jump, m.
    pub y_from_m: f64,
    /// First shift on the contact after it, m.
    pub y_to_m: f64,
    /// Lateral contact position (from the wheelset centre) before, m.
    pub position_from_m: f64,
    /// And after, m.
    pub position_to_m: f64,
}

/// One solved row of the table.
#[derive(Debug, Clone, Copy)]
struct Node {
    y: f64,
    row: [f64; COLUMNS],
    samples: (usize, usize),
    two_point: (bool, bool),
}

impl Node {
    fn roll(&self) -> f64 {
        self.row[0]
    }
    /// Lateral contact positions (left, right), m.
    fn positions(&self) -> (f64, f64) {
        (self.row[3], self.row[9])
    }
}

/// Builds a table's rows: the solver with its scratch.
struct Tabulator<'a> {
    wheelset: &'a ProfileWheelset,
    gaps: Vec<f64>,
}

impl Tabulator<'_> {
    fn node(&mut self, y: f64, guess: f64, hints: &[(usize, usize)]) -> Result<Node, ContactError> {
        let ((c, tl, tr), samples) = self
            .wheelset
            .contact_tracked(y, guess, hints, &mut self.gaps)
            .ok_or(ContactError::OutsideDomain {
                y_m: y,
                yaw_rad: 0.0,
                reason: "no contact inside both profiles' ranges at this shift (the profiles do not \
                         touch, or the touch lies at a profile's end)",
            })?;
        let k = |w: &WheelContact| {
            w.curvatures.unwrap_or(ContactCurvatures {
                wheel_rolling_per_m: 0.0,
                wheel_lateral_per_m: 0.0,
                rail_rolling_per_m: 0.0,
                rail_lateral_per_m: 0.0,
            })
        };
        let (kl, kr) = (k(&c.left), k(&c.right));
        Ok(Node {
            y,
            row: [
                c.roll_rad,
                c.centre_height_m,
                c.left.rolling_radius_m,
                c.left.lateral_position_m,
                c.left.contact_angle_rad,
                kl.wheel_rolling_per_m,
                kl.wheel_lateral_per_m,
                kl.rail_lateral_per_m,
                c.right.rolling_radius_m,
                c.right.lateral_position_m,
                c.right.contact_angle_rad,
                kr.wheel_rolling_per_m,
                kr.wheel_lateral_per_m,
                kr.rail_lateral_per_m,
            ],
            samples,
            two_point: (tl, tr),
        })
    }

    /// The wheel whose contact moves more from `a` to `b` (0 left, 1 right) and by how much, m.
    fn moved(a: &Node, b: &Node) -> (usize, f64) {
        let (pa, pb) = (a.positions(), b.positions());
        let (dl, dr) = ((pb.0 - pa.0).abs(), (pb.1 - pa.1).abs());
        if dl >= dr { (0, dl) } else { (1, dr) }
    }

    /// Pushes onto `out`, in order, rows strictly between `a` and `b` (computed, not
    /// interpolated) that bound the jumps of a contact point between them, each to
    /// [`JUMP_LOCATION_M`]; `cuts` gets the index of the first row after each jump. Examined are
    /// rows between which a contact point moves faster than [`JUMP_RATE`] times the shift (at the
    /// table's own step, `parent_rate` `None`) or, inside such an interval, faster than 1.5 times
    /// the enclosing interval's rate (a jump's half doubles it; a continuous move's halves keep
    /// it) or than 100 (no roll-over is that fast). The jump is first sought as the shift where
    /// the two touches are equally deep (walks only, [`ProfileWheelset::branch_crossing`]), its
    /// bracket checked by whole-wheel scans; failing that (a fast roll-over, or a third touch in
    /// between), the interval is halved. Two jumps of equal size inside one table step split a
    /// halved interval evenly and are not resolved.
    #[allow(clippy::too_many_arguments)]
    fn locate_jumps(
        &mut self,
        a: &Node,
        b: &Node,
        parent_rate: Option<f64>,
        out: &mut Vec<Node>,
        cuts: &mut Vec<usize>,
        jumps: &mut Vec<ContactJump>,
        depth: usize,
    ) -> Result<(), ContactError> {
        let (wheel, moved) = Self::moved(a, b);
        let rate = moved / (b.y - a.y);
        let examine = moved > JUMP_M
            && match parent_rate {
                None => rate > JUMP_RATE,
                Some(p) => rate > 1.5 * p || rate > JUMP_M / JUMP_LOCATION_M,
            };
        if !examine || depth > 40 {
            return Ok(());
        }
        let sub = Some(rate);
        let at = |n: &Node| {
            if wheel == 0 {
                n.positions().0
            } else {
                n.positions().1
            }
        };
        if b.y - a.y <= JUMP_LOCATION_M {
            cuts.push(out.len());
            jumps.push(ContactJump {
                wheel: if wheel == 0 { "left" } else { "right" },
                y_from_m: a.y,
                y_to_m: b.y,
                position_from_m: at(a),
                position_to_m: at(b),
            });
            return Ok(());
        }
        let sample = |n: &Node| if wheel == 0 { n.samples.0 } else { n.samples.1 };
        let seeds = [a.samples, b.samples];
        let guess = |y: f64| a.roll() + (b.roll() - a.roll()) * (y - a.y) / (b.y - a.y);
        let crossing = self.wheelset.branch_crossing(
            if wheel == 0 { 1.0 } else { -1.0 },
            (a.y, a.roll(), a.samples),
            (b.y, b.roll(), b.samples),
            &mut self.gaps,
        );
        if let Some((y0, k0, y1, k1)) = crossing {
            let lo = if y0 > a.y {
                self.node(y0, guess(y0), &seeds)?
            } else {
                *a
            };
            let hi = if y1 < b.y {
                self.node(y1, guess(y1), &seeds)?
            } else {
                *b
            };
            if sample(&lo) == k0 && sample(&hi) == k1 {
                if lo.y > a.y {
                    self.locate_jumps(a, &lo, sub, out, cuts, jumps, depth + 1)?;
                    out.push(lo);
                }
                self.locate_jumps(&lo, &hi, sub, out, cuts, jumps, depth + 1)?;
                if hi.y < b.y {
                    out.push(hi);
                    self.locate_jumps(&hi, b, sub, out, cuts, jumps, depth + 1)?;
                }
                return Ok(());
            }
        }
        let y = 0.5 * (a.y + b.y);
        let mid = self.node(y, guess(y), &seeds)?;
        self.locate_jumps(a, &mid, sub, out, cuts, jumps, depth + 1)?;
        out.push(mid);
        self.locate_jumps(&mid, b, sub, out, cuts, jumps, depth + 1)
    }
}

impl ContactTable {
    /// Tabulates `wheelset` at `ys` (ascending, at least 3 shifts, spanning 0).
    pub fn new(wheelset: &ProfileWheelset, ys: &[f64]) -> Result<Self, ContactError> {
        if ys.len() < 3
            || ys
                .windows(2)
                .any(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater))
        {
            return Err(ContactError::InvalidParameter(InvalidInput::new(
                "contact table",
                ys.len() as f64,
                "needs at least 3 ascending shifts",
            )));
        }
        let mut tab = Tabulator {
            wheelset,
            gaps: Vec::new(),
        };
        // The roll extrapolated linearly from the two previous shifts (from the last one after
        // the first, from none before it); each wheel's contact followed from the last shift's.
        let mut nodes: Vec<Node> = Vec::with_capacity(ys.len());
        for &y in ys {
            let guess = match nodes.as_slice() {
                [.., n0, n1] => n1.roll() + (n1.roll() - n0.roll()) * (y - n1.y) / (n1.y - n0.y),
                [n1] => n1.roll(),
                [] => 0.0,
            };
            let hint = nodes.last().map(|n| n.samples);
            nodes.push(tab.node(y, guess, hint.as_slice())?);
        }
        let two_point = nodes.iter().map(|n| n.two_point).collect();
        // Jumps located between the shifts; the rows bounding them join the table.
        let mut out: Vec<Node> = Vec::with_capacity(nodes.len() + 8);
        let mut cuts = Vec::new();
        let mut jumps = Vec::new();
        out.push(nodes[0]);
        for w in nodes.windows(2) {
            tab.locate_jumps(&w[0], &w[1], None, &mut out, &mut cuts, &mut jumps, 0)?;
            out.push(w[1]);
        }
        jumps.sort_by(|a, b| {
            (a.wheel != "left", a.y_from_m)
                .partial_cmp(&(b.wheel != "left", b.y_from_m))
                .unwrap_or(std::cmp::Ordering::Equal)
        });
        let mut segments = Vec::with_capacity(cuts.len() + 1);
        let mut start = 0;
        for end in cuts.iter().copied().chain([out.len()]) {
            let part = &out[start..end];
            let columns = if part.len() == 1 {
                Columns::Row(part[0].row)
            } else {
                let x: Vec<f64> = part.iter().map(|n| n.y).collect();
                (0..COLUMNS)
                    .map(|j| {
                        let col: Vec<f64> = part.iter().map(|n| n.row[j]).collect();
                        CubicSpline::new(&x, &col).ok_or_else(|| {
                            ContactError::InvalidParameter(InvalidInput::new(
                                "contact table",
                                x.len() as f64,
                                "a stretch between jumps is not ascending in the shift",
                            ))
                        })
                    })
                    .collect::<Result<Vec<_>, _>>()
                    .map(Columns::Splines)?
            };
            segments.push(Segment {
                lo: part[0].y,
                hi: part[part.len() - 1].y,
                columns,
            });
            start = end;
        }
        let mut table = Self {
            ys: ys.to_vec(),
            segments,
            two_point,
            jumps,
            z_centre: 0.0,
            flank_angles: wheelset
                .side(1.0)
                .wheel
                .flank_angle_rad()
                .zip(wheelset.side(-1.0).wheel.flank_angle_rad())
                .map(|(l, r)| [l, r]),
        };
        table.z_centre = table.segment(0.0).map_or(0.0, |s| s.value(1, 0.0));
        Ok(table)
    }

    /// The segment holding y: the last one starting at or before y, or in the ≤ 1 µm bracket
    /// of a jump, the nearer of its two; `None` outside the table.
    fn segment(&self, y: f64) -> Option<&Segment> {
        let (first, last) = (self.segments.first()?, self.segments.last()?);
        if !(y >= first.lo && y <= last.hi) {
            return None;
        }
        let i = self.segments.partition_point(|s| s.lo <= y).max(1) - 1;
        let s = &self.segments[i];
        match self.segments.get(i + 1) {
            Some(next) if y > s.hi && next.lo - y < y - s.hi => Some(next),
            _ => Some(s),
        }
    }

    /// The segment of a pose `(y, yaw)`, or why there is none (a non-finite input, a shift
    /// beyond the table).
    fn segment_at(&self, y: f64, yaw: f64) -> Result<&Segment, ContactError> {
        check_input(y, yaw)?;
        self.segment(y).ok_or(ContactError::OutsideDomain {
            y_m: y,
            yaw_rad: yaw,
            reason: "outside the contact table's range of shifts (contact.profile_table_y_max_m)",
        })
    }

    /// Shifts tabulated, m.
    pub fn shifts(&self) -> &[f64] {
        &self.ys
    }

    /// Jumps of the contact point (left wheel first, each ascending in y), located to
    /// [`JUMP_LOCATION_M`]: the table's values step there.
    pub fn jumps(&self) -> &[ContactJump] {
        &self.jumps
    }

    /// Two-point contact flags (left, right) per tabulated shift.
    pub fn two_point(&self) -> &[(bool, bool)] {
        &self.two_point
    }
}

impl ContactGeometry for ContactTable {
    fn flank_angles_rad(&self) -> Option<[f64; 2]> {
        self.flank_angles
    }

    fn evaluate(&self, y: f64, yaw: f64) -> Result<WheelsetContact, ContactError> {
        let seg = self.segment_at(y, yaw)?;
        let row = seg.values(y);
        let v = |j: usize| row[j];
        let wheel = |o: usize, sigma: f64| {
            let (r, e, d) = (v(o), v(o + 1), v(o + 2));
            WheelContact {
                rolling_radius_m: r,
                lateral_position_m: e,
                contact_angle_rad: d,
                // First order in yaw, as for the cone: X = ∓α·(e − r·tan δ).
                longitudinal_position_m: -sigma * yaw * (e - r * d.tan()),
                curvatures: Some(ContactCurvatures {
                    wheel_rolling_per_m: v(o + 3),
                    wheel_lateral_per_m: v(o + 4),
                    rail_rolling_per_m: 0.0,
                    rail_lateral_per_m: v(o + 5),
                }),
            }
        };
        Ok(WheelsetContact {
            roll_rad: v(0),
            centre_height_m: v(1) - self.z_centre,
            left: wheel(2, 1.0),
            right: wheel(8, -1.0),
        })
    }

    fn roll_and_height(&self, y: f64, yaw: f64) -> Result<(f64, f64), ContactError> {
        let seg = self.segment_at(y, yaw)?;
        // Neither depends on the yaw (the table treats it to first order: it moves the contact
        // points longitudinally alone).
        let (roll, height) = seg.roll_and_height(y);
        Ok((roll, height - self.z_centre))
    }

    fn delta_r_m(&self, y: f64) -> Result<f64, ContactError> {
        // The rolling radii, columns 2 and 8 of `evaluate`'s row.
        let [left, right] = self.segment_at(y, 0.0)?.some(y, [2, 8]);
        Ok(left - right)
    }

    fn name(&self) -> &'static str {
        "profiles"
    }

    fn jumps_m(&self) -> Vec<f64> {
        self.jumps
            .iter()
            .map(|j| 0.5 * (j.y_from_m + j.y_to_m))
            .collect()
    }

    fn range_m(&self) -> Option<f64> {
        let (first, last) = (self.segments.first()?, self.segments.last()?);
        Some((-first.lo).min(last.hi))
    }
}
