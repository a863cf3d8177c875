//! Track irregularities along the distance s: the lateral alignment η(s) of the track's centre
//! line (m, +y to the left), as a natural cubic spline through measured or generated points, so
//! that each wheelset sees η, the track's direction η' and its curvature η'' at its own
//! position; and the cross level c(s) (m, the right rail's height over the left one's: the sign
//! of a left-hand curve's cant), which tilts the track plane under each body at its own station
//! like a local cant; and the gauge g(s) (m, the gauge's excess over the nominal
//! `track.gauge_m`: each rail moved outward by g/2), which the elastic contact on real profiles
//! takes at each wheelset (the rigid contact is built for one gauge and refuses it); and the
//! vertical level v(s) (m, +up: the mean height of the two rails), which each wheelset follows
//! at its own position and which drives the bogie frames' and the car body's bounce and pitch
//! through the primary suspension (`vehicle::vertical`, docs/model.md §13.7).

use crate::invalid::{InvalidInput, quoted};
use crate::numerics::spline::CubicSpline;

/// The lateral alignment of the track.
#[derive(Debug, Clone, PartialEq)]
pub struct LateralAlignment {
    spline: CubicSpline,
    /// `(η, η', η'')` at the first and last point, held beyond them.
    ends: [(f64, f64, f64); 2],
    /// The cross level through the same points, when a file gives one other than zero.
    cross_level: Option<CubicSpline>,
    /// The gauge's excess through the same points, when a file gives one other than zero.
    gauge: Option<CubicSpline>,
    /// The vertical level through the same points, when a file gives one other than zero.
    level: Option<CubicSpline>,
}

/// The largest gauge excess (either sign) accepted, m.
pub const MAX_GAUGE_M: f64 = 0.02;

/// A further irregularity `name` through the alignment's points `s_m`: one value per point,
/// finite and within ±`limit` m (else `rule`); `None` where every value is zero.
fn channel(
    name: &'static str,
    s_m: &[f64],
    values: &[f64],
    limit: f64,
    rule: &'static str,
) -> Result<Option<CubicSpline>, InvalidInput> {
    if values.len() != s_m.len() {
        return Err(InvalidInput::new(
            name,
            values.len(),
            "needs one value per point",
        ));
    }
    if let Some(v) = values.iter().find(|v| !(v.is_finite() && v.abs() <= limit)) {
        return Err(InvalidInput::new(name, *v, rule));
    }
    if values.iter().all(|v| *v == 0.0) {
        return Ok(None);
    }
    CubicSpline::new(s_m, values)
        .map(Some)
        .ok_or_else(|| InvalidInput::new("irregularity", s_m.len(), "cannot be interpolated"))
}

/// The largest alignment error accepted, m.
pub const MAX_ALIGNMENT_M: f64 = 0.05;

impl LateralAlignment {
    /// The alignment through `(s_i, η_i)`, s strictly increasing (m), |η| ≤ 50 mm.
    pub fn new(s_m: &[f64], lateral_m: &[f64]) -> Result<Self, InvalidInput> {
        if s_m.len() < 2 || s_m.len() != lateral_m.len() {
            return Err(InvalidInput::new(
                "irregularity",
                s_m.len(),
                "needs at least two points (s, lateral)",
            ));
        }
        if let Some(v) = lateral_m
            .iter()
            .chain(s_m)
            .find(|v| !v.is_finite())
            .copied()
        {
            return Err(InvalidInput::new("irregularity", v, "must be finite"));
        }
        if let Some(i) = s_m.windows(2).position(|w| w[1] <= w[0]) {
            return Err(InvalidInput::new(
                "irregularity s_m",
                s_m[i + 1],
                "must increase strictly",
            ));
        }
        if let Some(v) = lateral_m.iter().find(|v| v.abs() > MAX_ALIGNMENT_M) {
            return Err(InvalidInput::new(
                "irregularity lateral_m",
                *v,
                "must lie within ±50 mm",
            ));
        }
        let spline = CubicSpline::new(s_m, lateral_m).ok_or_else(|| {
            InvalidInput::new("irregularity", s_m.len(), "cannot be interpolated")
        })?;
        let (a, b) = spline.range();
        let first = spline.eval(a).unwrap_or((lateral_m[0], 0.0, 0.0));
        let last = spline
            .eval(b)
            .unwrap_or((lateral_m[lateral_m.len() - 1], 0.0, 0.0));
        Ok(Self {
            spline,
            ends: [(first.0, 0.0, 0.0), (last.0, 0.0, 0.0)],
            cross_level: None,
            gauge: None,
            level: None,
        })
    }

