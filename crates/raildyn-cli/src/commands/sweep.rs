//! `raildyn sweep`: any analysis over a full grid of parameters, in parallel, streamed to CSV in
//! case order; `raildyn sweep merge` joins shards.
//!
//! The cases are the library's `study::sweep::Sweep`: typed changes of the base config, the
//! contact geometry shared by the cases that have the same, curving warm-started along the last
//! parameter in chains fixed by the grid, so the output is bit-identical whatever the number of
//! threads or shards. Shard k/n is the k-th of n contiguous stretches of the cases.

use super::load_config;
use crate::UsageError;
use crate::output::write_atomically;
use indicatif::{ProgressBar, ProgressStyle};
use raildyn::study::sweep::{Analysis, Grid, Row, Sweep, parse_parameter};
use raildyn::vehicle::StabilityModel;
use std::io::{BufRead, IsTerminal, Write};
use std::path::{Path, PathBuf};

/// Options of `raildyn sweep`.
#[derive(Debug, clap::Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct Args {
    #[command(subcommand)]
    merge: Option<Merge>,
    #[command(flatten)]
    run: RunArgs,
}

#[derive(Debug, clap::Subcommand)]
enum Merge {
    /// Join the CSVs of `--shard k/n` runs into one, in case order (byte-identical to the
    /// unsharded run).
    Merge {
        /// Shard files.
        #[arg(required = true)]
        files: Vec<PathBuf>,
        /// Output file (default: standard output).
        #[arg(long, value_name = "FILE")]
        out: Option<PathBuf>,
    },
}

#[derive(Debug, clap::Args)]
struct RunArgs {
    /// A swept key: `key=start:stop:step` (stop included) or `key=v1,v2,…`; repeat for a full
    /// grid (the last one varies fastest). Values in the key's unit (`_m`, `_rad`, …).
    #[arg(long = "param", value_name = "KEY=RANGE", allow_hyphen_values = true)]
    params: Vec<String>,
    /// The analysis of each case.
    #[arg(long, default_value = "curve", value_parser = ["curve", "stability", "contact", "conicity"])]
    analysis: String,
    /// Stability model (with --analysis stability).
    #[arg(long, default_value = "free-wheelset",
          value_parser = ["free-wheelset", "restrained-wheelset", "bogie", "vehicle"])]
    model: String,
    /// Output columns: JSON field paths of the analysis result, comma-separated
    /// (e.g. `wheelsets.0.lateral_m,bogie.yaw_rad`); default: the key results.
    #[arg(long, value_name = "FIELDS")]
    output: Option<String>,
    /// Run the k-th of n contiguous stretches of the cases (0 ≤ k < n): `--shard 0/4` …
    /// `--shard 3/4`; `sweep merge` joins their files.
    #[arg(long, value_name = "K/N")]
    shard: Option<String>,
    /// Worker threads (default: all cores).
    #[arg(long, value_name = "N")]
    threads: Option<usize>,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
    /// Output CSV (written atomically; default: standard output).
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

/// Cases computed (in parallel) and written per block: 4096, a multiple of the warm-start
/// chain, so that few chains are cut by a block's end.
const BLOCK: u64 = 4096;

/// Runs the command.
pub fn run(config: &Option<PathBuf>, sets: &[String], args: &Args) -> anyhow::Result<()> {
    if let Some(Merge::Merge { files, out }) = &args.merge {
        return merge(files, out.as_deref());
    }
    let a = &args.run;
    let base = load_config(config, sets)?;
    let grid = Grid {
        parameters: a
            .params
            .iter()
            .map(|p| parse_parameter(p).map_err(|e| UsageError(e.to_string())))
            .collect::<Result<_, _>>()?,
    };
    let total = grid.len();
    if total > raildyn::study::sweep::MAX_CASES {
        return Err(UsageError(format!("the grid has {total} cases; at most 1e9")).into());
    }
    let (k, n) = match &a.shard {
        None => (0, 1),
        Some(s) => parse_shard(s)?,
    };
    let analysis = match a.analysis.as_str() {
        "stability" => Analysis::Stability(
            StabilityModel::parse(&a.model).unwrap_or(StabilityModel::FreeWheelset),
        ),
        "contact" => Analysis::Contact,
        "conicity" => Analysis::Conicity,
        _ => Analysis::Curve,
    };
    let fields: Vec<String> = match &a.output {
        Some(o) => o.split(',').map(|s| s.trim().to_string()).collect(),
        None => analysis
            .default_fields()
            .iter()
            .map(|s| s.to_string())
            .collect(),
    };
    if fields.iter().any(String::is_empty) {
        return Err(UsageError("--output: an empty field name".into()).into());
    }
    let sweep = Sweep::new(base, grid, analysis, &fields).map_err(UsageError)?;
    // Check the fields against the first case, so that a misspelt field fails before the run.
    if let Some(f) = sweep.missing_fields(&fields).first() {
        return Err(UsageError(format!(
            "--output {f}: no such field in the {} result",
            a.analysis
        ))
        .into());
    }
    let pool = match a.threads {
        Some(0) => return Err(UsageError("--threads 0: need at least one".into()).into()),
        Some(t) => rayon::ThreadPoolBuilder::new().num_threads(t).build()?,
        None => rayon::ThreadPoolBuilder::new().build()?,
    };
    // Shard k of n: the k-th of n contiguous stretches of the cases.
    let share = |i: u64| (u128::from(total) * u128::from(i) / u128::from(n)) as u64;
    let mine = share(k)..share(k + 1);
    let bar = if a.quiet || !std::io::stderr().is_terminal() {
        ProgressBar::hidden()
    } else {
        let b = ProgressBar::new(mine.end - mine.start);
        b.set_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} cases, {per_sec}, eta {eta}")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        b.enable_steady_tick(std::time::Duration::from_millis(250));
        b
    };
    let mut header: Vec<String> = vec!["case".into()];
    header.extend(sweep.grid().parameters.iter().map(|p| p.key.clone()));
    header.extend(fields.iter().cloned());
    header.push("error".into());
    let write = |out: &mut dyn Write| -> anyhow::Result<()> {
        writeln!(out, "{}", header.join(","))?;
        let mut j = mine.start;
        while j < mine.end {
            let end = (j + BLOCK).min(mine.end);
            let rows = pool.install(|| sweep.rows_parallel(j..end, &|c| bar.inc(c)));
            for r in rows {
                out.write_all(line(&sweep, &r, fields.len()).as_bytes())?;
            }
            j = end;
        }
        Ok(())
    };
    match &a.out {
        None => {
            let mut out = std::io::BufWriter::new(std::io::stdout().lock());
            write(&mut out)?;
            out.flush()?;
        }
        Some(path) => write_atomically(path, write)?,
    }
    bar.finish_and_clear();
    Ok(())
}

