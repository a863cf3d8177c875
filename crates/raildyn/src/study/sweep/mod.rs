//! Any analysis over a full grid of typed parameters ([`Sweep`]): each case is the base config
//! with the case's changes applied and validated (no TOML text per case), the model assembled
//! with the contact geometry reused across cases that share it ([`GeometryCache`]), and the
//! requested fields picked out of the result ([`fields::pick`]).
//!
//! Curving cases are warm-started from their neighbour along the last (fastest) parameter, in
//! chains of at most [`WARM_CHAIN`] cases that start at fixed positions of the grid: a case's
//! result depends only on the grid, never on how the cases are split over threads or shards
//! (a split inside a chain recomputes the chain's head). A warm solve that fails is repeated
//! cold.

pub mod fields;
mod grid;

pub use grid::{Grid, MAX_CASES, Parameter, ParameterError, parse_parameter, parse_values};

use crate::analysis::curving::{self, CurvingState};
use crate::config::{Config, ConfigError, Location, Unit};
use crate::contact::conicity::{ConicityMethod, DeltaR, GEOMETRY_RANGE_M};
use crate::model::{GeometryCache, Model};
use crate::vehicle::StabilityModel;
use fields::FieldPath;
use rayon::prelude::*;
use serde_json::Value;
use std::ops::Range;

/// The longest chain of warm starts along the last parameter (cases).
pub const WARM_CHAIN: u64 = 64;

/// The analysis run for each case.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Analysis {
    /// Steady curving (`analysis::curving`).
    Curve,
    /// The critical speed of a linear model over 1–300 m/s.
    Stability(StabilityModel),
    /// The central constants of the contact geometry.
    Contact,
    /// EN 15302 Annex B tan γe of the geometry's Δr over ±10 mm, at 1 … 7 mm.
    Conicity,
}

impl Analysis {
    /// The fields a sweep reports when none are asked for.
    pub fn default_fields(self) -> &'static [&'static str] {
        match self {
            Self::Stability(_) => &[
                "critical_speed_m_s",
                "hunting_frequency_hz",
                "instability",
                "stable_throughout",
                "unstable_from_start",
            ],
            Self::Contact => &[
                "equivalent_conicity",
                "roll_coefficient",
                "wheel_transverse_radius_m",
                "tread_shape",
            ],
            Self::Conicity => &[
                "amplitude_1mm",
                "amplitude_3mm",
                "amplitude_5mm",
                "amplitude_7mm",
            ],
            Self::Curve => &[
                "wheelsets.0.lateral_rel_pure_rolling_outward_m",
                "wheelsets.1.lateral_rel_pure_rolling_outward_m",
                "wheelsets.0.yaw_rad",
                "wheelsets.1.yaw_rad",
                "iterations",
            ],
        }
    }

    /// The name of the analysis as on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Self::Curve => "curve",
            Self::Stability(_) => "stability",
            Self::Contact => "contact",
            Self::Conicity => "conicity",
        }
    }
}

/// Appends `s` as a CSV field (quoted where it holds a comma, a quote or a line end).
fn push_field(line: &mut String, s: &str) {
    if s.contains([',', '"', '\n', '\r']) {
        line.push('"');
        line.push_str(&s.replace('"', "\"\""));
        line.push('"');
    } else {
        line.push_str(s);
    }
}

/// What a field's CSV cells hold (a cell may always be empty: a field the result lacks).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FieldKind {
    /// A number as JSON prints it (finite: JSON has no NaN or infinity).
    Number,
    /// `true` or `false`.
    Bool,
    /// Any text.
    String,
    /// Unknown (the first case had no value): a number, a Boolean or text.
    Any,
}

