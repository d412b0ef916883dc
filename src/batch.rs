//! `facetoon batch JOBS.jsonl`: many renders and animations in one process.
//!
//! One JSON object per line: `command` (`render` or `animate`), `output`, and any long option
//! of that command by name without the dashes (`"style": "comic"`, `"size": 128`,
//! `"style_options": "(outline_passes: 4)"`, `"boil": true`). Each job becomes the argument
//! vector of the command and is parsed by the same clap definitions as the command line, then
//! run by the same function. Jobs run in parallel (rayon); a job whose output is complete is
//! skipped, so an interrupted batch resumes where it stopped: a job is complete when its output
//! exists and the record `.facetoon-batch/<output name>.json` beside it holds the job's hash
//! (and, for a file, its size). Failures are collected in a report (JSON lines) and do not stop
//! the batch. `--shard I/N` runs the jobs whose index (0-based, in file order) is I modulo N.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, RwLock};

use clap::{Args, Parser};
use facetoon_core::error::{Error, Result};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use serde_json::Value;

use crate::{Cli, Command};

/// Arguments of `facetoon batch`.
#[derive(Args, Debug)]
#[command(after_help = "Examples:
  facetoon batch jobs.jsonl
  facetoon batch jobs.jsonl --shard 0/2 --threads 2

A line of jobs.jsonl:
  {\"command\": \"render\", \"style\": \"comic\", \"size\": 128, \"output\": \"out/comic.png\"}")]
pub struct BatchArgs {
    /// The jobs: one JSON object per line (blank lines and lines starting with `//` are skipped).
    pub jobs: PathBuf,
    /// Run only this shard: I/N runs the jobs whose 0-based index is I modulo N (e.g. a
    /// Kubernetes indexed Job passes $JOB_COMPLETION_INDEX/N).
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
    /// Jobs run at once (default: one per CPU).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Report of the failed jobs, JSON lines (default: JOBS.failures.jsonl, or
    /// JOBS.failures-I-of-N.jsonl with --shard); removed when nothing failed.
    #[arg(long)]
    pub report: Option<PathBuf>,
    /// Run every job again, even when its output is complete.
    #[arg(long)]
    pub force: bool,
}

/// One line of the jobs file.
struct Job {
    /// 1-based line in the jobs file.
    line: usize,
    /// The object as written.
    value: Value,
    /// The output path.
    output: PathBuf,
}

/// How a job ended.
enum Outcome {
    Done,
    Skipped,
    Failed(String),
}

/// Parses `I/N` (0 ≤ I < N).
pub fn parse_shard(s: &str) -> Result<(usize, usize)> {
    let bad = || {
        Error::invalid(
            format!("--shard `{s}` is not I/N with 0 <= I < N"),
            "e.g. --shard 0/4 (the first of four shards)",
        )
    };
    let (i, n) = s.split_once('/').ok_or_else(bad)?;
    let (i, n): (usize, usize) = (
        i.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    );
    if n == 0 || i >= n {
        return Err(bad());
    }
    Ok((i, n))
}

/// The argument vector of a job (`facetoon COMMAND --key value ...`).
fn arg_vector(obj: &serde_json::Map<String, Value>) -> std::result::Result<Vec<String>, String> {
    let command = match obj.get("command") {
        Some(Value::String(c)) if c == "render" || c == "animate" => c.clone(),
        Some(other) => {
            return Err(format!(
                "`command` must be \"render\" or \"animate\", not {other}"
            ))
        }
        None => return Err("no `command` (\"render\" or \"animate\")".into()),
    };
    let mut args = vec!["facetoon".to_string(), command];
    for (key, value) in obj {
        if key == "command" {
            continue;
        }
        if key.is_empty() || key.starts_with('-') {
            return Err(format!(
                "`{key}` is not an option name (write it without the dashes)"
            ));
        }
        let flag = format!("--{}", key.replace('_', "-"));
        let mut push = |v: &Value| -> std::result::Result<(), String> {
            match v {
                Value::Bool(true) => args.push(flag.clone()),
                Value::Bool(false) | Value::Null => {}
                Value::String(s) => args.push(format!("{flag}={s}")),
                Value::Number(n) => args.push(format!("{flag}={n}")),
                other => {
                    return Err(format!(
                        "`{key}`: {other} is not a string, number or boolean"
                    ))
                }
            }
            Ok(())
        };
        match value {
            Value::Array(items) => items.iter().try_for_each(&mut push)?,
            v => push(v)?,
        }
    }
    Ok(args)
}

