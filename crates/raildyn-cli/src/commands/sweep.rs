//! `raildyn sweep`: any analysis over a full grid of parameters, in parallel, streamed to CSV in
//! case order; `raildyn sweep merge` joins shards.
//!
//! The cases are the library's `study::sweep::Sweep`: typed changes of the base config, the
//! contact geometry shared by the cases that have the same, curving warm-started along the last
//! parameter in chains fixed by the grid, so the output is bit-identical whatever the number of
//! threads or shards. Shard k/n is the k-th of n contiguous stretches of the cases.

use super::load_config;
use super::shard::{ShardId, ShardLayout, auto_shard, parse_shard, shard_end};
use super::sweep_merge::merge;
use crate::UsageError;
use crate::output::write_atomically;
use indicatif::{ProgressBar, ProgressStyle};
use raildyn::study::sweep::{Analysis, Grid, Sweep, parse_parameter};
use raildyn::vehicle::StabilityModel;
use std::io::{IsTerminal, Write};
use std::path::PathBuf;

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
    /// grid (the last one varies fastest). Values in the key's unit (`_m`, `_rad`, …). A key of
    /// a described vehicle's body, wheelset or element is `vehicle.<name>.<key>`.
    #[arg(long = "param", value_name = "KEY=RANGE", allow_hyphen_values = true)]
    params: Vec<String>,
    /// The analysis of each case.
    #[arg(long, default_value = "curve", value_parser = ["curve", "stability", "contact", "conicity"])]
    analysis: String,
    /// Stability model (with --analysis stability): free-wheelset (the default), restrained-
    /// wheelset, bogie, vehicle; a configured vehicle (vehicle.preset, a description) is whole.
    #[arg(long, value_parser = ["free-wheelset", "restrained-wheelset", "bogie", "vehicle"])]
    model: Option<String>,
    /// Output columns: JSON field paths of the analysis result, comma-separated
    /// (e.g. `wheelsets.0.lateral_m,bogie.yaw_rad`); default: the key results.
    #[arg(long, value_name = "FIELDS")]
    output: Option<String>,
    /// Run the k-th of n contiguous stretches of the cases (0 ≤ k < n): `--shard 0/4` …
    /// `--shard 3/4`; `sweep merge` joins their files. `--shard auto` takes k and n from a
    /// Slurm array job (SLURM_ARRAY_TASK_ID, _MIN, _STEP, _COUNT) or a Kubernetes indexed job
    /// (JOB_COMPLETION_INDEX, with --shard-count).
    #[arg(long, value_name = "K/N|auto")]
    shard: Option<String>,
    /// The number of shards n for `--shard auto` (required for a Kubernetes indexed job, whose
    /// environment names only the index; overrides SLURM_ARRAY_TASK_COUNT).
    #[arg(long, value_name = "N", requires = "shard")]
    shard_count: Option<u64>,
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

/// The most worker threads `--threads` takes.
const MAX_THREADS: usize = 1024;

