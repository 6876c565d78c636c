//! fuzz-stable: mutates the fixtures and runs every chimesh command that
//! takes a file on each mutant, under time and memory limits. A panic, a
//! signal, an exit code outside {0, 1, 2}, a hang (past 10× the command's
//! median, at least a second, seen twice), a file that differs from itself,
//! a converted file that chimesh refuses to read back, or output left behind
//! by a failed write is a failure: the first mutant of each kind is saved
//! with a one-line description, and the exit code is 1.
//!
//! Usage: fuzz-stable --root REPO [--bin CHIMESH] [--seconds 60] [--seed 1]
//!        [--out DIR] [--mutants N] [--only I] [--mem-mib 2048]

mod exec;
mod jobs;
mod mutate;
mod rng;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::{Duration, Instant};

use exec::{Ending, Limits, Run};
use jobs::{Failure, Job, COMMANDS};
use rng::Rng;

struct Config {
    root: PathBuf,
    bin: PathBuf,
    seconds: f64,
    seed: u64,
    out: PathBuf,
    mutants: Option<u64>,
    only: Option<u64>,
    limits: Limits,
}

fn parse_args() -> Result<Config, String> {
    let mut kv = BTreeMap::new();
    let mut args = std::env::args().skip(1);
    while let Some(flag) = args.next() {
        let Some(name) = flag.strip_prefix("--") else {
            return Err(format!("unexpected argument `{flag}`"));
        };
        let value = args.next().ok_or(format!("{flag} needs a value"))?;
        kv.insert(name.to_string(), value);
    }
    let num = |name: &str, default: &str| -> Result<f64, String> {
        let v = kv.get(name).map(String::as_str).unwrap_or(default);
        v.parse()
            .map_err(|_| format!("--{name}: not a number: {v}"))
    };
    let root = PathBuf::from(kv.get("root").ok_or("--root REPO is required")?);
    let int = |name: &str| kv.get(name).map(|v| v.parse::<u64>()).transpose();
    let config = Config {
        bin: kv
            .get("bin")
            .map(PathBuf::from)
            .unwrap_or_else(|| root.join("target/release/chimesh")),
        out: kv
            .get("out")
            .map(PathBuf::from)
            .unwrap_or_else(|| root.join("fuzz-out")),
        seconds: num("seconds", "60")?,
        seed: int("seed")
            .map_err(|e| format!("--seed: {e}"))?
            .unwrap_or(1),
        mutants: int("mutants").map_err(|e| format!("--mutants: {e}"))?,
        only: int("only").map_err(|e| format!("--only: {e}"))?,
        limits: Limits {
            address_space: (num("mem-mib", "2048")? as u64) << 20,
            file_size: 1 << 30,
        },
        root,
    };
    if let Some(unknown) = kv.keys().find(|k| !KNOWN_FLAGS.contains(&k.as_str())) {
        return Err(format!("unknown flag --{unknown}"));
    }
    Ok(config)
}

const KNOWN_FLAGS: &[&str] = &[
    "root", "bin", "out", "seconds", "seed", "mutants", "only", "mem-mib",
];

/// The .poly fixtures that mesh; the others are refused on purpose.
const GOOD_DOMAINS: &[&str] = &["square_hole.poly", "two_holes_cw.poly"];

struct Seed {
    /// Relative to the repository root, as the descriptions name it.
    path: PathBuf,
    bytes: Vec<u8>,
    /// Made to be refused (the `err-*` fixtures and the bad domains).
    refused: bool,
}