/// A 64-bit FNV-1a hash of the job (keys sorted) and this program's version.
fn job_hash(value: &Value) -> String {
    let text = format!("{}\n{}", env!("CARGO_PKG_VERSION"), value);
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{h:016x}")
}

/// Where the completion record of `output` lives.
fn record_path(output: &Path) -> PathBuf {
    let name = output
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "output".into());
    let parent = output.parent().unwrap_or(Path::new(""));
    parent.join(".facetoon-batch").join(format!("{name}.json"))
}

fn output_size(output: &Path) -> Option<u64> {
    let m = std::fs::metadata(output).ok()?;
    Some(if m.is_dir() { 0 } else { m.len() })
}

/// True when `output` exists and its record names this job (and the output's size).
fn is_complete(job: &Job, hash: &str) -> bool {
    let Some(size) = output_size(&job.output) else {
        return false;
    };
    let Ok(text) = std::fs::read_to_string(record_path(&job.output)) else {
        return false;
    };
    let Ok(rec) = serde_json::from_str::<Value>(&text) else {
        return false;
    };
    rec.get("hash").and_then(Value::as_str) == Some(hash)
        && rec.get("size").and_then(Value::as_u64) == Some(size)
}

/// Writes the record of a finished job (atomically).
fn write_record(job: &Job, hash: &str) -> Result<()> {
    let path = record_path(&job.output);
    let dir = path.parent().unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let rec = serde_json::json!({
        "hash": hash,
        "size": output_size(&job.output).unwrap_or(0),
        "job": job.value,
    });
    write_atomically(&path, format!("{rec}\n").as_bytes())
}

fn write_atomically(path: &Path, data: &[u8]) -> Result<()> {
    use std::io::Write;
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let mut tmp = tempfile::NamedTempFile::new_in(dir).map_err(|e| Error::io(dir, e))?;
    tmp.write_all(data).map_err(|e| Error::io(path, e))?;
    tmp.persist(path).map_err(|e| Error::io(path, e.error))?;
    Ok(())
}

/// Photo faces keep per-run state (their palette and description) in the photo module: jobs
/// with a photo face run one at a time, with that state cleared around them.
static PHOTO: RwLock<()> = RwLock::new(());

/// Runs one job in this process.
fn run(job: &Job) -> std::result::Result<(), String> {
    let obj = job.value.as_object().ok_or("not a JSON object")?;
    let args = arg_vector(obj)?;
    let cli = Cli::try_parse_from(&args).map_err(|e| {
        let text = e.render().to_string();
        let first = text
            .lines()
            .next()
            .unwrap_or("")
            .trim_start_matches("error: ");
        format!("{first} (arguments: {})", args[1..].join(" "))
    })?;
    let photo_face = |f: &Option<PathBuf>| f.as_deref().is_some_and(crate::photo::is_photo);
    let result = match &cli.command {
        Command::Render(a) => {
            if a.live.watch || a.live.serve.is_some() {
                return Err("`watch` and `serve` cannot be used in a batch".into());
            }
            let _guard = lock(photo_face(&a.face.face));
            crate::commands::render(
                &a.face,
                &a.draw,
                &a.transfer,
                a.expression.as_deref(),
                &a.output,
                &a.live.live(),
            )
        }
        Command::Animate(a) => {
            if a.live.watch || a.live.serve.is_some() {
                return Err("`watch` and `serve` cannot be used in a batch".into());
            }
            let _guard = lock(photo_face(&a.face.face));
            crate::commands::animate(a)
        }
        _ => unreachable!("arg_vector only makes render and animate"),
    };
    result.map_err(|e| crate::cli_text(&e.to_string()))
}