    /// [`LateralAlignment::new`] with a cross level `c_i` (m, |c| ≤ 50 mm) at the same points.
    pub fn with_cross_level(
        s_m: &[f64],
        lateral_m: &[f64],
        cross_level_m: &[f64],
    ) -> Result<Self, InvalidInput> {
        let mut a = Self::new(s_m, lateral_m)?;
        a.cross_level = channel(
            "irregularity cross_level_m",
            s_m,
            cross_level_m,
            MAX_ALIGNMENT_M,
            "must lie within ±50 mm",
        )?;
        Ok(a)
    }

    /// This alignment with a gauge excess `g_i` (m, |g| ≤ 20 mm; + wider) at its points `s_m`
    /// (the same as it was built on).
    pub fn with_gauge(mut self, s_m: &[f64], gauge_m: &[f64]) -> Result<Self, InvalidInput> {
        self.gauge = channel(
            "irregularity gauge_m",
            s_m,
            gauge_m,
            MAX_GAUGE_M,
            "must lie within ±20 mm",
        )?;
        Ok(self)
    }

    /// This alignment with a vertical level `v_i` (m, |v| ≤ 50 mm; +up) at its points `s_m`
    /// (the same as it was built on).
    pub fn with_level(mut self, s_m: &[f64], level_m: &[f64]) -> Result<Self, InvalidInput> {
        self.level = channel(
            "irregularity vertical_m",
            s_m,
            level_m,
            MAX_ALIGNMENT_M,
            "must lie within ±50 mm",
        )?;
        Ok(self)
    }

    /// Whether the track has a vertical level irregularity.
    pub fn has_level(&self) -> bool {
        self.level.is_some()
    }

    /// `(v m, v' rad, v'' 1/m)`, the vertical level and its first two derivatives along s at
    /// `s_m`; beyond the points the level holds its end value, flat (as the alignment does);
    /// zeros where the track has none.
    pub fn level_at(&self, s_m: f64) -> (f64, f64, f64) {
        let Some(v) = &self.level else {
            return (0.0, 0.0, 0.0);
        };
        let (a, b) = v.range();
        if s_m <= a || s_m >= b {
            return (v.eval(s_m.clamp(a, b)).map_or(0.0, |e| e.0), 0.0, 0.0);
        }
        v.eval(s_m).unwrap_or((0.0, 0.0, 0.0))
    }

    /// Whether the track has a gauge irregularity.
    pub fn has_gauge(&self) -> bool {
        self.gauge.is_some()
    }

    /// The gauge's excess over the nominal at `s`, m (+ wider); beyond the points its end
    /// value.
    pub fn gauge_at(&self, s_m: f64) -> f64 {
        let Some(g) = &self.gauge else {
            return 0.0;
        };
        let (a, b) = g.range();
        g.eval(s_m.clamp(a, b)).map_or(0.0, |v| v.0)
    }

    /// Whether the track has a cross level irregularity.
    pub fn has_cross_level(&self) -> bool {
        self.cross_level.is_some()
    }

    /// The cross level at `s`, m (the right rail's height over the left one's); beyond the
    /// points its end value.
    pub fn cross_level_at(&self, s_m: f64) -> f64 {
        let Some(c) = &self.cross_level else {
            return 0.0;
        };
        let (a, b) = c.range();
        c.eval(s_m.clamp(a, b)).map_or(0.0, |v| v.0)
    }