/// The fixtures every mutant starts from, in a fixed order.
fn load_seeds(root: &Path) -> std::io::Result<Vec<Seed>> {
    let mut seeds = Vec::new();
    for (dir, ext) in [
        ("fixtures/io", None),
        ("fixtures/topology", None),
        ("fixtures/fuzz", None),
        ("fixtures/front", Some("poly")),
    ] {
        let mut files: Vec<PathBuf> = std::fs::read_dir(root.join(dir))?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.is_file() && !p.ends_with("README.md"))
            .filter(|p| ext.is_none_or(|x| p.extension().is_some_and(|e| e == x)))
            .collect();
        files.sort();
        for f in files {
            let name = f.file_name().unwrap_or_default().to_string_lossy();
            seeds.push(Seed {
                refused: name.starts_with("err-")
                    || (ext.is_some() && !GOOD_DOMAINS.contains(&&*name)),
                bytes: std::fs::read(&f)?,
                path: f.strip_prefix(root).unwrap_or(&f).to_path_buf(),
            });
        }
    }
    Ok(seeds)
}

impl Seed {
    fn is_domain(&self) -> bool {
        self.path.extension().is_some_and(|e| e == "poly")
    }
}

/// Per command: how runs ended, and their durations for the median.
#[derive(Default)]
struct CommandStats {
    exits: [u64; 3],
    failures: u64,
    untimely: u64,
    times: Vec<Duration>,
    median: Option<Duration>,
}

/// Until this many runs of a command finished, its limit is [`FIRST_LIMIT`].
const MEDIAN_AFTER: usize = 20;
const FIRST_LIMIT: Duration = Duration::from_secs(10);
const LIMIT_FLOOR: Duration = Duration::from_secs(1);

impl CommandStats {
    /// 10× the median run, at least a second: a slow machine is not a bug.
    fn limit(&self) -> Duration {
        self.median
            .map_or(FIRST_LIMIT, |m| (m * 10).max(LIMIT_FLOOR))
    }

    fn record(&mut self, run: &Run) {
        if let Ending::Exit(c @ 0..=2) = run.ending {
            self.exits[c as usize] += 1;
        }
        self.times.push(run.elapsed);
        // Recomputed now and then: sorting every time would cost more than the runs.
        let n = self.times.len();
        if n == MEDIAN_AFTER || n > MEDIAN_AFTER && (n.is_power_of_two() || n.is_multiple_of(256)) {
            let mut t = self.times.clone();
            let mid = t.len() / 2;
            self.median = Some(*t.select_nth_unstable(mid).1);
        }
    }
}

/// The mutant being run: its file, bytes and extension, and where it came from.
struct Current<'a> {
    file: &'a Path,
    bytes: &'a [u8],
    ext: &'a str,
    origin: String,
}

/// One kind of failure: how often, and the first mutant that showed it.
struct Found {
    runs: u64,
    saved: PathBuf,
}

struct Session {
    config: Config,
    seeds: Vec<Seed>,
    work: PathBuf,
    stats: Vec<CommandStats>,
    found: BTreeMap<String, Found>,
    runs: u64,
}

fn main() -> ExitCode {
    let config = match parse_args() {
        Ok(c) => c,
        Err(e) => {
            eprintln!("fuzz-stable: {e}");
            return ExitCode::from(2);
        }
    };
    match fuzz(config) {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::from(1),
        Err(e) => {
            eprintln!("fuzz-stable: {e}");
            ExitCode::from(2)
        }
    }
}

/// Runs the session; true when nothing failed.
fn fuzz(config: Config) -> std::io::Result<bool> {
    let seeds = load_seeds(&config.root)?;
    let work = std::env::temp_dir().join(format!("fuzz-stable-{}", std::process::id()));
    std::fs::create_dir_all(work.join("out"))?;
    std::fs::create_dir_all(&config.out)?;
    let mut s = Session {
        stats: COMMANDS.iter().map(|_| CommandStats::default()).collect(),
        found: BTreeMap::new(),
        runs: 0,
        config,
        seeds,
        work,
    };
    let start = Instant::now();
    let (first, last) = match s.config.only {
        Some(i) => (i, i + 1),
        None => (0, s.config.mutants.unwrap_or(u64::MAX)),
    };
    let mut index = first;
    while index < last && start.elapsed().as_secs_f64() < s.config.seconds {
        s.one_mutant(index)?;
        index += 1;
    }
    let _ = std::fs::remove_dir_all(&s.work);
    s.summary(index - first, start.elapsed());
    Ok(s.found.is_empty())
}