impl FieldKind {
    /// The kind's name in a shard's `# kinds` line.
    pub fn name(self) -> &'static str {
        match self {
            Self::Number => "number",
            Self::Bool => "bool",
            Self::String => "string",
            Self::Any => "any",
        }
    }

    /// The kind a name stands for.
    pub fn parse(name: &str) -> Option<Self> {
        [Self::Number, Self::Bool, Self::String, Self::Any]
            .into_iter()
            .find(|k| k.name() == name)
    }

    /// Whether `cell` (unquoted) is a value of this kind as [`Sweep::csv_line`] writes it.
    pub fn admits(self, cell: &str) -> bool {
        // Read by the standard library (correctly rounded; serde_json's own reader may be one
        // unit in the last place off) and printed back as `csv_line` prints a JSON number.
        let number = || {
            let printed = if let Ok(i) = cell.parse::<u64>() {
                Some(serde_json::Number::from(i))
            } else if let Ok(i) = cell.parse::<i64>() {
                Some(serde_json::Number::from(i))
            } else {
                cell.parse::<f64>()
                    .ok()
                    .and_then(serde_json::Number::from_f64)
            };
            printed.is_some_and(|n| n.to_string() == cell)
        };
        let boolean = || cell == "true" || cell == "false";
        cell.is_empty()
            || match self {
                Self::Number => number(),
                Self::Bool => boolean(),
                Self::String | Self::Any => true,
            }
    }
}

/// One case's outcome.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Case number (the last parameter fastest).
    pub case: u64,
    /// The value of each field as JSON (`None`: the result has no such field), or why the case
    /// failed.
    pub outcome: Result<Vec<Option<Value>>, String>,
}

/// A grid of cases of one analysis on a base config.
#[derive(Debug)]
pub struct Sweep {
    base: Config,
    grid: Grid,
    analysis: Analysis,
    fields: Vec<FieldPath>,
    /// The fields as given (the CSV header's names).
    names: Vec<String>,
    cache: GeometryCache,
}

/// What one case gives besides its row: the state for the next case's warm start.
type Evaluated = (Result<Vec<Option<Value>>, String>, Option<CurvingState>);

impl Sweep {
    /// A sweep of `analysis` over `grid` on `base`, reporting `fields` (dotted paths into the
    /// analysis' JSON result). An empty field name is refused.
    pub fn new(
        base: Config,
        grid: Grid,
        analysis: Analysis,
        fields: &[String],
    ) -> Result<Self, String> {
        let names = fields.to_vec();
        let fields = fields
            .iter()
            .map(|f| FieldPath::parse(f).ok_or_else(|| format!("{f:?}: an empty field name")))
            .collect::<Result<Vec<_>, _>>()?;
        // A key swept twice would label every row with one of its two values only.
        for (i, p) in grid.parameters.iter().enumerate() {
            let key = p.assignment(0).target.clone();
            if let Some(q) = grid.parameters[..i]
                .iter()
                .find(|q| q.assignment(0).target == key)
            {
                return Err(format!(
                    "--param {}: the key is swept twice (also as --param {}=…); give its values once",
                    p.key, q.key
                ));
            }
        }
        if fields.len() > fields::MAX_FIELDS {
            return Err(format!(
                "{} fields: at most {} at once",
                fields.len(),
                fields::MAX_FIELDS
            ));
        }
        Ok(Self {
            base,
            grid,
            analysis,
            fields,
            names,
            cache: GeometryCache::new(),
        })
    }

    /// The CSV header (with its line end): `case`, each parameter's key, each field, `error`.
    pub fn csv_header(&self) -> String {
        let mut h: Vec<&str> = vec!["case"];
        h.extend(self.grid.parameters.iter().map(|p| p.key.as_str()));
        h.extend(self.names.iter().map(String::as_str));
        h.push("error");
        h.join(",") + "\n"
    }