enum Guard {
    Shared(#[allow(dead_code)] std::sync::RwLockReadGuard<'static, ()>),
    Exclusive(#[allow(dead_code)] std::sync::RwLockWriteGuard<'static, ()>),
}

impl Drop for Guard {
    fn drop(&mut self) {
        if matches!(self, Guard::Exclusive(_)) {
            crate::photo::reset_run_state();
        }
    }
}

fn lock(photo: bool) -> Guard {
    if photo {
        let g = PHOTO.write().unwrap_or_else(|e| e.into_inner());
        crate::photo::reset_run_state();
        Guard::Exclusive(g)
    } else {
        Guard::Shared(PHOTO.read().unwrap_or_else(|e| e.into_inner()))
    }
}

/// A line of the jobs file that is not a job: its number, its JSON value and why.
type BadLine = (usize, Value, String);

/// Reads the jobs file: the jobs, and the lines that are not jobs (as failures).
fn read_jobs(path: &Path) -> Result<(Vec<Job>, Vec<BadLine>)> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    let (mut jobs, mut bad) = (Vec::new(), Vec::new());
    let mut outputs: BTreeMap<PathBuf, usize> = BTreeMap::new();
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let raw = raw.trim();
        if raw.is_empty() || raw.starts_with("//") {
            continue;
        }
        let value: Value = match serde_json::from_str(raw) {
            Ok(v) => v,
            Err(e) => {
                bad.push((line, Value::String(raw.into()), format!("not JSON: {e}")));
                continue;
            }
        };
        let output = match value.get("output") {
            Some(Value::String(s)) if s != "-" && !s.is_empty() => PathBuf::from(s),
            _ => {
                bad.push((
                    line,
                    value,
                    "no `output` file (standard output cannot be used in a batch)".into(),
                ));
                continue;
            }
        };
        if let Some(first) = outputs.insert(output.clone(), line) {
            bad.push((
                line,
                value,
                format!(
                    "the output {} is also written by line {first}",
                    output.display()
                ),
            ));
            continue;
        }
        jobs.push(Job {
            line,
            value,
            output,
        });
    }
    Ok((jobs, bad))
}