impl Session {
    /// Makes mutant `index` and runs every job on it.
    fn one_mutant(&mut self, index: u64) -> std::io::Result<()> {
        let (m, seed) = self.make(index);
        let ext = mutant_extension(&seed, &mut Rng::for_mutant(!self.config.seed, index));
        let file = self.work.join(format!("mutant.{ext}"));
        std::fs::write(&file, &m.bytes)?;
        let origin = format!(
            "found by tools/fuzz-stable --seed {} --only {index}: {}; {}",
            self.config.seed,
            seed.display(),
            m.ops.join(", ")
        );
        let seed_path = self.config.root.join(&seed);
        let out_dir = self.work.join("out");
        let current = Current {
            file: &file,
            bytes: &m.bytes,
            ext: &ext,
            origin,
        };
        for job in jobs::jobs_for(&file, &seed_path, &out_dir) {
            if let Some(f) = self.run_job(&job)? {
                self.keep(&job, f, &current)?;
            }
        }
        Ok(())
    }

    /// Mutant `index` of this session and the seed it came from.
    fn make(&self, index: u64) -> (mutate::Mutant, PathBuf) {
        let mut rng = Rng::for_mutant(self.config.seed, index);
        let seed = self.pick_seed(&mut rng);
        let others: Vec<&[u8]> = self.seeds.iter().map(|s| s.bytes.as_slice()).collect();
        (
            mutate::mutate(&seed.bytes, &others, &mut rng),
            seed.path.clone(),
        )
    }

    /// A seed: a domain one time in four (there are few, and a mutant of
    /// one costs a single run), a mesh file otherwise; within either, three
    /// times in four one that reads without error: mutating a file that is
    /// refused anyway mostly tests the same early check again.
    fn pick_seed(&self, rng: &mut Rng) -> &Seed {
        let domain = rng.one_in(4);
        let valid = !rng.one_in(4);
        let fits = |s: &&Seed| s.is_domain() == domain && (!valid || !s.refused);
        let pool: Vec<&Seed> = self.seeds.iter().filter(fits).collect();
        if pool.is_empty() {
            return &self.seeds[rng.below(self.seeds.len())];
        }
        pool[rng.below(pool.len())]
    }

    /// Runs a job (twice when it timed out: a busy machine must not pass
    /// for a hang) and judges it.
    fn run_job(&mut self, job: &Job) -> std::io::Result<Option<Failure>> {
        let stats = &self.stats[job.command];
        let limit = stats.limit();
        let stderr = self.work.join("stderr");
        let bin = &self.config.bin;
        let mut run = exec::run(bin, &job.args, &self.config.limits, limit, &stderr)?;
        if run.ending == Ending::TimedOut {
            self.stats[job.command].untimely += 1;
            run = exec::run(bin, &job.args, &self.config.limits, limit, &stderr)?;
        }
        self.runs += 1;
        let left = list_files(job)?;
        let mut failure = jobs::judge(job, &run, &left).map(|mut f| {
            if run.ending == Ending::TimedOut {
                f.detail = format!("no exit within {limit:?}, twice");
            }
            f
        });
        if failure.is_none() && run.ending == Ending::Exit(0) {
            failure = self.reread(job)?;
        }
        for f in &left {
            std::fs::remove_file(f)?;
        }
        let stats = &mut self.stats[job.command];
        if failure.is_some() {
            stats.failures += 1;
        }
        if run.ending != Ending::TimedOut {
            stats.record(&run);
        }
        Ok(failure)
    }

    /// A file `convert` wrote must read back: `check` on it may find
    /// problems (exit 1) but must not refuse it (exit 2) or fail otherwise.
    fn reread(&mut self, job: &Job) -> std::io::Result<Option<Failure>> {
        let Some(check) = jobs::reread_job(job) else {
            return Ok(None);
        };
        let limit = self.stats[check.command].limit();
        let stderr = self.work.join("stderr");
        let run = exec::run(
            &self.config.bin,
            &check.args,
            &self.config.limits,
            limit,
            &stderr,
        )?;
        self.runs += 1;
        let failure = jobs::judge(&check, &run, &[]).or_else(|| {
            (run.ending == Ending::Exit(2)).then(|| Failure {
                kind: "check: refuses it".into(),
                detail: run.stderr.lines().next().unwrap_or("").to_string(),
            })
        });
        Ok(failure.map(|f| Failure {
            kind: format!(
                "{}: its output, read back by {}",
                COMMANDS[job.command], f.kind
            ),
            detail: f.detail,
        }))
    }