    /// One case's CSV line (with its line end): the case, its values as written, the fields
    /// (numbers as JSON prints them, `true`/`false`, empty for a missing field) and the error
    /// (empty for a case that ran). `raildyn sweep` writes these lines; the Python package's
    /// sweep reads the same.
    pub fn csv_line(&self, r: &Row) -> String {
        use std::fmt::Write as _;
        let mut line = String::with_capacity(160);
        let _ = write!(line, "{}", r.case);
        for (p, i) in self.grid.parameters.iter().zip(self.grid.indexes(r.case)) {
            line.push(',');
            push_field(&mut line, &p.text(i));
        }
        match &r.outcome {
            Ok(values) => {
                for v in values {
                    line.push(',');
                    match v {
                        Some(Value::Number(x)) => {
                            let _ = write!(line, "{x}");
                        }
                        Some(Value::String(s)) => push_field(&mut line, s),
                        Some(Value::Bool(b)) => line.push_str(if *b { "true" } else { "false" }),
                        Some(Value::Null) | None => {}
                        Some(other) => push_field(&mut line, &other.to_string()),
                    }
                }
                line.push(',');
            }
            Err(e) => {
                for _ in 0..self.fields.len() {
                    line.push(',');
                }
                line.push(',');
                push_field(&mut line, e);
            }
        }
        line.push('\n');
        line
    }

    /// The grid.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// Number of cases.
    pub fn len(&self) -> u64 {
        self.grid.len()
    }

    /// True for a grid without cases.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The requested fields that the first case's result does not have (none when the first
    /// case fails: then nothing is known about the fields).
    pub fn missing_fields(&self, names: &[String]) -> Vec<String> {
        match self.evaluate(0, None).0 {
            Ok(values) => names
                .iter()
                .zip(values)
                .filter(|(_, v)| v.is_none())
                .map(|(n, _)| n.clone())
                .collect(),
            Err(_) => Vec::new(),
        }
    }

    /// What each field's cells hold, from the first case: `number`, `bool`, `string`, or `any`
    /// where the first case has no value for it (it failed, or the field is null there). A
    /// shard names them, so that `raildyn sweep merge` can check every cell.
    pub fn field_kinds(&self) -> Vec<FieldKind> {
        let values = match self.evaluate(0, None).0 {
            Ok(values) => values,
            Err(_) => vec![None; self.fields.len()],
        };
        values
            .iter()
            .map(|v| match v {
                Some(Value::Number(_)) => FieldKind::Number,
                Some(Value::Bool(_)) => FieldKind::Bool,
                Some(Value::String(_)) => FieldKind::String,
                _ => FieldKind::Any,
            })
            .collect()
    }

    /// The first case of the warm-start chain that holds case `c`.
    fn chain_start(&self, c: u64) -> u64 {
        let run = self.grid.parameters.last().map_or(1, |p| p.len());
        c - (c % run) % WARM_CHAIN
    }

    /// The rows of `cases`, in order, on this thread.
    pub fn rows(&self, cases: Range<u64>) -> Vec<Row> {
        let end = cases.end.min(self.len());
        let mut out = Vec::with_capacity(end.saturating_sub(cases.start) as usize);
        if cases.start >= end {
            return out;
        }
        let mut c = self.chain_start(cases.start);
        let mut warm: Option<CurvingState> = None;
        // A caller that asked to stop (`crate::interrupt`) gets the rows computed so far.
        while c < end && !crate::interrupt::requested() {
            if self.chain_start(c) == c {
                warm = None;
            }
            let (outcome, state) = self.evaluate(c, warm.as_ref());
            warm = state;
            if c >= cases.start {
                out.push(Row { case: c, outcome });
            }
            c += 1;
        }
        out
    }

    /// The rows of `cases`, in order, computed on rayon's current thread pool chain by chain;
    /// `progress` is told the number of cases of each finished chain. The same rows as
    /// [`Sweep::rows`], whatever the number of threads.
    pub fn rows_parallel(&self, cases: Range<u64>, progress: &(dyn Fn(u64) + Sync)) -> Vec<Row> {
        let end = cases.end.min(self.len());
        let mut pieces = Vec::new();
        let mut a = cases.start;
        while a < end {
            let run = self.grid.parameters.last().map_or(1, |p| p.len());
            let start = self.chain_start(a);
            // The chain ends WARM_CHAIN cases on, or where its run of the last parameter does.
            let b = (start + WARM_CHAIN).min(start - start % run + run).min(end);
            pieces.push(a..b);
            a = b;
        }
        let parts: Vec<Vec<Row>> = pieces
            .into_par_iter()
            .map(|r| {
                let n = r.end - r.start;
                let rows = self.rows(r);
                progress(n);
                rows
            })
            .collect();
        parts.into_iter().flatten().collect()
    }