/// Runs the command.
pub fn run(given: &super::Given, args: &Args) -> anyhow::Result<()> {
    if let Some(Merge::Merge { files, out }) = &args.merge {
        return merge(files, out.as_deref());
    }
    let a = &args.run;
    let base = load_config(given)?;
    let base_text = toml::to_string(&base).unwrap_or_default();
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
    let (k, n) = shard_of(a)?;
    let which = super::model_of(a.model.as_deref(), StabilityModel::FreeWheelset, &base)?;
    let (analysis, fields) = analysis_and_fields(a, which)?;
    let sweep = Sweep::new(base, grid, analysis, &fields).map_err(UsageError)?;
    // Check the fields against the first case, so that a misspelt field fails before the run.
    if let Some(f) = sweep.missing_fields(&fields).first() {
        return Err(UsageError(format!(
            "--output {f}: no such field in the {} result",
            a.analysis
        ))
        .into());
    }
    let pool = thread_pool(a.threads)?;
    // Shard k of n: the k-th of n contiguous stretches of the cases.
    let share = |i: u64| (u128::from(total) * u128::from(i) / u128::from(n)) as u64;
    let mine = share(k)..share(k + 1);
    let bar = progress_bar(a.quiet, mine.end - mine.start);
    let header = sweep.csv_header();
    // A shard's layout (`shard::ShardLayout`): its identity, the grid and each field's kind
    // before the header, a checksum of everything after the identity at its end.
    let layout = (n > 1).then(|| {
        let kinds: Vec<&str> = sweep.field_kinds().iter().map(|k| k.name()).collect();
        ShardLayout {
            id: ShardId {
                k,
                n,
                cases: total,
                sweep: sweep_fingerprint(&base_text, a, &fields),
            },
            grid: a.params.clone(),
            kinds: kinds.iter().map(|k| k.to_string()).collect(),
            header: header.clone(),
        }
    });
    let write = |out: &mut dyn Write| -> anyhow::Result<()> {
        let mut sum = crate::stamp::Fnv::new();
        let mut put = |out: &mut dyn Write, bytes: &[u8]| -> std::io::Result<()> {
            sum.eat(bytes.iter().copied());
            out.write_all(bytes)
        };
        if let Some(l) = &layout {
            writeln!(out, "{}", l.id.line())?;
            put(out, l.preamble().as_bytes())?;
        }
        put(out, header.as_bytes())?;
        let mut j = mine.start;
        while j < mine.end {
            let end = (j + BLOCK).min(mine.end);
            let rows = pool.install(|| sweep.rows_parallel(j..end, &|c| bar.inc(c)));
            for r in rows {
                put(out, sweep.csv_line(&r).as_bytes())?;
            }
            j = end;
        }
        if layout.is_some() {
            writeln!(out, "{}", shard_end(mine.end - mine.start, sum.0))?;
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

/// The analysis of `--analysis` (and `--model`) and the fields of `--output` (or the
/// analysis' default ones).
fn analysis_and_fields(
    a: &RunArgs,
    which: StabilityModel,
) -> anyhow::Result<(Analysis, Vec<String>)> {
    let analysis = match a.analysis.as_str() {
        "stability" => Analysis::Stability(which),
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
    Ok((analysis, fields))
}

/// k/n of `--shard` (0/1 without it).
fn shard_of(a: &RunArgs) -> anyhow::Result<(u64, u64)> {
    match a.shard.as_deref() {
        None => Ok((0, 1)),
        Some("auto") => auto_shard(a.shard_count, &|v| std::env::var(v).ok()),
        Some(s) if a.shard_count.is_some() => Err(UsageError(format!(
            "--shard-count goes with --shard auto, not with --shard {s}"
        ))
        .into()),
        Some(s) => parse_shard(s),
    }
}

/// The workers of `--threads` (default: one per core).
fn thread_pool(threads: Option<usize>) -> anyhow::Result<rayon::ThreadPool> {
    Ok(match threads {
        Some(0) => return Err(UsageError("--threads 0: need at least one".into()).into()),
        Some(t) if t > MAX_THREADS => {
            return Err(UsageError(format!(
                "--threads {t}: at most {MAX_THREADS} (each thread holds its own contact tables)"
            ))
            .into());
        }
        Some(t) => rayon::ThreadPoolBuilder::new().num_threads(t).build()?,
        None => rayon::ThreadPoolBuilder::new().build()?,
    })
}

/// The progress bar of a run of `len` cases (hidden with `--quiet` or off a terminal): the
/// count, the rate and the time left, redrawn every 250 ms.
fn progress_bar(quiet: bool, len: u64) -> ProgressBar {
    if quiet || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let b = ProgressBar::new(len);
    b.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} cases, {per_sec}, eta {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    b.enable_steady_tick(std::time::Duration::from_millis(250));
    b
}

/// FNV-1a (64 bits) of everything that decides a sweep's rows: raildyn's version, the effective
/// base configuration, the analysis, the model, the fields and the grid as given.
fn sweep_fingerprint(base_toml: &str, a: &RunArgs, fields: &[String]) -> u64 {
    let mut h = crate::stamp::Fnv::new();
    let model = a.model.as_deref().unwrap_or("free-wheelset");
    let pieces = [env!("CARGO_PKG_VERSION"), base_toml, &a.analysis, model]
        .into_iter()
        .chain(fields.iter().map(String::as_str))
        .chain(a.params.iter().map(String::as_str));
    // Each piece closed by a zero byte, so that no two lists of pieces run together alike.
    for p in pieces {
        h.eat(p.bytes().chain(std::iter::once(0)));
    }
    h.0
}