    /// Saves the first mutant of each kind of failure with its description.
    fn keep(&mut self, job: &Job, f: Failure, m: &Current) -> std::io::Result<()> {
        if let Some(found) = self.found.get_mut(&f.kind) {
            found.runs += 1;
            return Ok(());
        }
        let stem = format!(
            "{}-{:03}-{}",
            self.config.seed,
            self.found.len() + 1,
            COMMANDS[job.command]
        );
        let saved = self.config.out.join(format!("{stem}.{}", m.ext));
        std::fs::write(&saved, m.bytes)?;
        let line = format!(
            "chimesh {}: {}{}{} | {}\n",
            self.command_line(job, m.file, &saved),
            f.kind,
            if f.detail.is_empty() { "" } else { ": " },
            f.detail,
            m.origin
        );
        std::fs::write(self.config.out.join(format!("{stem}.txt")), &line)?;
        eprint!("FAIL {line}");
        self.found.insert(f.kind, Found { runs: 1, saved });
        Ok(())
    }

    /// The job's command line as it would run on the saved mutant, with
    /// `$OUT` for the scratch directory of the files it writes.
    fn command_line(&self, job: &Job, mutant: &Path, saved: &Path) -> String {
        let args: Vec<String> = job
            .args
            .iter()
            .map(|a| {
                let a = Path::new(a);
                if a == mutant {
                    return saved.display().to_string();
                }
                match a.strip_prefix(self.work.join("out")) {
                    Ok(rest) => format!("$OUT/{}", rest.display()),
                    Err(_) => a.display().to_string(),
                }
            })
            .collect();
        args.join(" ")
    }

    fn summary(&self, mutants: u64, elapsed: Duration) {
        let secs = elapsed.as_secs_f64();
        println!(
            "fuzz-stable --seed {}: {} runs on {mutants} mutants of {} seeds in {secs:.1} s ({:.0} runs/s)",
            self.config.seed,
            self.runs,
            self.seeds.len(),
            self.runs as f64 / secs
        );
        println!(
            "{:<16}{:>8}{:>8}{:>8}{:>8}{:>10}{:>11}",
            "command", "exit 0", "exit 1", "exit 2", "failed", "median", "timeouts"
        );
        for (name, s) in COMMANDS.iter().zip(&self.stats) {
            let median = s
                .median
                .map_or("-".into(), |m| format!("{:.1}ms", m.as_secs_f64() * 1e3));
            println!(
                "{name:<16}{:>8}{:>8}{:>8}{:>8}{median:>10}{:>11}",
                s.exits[0], s.exits[1], s.exits[2], s.failures, s.untimely
            );
        }
        println!("failures: {} kinds", self.found.len());
        for (kind, f) in &self.found {
            println!("  {kind}: {} runs, e.g. {}", f.runs, f.saved.display());
        }
    }
}

/// The seed's extension, or one time in sixteen the other mesh format's:
/// what a reader does with the wrong format.
fn mutant_extension(seed: &Path, rng: &mut Rng) -> String {
    let ext = seed.extension().unwrap_or_default().to_string_lossy();
    match &*ext {
        "ply" if rng.one_in(16) => "obj".into(),
        "obj" if rng.one_in(16) => "ply".into(),
        _ => ext.into_owned(),
    }
}

/// The files a job left in its output directory.
fn list_files(job: &Job) -> std::io::Result<Vec<PathBuf>> {
    let Some((dir, _)) = &job.writes else {
        return Ok(Vec::new());
    };
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .collect();
    files.sort();
    Ok(files)
}