    /// A validation error of case `idx` located at the swept key that caused it, as a `--set`
    /// of that key would be.
    fn locate(&self, mut e: ConfigError, idx: &[u64]) -> String {
        let at = e.key().and_then(|key| {
            self.grid
                .parameters
                .iter()
                .zip(idx)
                .rev()
                .find(|(p, i)| p.assignment(**i).target.key() == key)
        });
        if let Some((p, &i)) = at {
            let a = p.assignment(i);
            if a.unit == Unit::Millimetre {
                if let ConfigError::Invalid { input, .. } = &mut e {
                    input.name = a.key.clone().into();
                }
            }
            e.set_location(Location::Override(format!("{}={}", p.key, p.text(i))));
        }
        e.report(None)
    }

    /// The config of case `c`, validated.
    pub fn config(&self, c: u64) -> Result<Config, String> {
        let idx = self.grid.indexes(c);
        let mut cfg = self.base.clone();
        for (p, &i) in self.grid.parameters.iter().zip(&idx) {
            p.assignment(i)
                .apply(&mut cfg)
                .map_err(|e| self.locate(e, &idx))?;
        }
        cfg.validate().map_err(|e| self.locate(e, &idx))?;
        Ok(cfg)
    }

    /// Case `c`, warm-started from `warm` where the analysis has a state.
    fn evaluate(&self, c: u64, warm: Option<&CurvingState>) -> Evaluated {
        let model = match self
            .config(c)
            .and_then(|cfg| Model::cached(cfg, &self.cache).map_err(|e| e.to_string()))
        {
            Ok(m) => m,
            Err(e) => return (Err(e), None),
        };
        let pick = |v: &dyn erased::Pick| Ok(v.pick(&self.fields));
        match self.analysis {
            // A described vehicle (a preset, a description) whole, without warm starts.
            Analysis::Curve if !model.config().vehicle.is_paper() => {
                let r = curving::solve_vehicle(
                    &model,
                    crate::vehicle::StabilityModel::Vehicle,
                    &model.curve_case(),
                )
                .map_err(|e| e.to_string());
                (r.and_then(|r| pick(&r)), None)
            }
            Analysis::Curve => {
                let solved = model.bogie().map_err(|e| e.to_string()).and_then(|bogie| {
                    let case = model.curve_case();
                    let warm_solve = warm.and_then(|w| curving::solve(&bogie, &case, Some(w)).ok());
                    match warm_solve {
                        Some(r) => Ok(r),
                        None => curving::solve(&bogie, &case, None).map_err(|e| e.to_string()),
                    }
                });
                match solved {
                    Ok(r) => (pick(&r), Some(r.state)),
                    Err(e) => (Err(e), None),
                }
            }
            Analysis::Stability(which) => {
                let r = model
                    .stability_system(which)
                    .map_err(|e| e.to_string())
                    .and_then(|s| s.critical_speed(1.0, 300.0, 40).map_err(|e| e.to_string()));
                (r.and_then(|c| pick(&c)), None)
            }
            Analysis::Contact => (
                model
                    .constants()
                    .map_err(|e| e.to_string())
                    .and_then(|k| pick(&k)),
                None,
            ),
            Analysis::Conicity => {
                let (y_max, step) = GEOMETRY_RANGE_M;
                let r = DeltaR::of_geometry(model.geometry().as_ref(), y_max, step).map(|t| {
                    let mut m = serde_json::Map::new();
                    for a in 1..=7 {
                        let v = t.equivalent_conicity(a as f64 * 1e-3, ConicityMethod::Integration);
                        m.insert(
                            format!("amplitude_{a}mm"),
                            v.map_or(Value::Null, Value::from),
                        );
                    }
                    Value::Object(m)
                });
                (r.and_then(|v| pick(&v)), None)
            }
        }
    }
}

/// A result whose fields can be picked, behind a reference (the analyses' results differ).
mod erased {
    use super::fields::{FieldPath, pick};
    use serde::Serialize;
    use serde_json::Value;