/// `facetoon batch`.
pub fn batch(a: &BatchArgs) -> Result<()> {
    let shard = a.shard.as_deref().map(parse_shard).transpose()?;
    let (jobs, bad) = read_jobs(&a.jobs)?;
    let (index, count) = shard.unwrap_or((0, 1));
    // Lines that are not jobs are reported by the first shard only.
    let mut failures: Vec<(usize, Value, String)> = if index == 0 { bad } else { Vec::new() };
    let mine: Vec<&Job> = jobs
        .iter()
        .enumerate()
        .filter(|(i, _)| i % count == index)
        .map(|(_, j)| j)
        .collect();
    let pb = ProgressBar::new(mine.len() as u64);
    pb.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} jobs, {elapsed} ({eta} left) {msg}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let failed = Mutex::new(Vec::new());
    let work = || {
        mine.par_iter()
            .map(|job| {
                let hash = job_hash(&job.value);
                let outcome = if !a.force && is_complete(job, &hash) {
                    Outcome::Skipped
                } else {
                    match run(job)
                        .and_then(|()| write_record(job, &hash).map_err(|e| e.to_string()))
                    {
                        Ok(()) => Outcome::Done,
                        Err(e) => Outcome::Failed(e),
                    }
                };
                if let Outcome::Failed(e) = &outcome {
                    pb.println(format!("{}:{}: {e}", a.jobs.display(), job.line));
                    failed.lock().unwrap_or_else(|e| e.into_inner()).push((
                        job.line,
                        job.value.clone(),
                        e.clone(),
                    ));
                }
                pb.inc(1);
                outcome
            })
            .collect::<Vec<_>>()
    };
    let outcomes = match a.threads {
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n.max(1))
            .build()
            .map_err(|e| Error::invalid_no_hint(format!("cannot start {n} workers: {e}")))?
            .install(work),
        None => work(),
    };
    pb.finish_and_clear();
    failures.extend(failed.into_inner().unwrap_or_else(|e| e.into_inner()));
    failures.sort_by_key(|f| f.0);
    let done = outcomes
        .iter()
        .filter(|o| matches!(o, Outcome::Done))
        .count();
    let skipped = outcomes
        .iter()
        .filter(|o| matches!(o, Outcome::Skipped))
        .count();
    let report = a.report.clone().unwrap_or_else(|| {
        let stem = a.jobs.with_extension("");
        let suffix = match shard {
            Some((i, n)) => format!(".failures-{i}-of-{n}.jsonl"),
            None => ".failures.jsonl".into(),
        };
        PathBuf::from(format!("{}{suffix}", stem.display()))
    });
    eprintln!(
        "batch {}{}: {} jobs: {done} made, {skipped} already complete, {} failed",
        a.jobs.display(),
        shard
            .map(|(i, n)| format!(" shard {i}/{n}"))
            .unwrap_or_default(),
        mine.len(),
        failures.len()
    );
    if failures.is_empty() {
        let _ = std::fs::remove_file(&report);
        return Ok(());
    }
    let text: String = failures
        .iter()
        .map(|(line, job, error)| {
            format!(
                "{}\n",
                serde_json::json!({"line": line, "job": job, "error": error})
            )
        })
        .collect();
    write_atomically(&report, text.as_bytes())?;
    Err(Error::invalid(
        format!(
            "{} of the jobs in {} failed; they are listed in {}",
            failures.len(),
            a.jobs.display(),
            report.display()
        ),
        "fix them and run the batch again: complete outputs are skipped",
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_parse_and_refuse_nonsense() {
        assert_eq!(parse_shard("0/2").unwrap(), (0, 2));
        assert_eq!(parse_shard(" 3 / 4 ").unwrap(), (3, 4));
        for bad in ["2/2", "1/0", "a/2", "1", "-1/2"] {
            assert!(parse_shard(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn jobs_become_the_command_line() {
        let v: Value = serde_json::from_str(
            r#"{"command": "render", "output": "a b.png", "size": 64, "boil": true, "glasses": false, "style_options": "(x: 1)"}"#,
        )
        .unwrap();
        let args = arg_vector(v.as_object().unwrap()).unwrap();
        // serde_json's map keeps keys sorted.
        assert_eq!(
            args,
            [
                "facetoon",
                "render",
                "--boil",
                "--output=a b.png",
                "--size=64",
                "--style-options=(x: 1)"
            ]
        );
        let v: Value = serde_json::from_str(r#"{"command": "detect"}"#).unwrap();
        assert!(arg_vector(v.as_object().unwrap()).is_err());
        let v: Value = serde_json::from_str(r#"{"command": "render", "size": [1, {}]}"#).unwrap();
        assert!(arg_vector(v.as_object().unwrap()).is_err());
    }

    #[test]
    fn the_hash_follows_the_job() {
        let a: Value = serde_json::from_str(r#"{"command": "render", "size": 64}"#).unwrap();
        let b: Value = serde_json::from_str(r#"{"size": 64, "command": "render"}"#).unwrap();
        let c: Value = serde_json::from_str(r#"{"command": "render", "size": 65}"#).unwrap();
        assert_eq!(job_hash(&a), job_hash(&b));
        assert_ne!(job_hash(&a), job_hash(&c));
        assert_eq!(
            record_path(Path::new("out/x.png")),
            Path::new("out/.facetoon-batch/x.png.json")
        );
    }
}