    /// Reads a CSV with a header naming its columns: `s_m` and `lateral_m` (required),
    /// `cross_level_m`, `gauge_m` and `vertical_m` (optional). `#` lines are comments. Errors
    /// name the line.
    pub fn parse(text: &str) -> Result<Self, String> {
        let mut header: Option<Vec<String>> = None;
        let (mut s, mut y, mut c, mut g, mut level) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for (i, line) in text.lines().enumerate() {
            let n = i + 1;
            let l = line.trim();
            if l.is_empty() || l.starts_with('#') {
                continue;
            }
            let cells: Vec<&str> = l.split(',').map(str::trim).collect();
            let Some(h) = &header else {
                let names: Vec<String> = cells.iter().map(|c| c.to_string()).collect();
                for c in &names {
                    if !["s_m", "lateral_m", "vertical_m", "cross_level_m", "gauge_m"]
                        .contains(&c.as_str())
                    {
                        return Err(format!(
                            "line {n}: unknown column {}; the columns are s_m, lateral_m, cross_level_m, gauge_m and vertical_m",
                            quoted(c)
                        ));
                    }
                }
                if !names.iter().any(|c| c == "s_m") || !names.iter().any(|c| c == "lateral_m") {
                    return Err(format!(
                        "line {n}: the header must name s_m and lateral_m (got {})",
                        quoted(l)
                    ));
                }
                header = Some(names);
                continue;
            };
            if cells.len() != h.len() {
                return Err(format!(
                    "line {n}: {} cells for the header's {} columns",
                    cells.len(),
                    h.len()
                ));
            }
            for (name, cell) in h.iter().zip(&cells) {
                let v: f64 = cell
                    .parse()
                    .ok()
                    .filter(|v: &f64| v.is_finite())
                    .ok_or_else(|| {
                        format!("line {n}: {name} = {} is not a finite number", quoted(cell))
                    })?;
                let limit = match name.as_str() {
                    "s_m" => f64::INFINITY,
                    "gauge_m" => MAX_GAUGE_M,
                    _ => MAX_ALIGNMENT_M,
                };
                if v.abs() > limit {
                    return Err(format!(
                        "line {n}: {name} = {cell} lies outside ±{:.0} mm",
                        limit * 1e3
                    ));
                }
                match name.as_str() {
                    "s_m" => s.push(v),
                    "lateral_m" => y.push(v),
                    "cross_level_m" => c.push(v),
                    "gauge_m" => g.push(v),
                    _ => level.push(v),
                }
            }
        }
        if header.is_none() {
            return Err("no header line (s_m,lateral_m,…)".into());
        }
        let a = if c.is_empty() {
            Self::new(&s, &y)
        } else {
            Self::with_cross_level(&s, &y, &c)
        };
        let mut a = a.map_err(|e| e.to_string())?;
        if !g.is_empty() {
            a = a.with_gauge(&s, &g).map_err(|e| e.to_string())?;
        }
        if !level.is_empty() {
            a = a.with_level(&s, &level).map_err(|e| e.to_string())?;
        }
        Ok(a)
    }

    /// The s range of the points, m.
    pub fn range(&self) -> (f64, f64) {
        self.spline.range()
    }

    /// `(η m, η' rad, η'' 1/m)` at `s`; beyond the points η holds its end value, straight.
    pub fn at(&self, s_m: f64) -> (f64, f64, f64) {
        let (a, b) = self.spline.range();
        if s_m <= a {
            self.ends[0]
        } else if s_m >= b {
            self.ends[1]
        } else {
            self.spline.eval(s_m).unwrap_or(self.ends[1])
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_is_read_by_its_header_and_refuses_what_is_out_of_range() {
        let a = LateralAlignment::parse(
            "# measured\ns_m,lateral_m,gauge_m\n0,0,0\n10,0.001,0\n20,0,0\n",
        )
        .unwrap();
        assert_eq!(a.range(), (0.0, 20.0));
        assert!((a.at(10.0).0 - 0.001).abs() < 1e-15);
        assert_eq!(a.at(-5.0), (0.0, 0.0, 0.0));
        assert!(!a.has_level());
        let v =
            LateralAlignment::parse("s_m,lateral_m,vertical_m\n0,0,0\n1,0,0.002\n2,0,0\n").unwrap();
        assert!(v.has_level());
        assert!((v.level_at(1.0).0 - 0.002).abs() < 1e-15);
        assert_eq!(v.level_at(5.0), (0.0, 0.0, 0.0));
        let e = LateralAlignment::parse("s_m,lateral_m,vertical_m\n0,0,0\n1,0,0.07\n").unwrap_err();
        assert_eq!(e, "line 3: vertical_m = 0.07 lies outside ±50 mm");
        let e = LateralAlignment::parse("s,lateral\n0,0\n").unwrap_err();
        assert!(e.contains("unknown column"), "{e}");
        let e = LateralAlignment::parse("s_m,lateral_m\n0,0\n0,1e-3\n").unwrap_err();
        assert!(e.contains("increase strictly"), "{e}");
        let e = LateralAlignment::parse("s_m,lateral_m\n0,0\n1,x\n").unwrap_err();
        assert!(e.starts_with("line 3:"), "{e}");
    }
}