    pub trait Pick {
        fn pick(&self, fields: &[FieldPath]) -> Vec<Option<Value>>;
    }

    impl<T: Serialize> Pick for T {
        fn pick(&self, fields: &[FieldPath]) -> Vec<Option<Value>> {
            pick(self, fields)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Param;

    fn sweep(specs: &[&str], analysis: Analysis) -> Sweep {
        let grid = Grid {
            parameters: specs.iter().map(|s| parse_parameter(s).unwrap()).collect(),
        };
        let fields: Vec<String> = analysis
            .default_fields()
            .iter()
            .map(|s| s.to_string())
            .chain(["wheelsets.0.lateral_m".to_string()])
            .collect();
        Sweep::new(Config::default(), grid, analysis, &fields).unwrap()
    }

    /// The rows do not depend on how the cases are split: one pass, stretches that cut warm-start
    /// chains (as shards do), and rayon on one and on two threads give the same values, bit for
    /// bit.
    #[test]
    fn rows_are_the_same_however_the_cases_are_split() {
        let s = sweep(
            &[
                "contact.equivalent_conicity=0.1,0.2",
                "track.curve_radius_m=300:10000:100",
            ],
            Analysis::Curve,
        );
        assert_eq!(s.len(), 196);
        let whole = s.rows(0..s.len());
        let mut pieces = Vec::new();
        for r in [0..13, 13..70, 70..71, 71..196] {
            pieces.extend(s.rows(r));
        }
        assert_eq!(whole, pieces);
        for threads in [1, 2] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let par = pool.install(|| s.rows_parallel(0..s.len(), &|_| {}));
            assert_eq!(whole, par, "{threads} threads");
        }
    }

    /// A warm-started case lands on the cold solve of its config: the same equilibrium to the
    /// solver's tolerance (1e-11 scaled residual; measured ≤ 1.2e-13 m apart here).
    #[test]
    fn warm_starts_land_on_the_cold_solution() {
        let s = sweep(&["track.curve_radius_m=300:2000:50"], Analysis::Curve);
        for row in s.rows(0..s.len()) {
            let cfg = s.config(row.case).unwrap();
            let m = Model::new(cfg).unwrap();
            let cold = curving::solve(&m.bogie().unwrap(), &m.curve_case(), None).unwrap();
            let y = row.outcome.unwrap()[5].as_ref().unwrap().as_f64().unwrap();
            assert!(
                (y - cold.wheelsets[0].lateral_m).abs() < 1e-12,
                "case {}",
                row.case
            );
        }
    }

    /// Validation errors name the swept key and value as a `--set` would; other analyses run.
    #[test]
    fn failed_cases_name_their_key_and_other_analyses_run() {
        let s = sweep(&["wheelset.mass_kg=-1,1500"], Analysis::Curve);
        let rows = s.rows(0..2);
        assert_eq!(
            rows[0].outcome.as_ref().unwrap_err(),
            "--set wheelset.mass_kg=-1: wheelset.mass_kg = -1: must be positive"
        );
        assert!(rows[1].outcome.is_ok());
        let s = sweep(&["track.gauge_mm=1435,-1"], Analysis::Contact);
        assert_eq!(
            s.rows(1..2)[0].outcome.as_ref().unwrap_err(),
            "--set track.gauge_mm=-1: track.gauge_mm = -0.001: must be positive"
        );
        for a in [
            Analysis::Stability(StabilityModel::FreeWheelset),
            Analysis::Conicity,
        ] {
            let s = sweep(&["contact.equivalent_conicity=0.2"], a);
            let v = s.rows(0..1).remove(0).outcome.unwrap();
            assert!(v[0].as_ref().unwrap().is_number(), "{a:?}: {v:?}");
        }
        // The typed change is what a loaded `--set` gives.
        assert_eq!(
            s_config(&["contact.equivalent_conicity=0.3"]),
            Config::default()
                .with(Param::ContactEquivalentConicity, 0.3)
                .unwrap()
        );
    }

    fn s_config(specs: &[&str]) -> Config {
        sweep(specs, Analysis::Contact).config(0).unwrap()
    }
}