fn parse_shard(s: &str) -> anyhow::Result<(u64, u64)> {
    let bad = || {
        UsageError(format!(
            "--shard {s}: expected k/n with 0 ≤ k < n, e.g. 0/4"
        ))
    };
    let (k, n) = s.split_once('/').ok_or_else(bad)?;
    let (k, n): (u64, u64) = (
        k.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    );
    if n == 0 || k >= n {
        return Err(bad().into());
    }
    Ok((k, n))
}

/// Appends `s` as a CSV field (quoted where it holds a comma, a quote or a newline).
fn push_field(line: &mut String, s: &str) {
    if s.contains([',', '"', '\n']) {
        line.push('"');
        line.push_str(&s.replace('"', "\"\""));
        line.push('"');
    } else {
        line.push_str(s);
    }
}

/// One CSV line: the case, its values as written, the fields (numbers as JSON prints them) and
/// the error.
fn line(sweep: &Sweep, r: &Row, n_fields: usize) -> String {
    use std::fmt::Write as _;
    let mut line = String::with_capacity(160);
    let _ = write!(line, "{}", r.case);
    let grid = sweep.grid();
    for (p, i) in grid.parameters.iter().zip(grid.indexes(r.case)) {
        line.push(',');
        push_field(&mut line, &p.text(i));
    }
    match &r.outcome {
        Ok(values) => {
            for v in values {
                line.push(',');
                match v {
                    Some(serde_json::Value::Number(x)) => {
                        let _ = write!(line, "{x}");
                    }
                    Some(serde_json::Value::String(s)) => push_field(&mut line, s),
                    Some(serde_json::Value::Bool(b)) => {
                        line.push_str(if *b { "true" } else { "false" })
                    }
                    Some(serde_json::Value::Null) | None => {}
                    Some(other) => push_field(&mut line, &other.to_string()),
                }
            }
            line.push(',');
        }
        Err(e) => {
            for _ in 0..n_fields {
                line.push(',');
            }
            line.push(',');
            push_field(&mut line, e);
        }
    }
    line.push('\n');
    line
}

fn merge(files: &[PathBuf], out: Option<&Path>) -> anyhow::Result<()> {
    let mut header: Option<String> = None;
    let mut rows: Vec<(u64, String)> = Vec::new();
    for f in files {
        let file = std::fs::File::open(f)
            .map_err(|e| UsageError(format!("{}: cannot read: {e}", f.display())))?;
        let mut lines = std::io::BufReader::new(file).lines();
        let h = lines
            .next()
            .transpose()?
            .ok_or_else(|| UsageError(format!("{}: empty file", f.display())))?;
        match &header {
            None => header = Some(h),
            Some(first) if *first != h => {
                return Err(UsageError(format!(
                    "{}:1: the header differs from the first shard's",
                    f.display()
                ))
                .into());
            }
            Some(_) => {}
        }
        for (n, line) in lines.enumerate() {
            let line = line?;
            let case: u64 = line
                .split(',')
                .next()
                .and_then(|c| c.parse().ok())
                .ok_or_else(|| UsageError(format!("{}:{}: no case number", f.display(), n + 2)))?;
            rows.push((case, line));
        }
    }
    rows.sort_by_key(|r| r.0);
    if rows.windows(2).any(|w| w[0].0 == w[1].0) {
        return Err(UsageError("the shards overlap: a case appears twice".into()).into());
    }
    let header = header.unwrap_or_default();
    let write = |o: &mut dyn Write| -> anyhow::Result<()> {
        writeln!(o, "{header}")?;
        for (_, l) in &rows {
            writeln!(o, "{l}")?;
        }
        Ok(())
    };
    match out {
        None => {
            let mut o = std::io::BufWriter::new(std::io::stdout().lock());
            write(&mut o)?;
            o.flush()?;
            Ok(())
        }
        Some(p) => write_atomically(p, write),
    }
}
