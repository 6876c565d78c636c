//! The commands run on each mutant, and what counts as a failure.

use std::ffi::OsString;
use std::path::{Path, PathBuf};

use crate::exec::{Ending, Run};

/// Every command the fuzzer runs, in the order of the summary table.
pub const COMMANDS: &[&str] = &[
    "check",
    "info",
    "info-json",
    "convert-ply",
    "convert-ply-le",
    "convert-ply-be",
    "convert-obj",
    "canon",
    "canon-p1",
    "diff-self",
    "diff-seed",
    "diff-tol",
    "view",
    "mesh",
];

/// One chimesh invocation.
pub struct Job {
    /// Index into [`COMMANDS`].
    pub command: usize,
    pub args: Vec<OsString>,
    /// A directory the command writes into, empty before the run: after a
    /// failure it must still be empty, after a success hold only `output`.
    pub writes: Option<(PathBuf, PathBuf)>,
}

fn job(command: &str, args: &[&Path]) -> Job {
    Job {
        command: COMMANDS
            .iter()
            .position(|c| *c == command)
            .expect("a listed command"),
        args: args.iter().map(|a| a.as_os_str().to_owned()).collect(),
        writes: None,
    }
}

/// The jobs for `mutant`, a mutation of `seed`; `out` is an empty directory
/// for the files commands write.
pub fn jobs_for(mutant: &Path, seed: &Path, out: &Path) -> Vec<Job> {
    let p = |s: &'static str| Path::new(s);
    if mutant.extension().is_some_and(|e| e == "poly") {
        return vec![job("mesh", &[p("mesh"), mutant])];
    }
    let mut jobs = vec![
        job("check", &[p("check"), mutant]),
        job("info", &[p("info"), mutant]),
        job("info-json", &[p("info"), p("--json"), mutant]),
        job("canon", &[p("canon"), mutant]),
        // One significant digit: most vertices tie on the sort key, and the
        // exact and neighbour tie-breaks do the work.
        job("canon-p1", &[p("canon"), p("--precision"), p("1"), mutant]),
        job("diff-self", &[p("diff"), mutant, mutant]),
        job("diff-seed", &[p("diff"), mutant, seed]),
        // A tolerance as large as the fixtures: every vertex is a candidate
        // match of every other.
        job("diff-tol", &[p("diff"), p("--tol"), p("10"), mutant, seed]),
    ];
    for (to, name) in [
        ("ply", "c.ply"),
        ("ply-le", "c.ply"),
        ("ply-be", "c.ply"),
        ("obj", "c.obj"),
    ] {
        let target = out.join(name);
        let mut j = job(
            &format!("convert-{to}"),
            &[p("convert"), mutant, &target, p("--to"), Path::new(to)],
        );
        j.writes = Some((out.to_path_buf(), target));
        jobs.push(j);
    }
    let svg = out.join("v.svg");
    let mut view = job("view", &[p("view"), mutant, p("-o"), &svg]);
    view.writes = Some((out.to_path_buf(), svg));
    jobs.push(view);
    jobs
}

/// `check` on the file a `convert` job wrote.
pub fn reread_job(convert: &Job) -> Option<Job> {
    if !COMMANDS[convert.command].starts_with("convert") {
        return None;
    }
    let (_, output) = convert.writes.as_ref()?;
    Some(job("check", &[Path::new("check"), output]))
}

/// A failure: `kind` groups runs of the same bug, `detail` says what happened.
pub struct Failure {
    pub kind: String,
    pub detail: String,
}

/// What is wrong with a finished run, if anything. `left` lists the files
/// found in the job's output directory afterwards.
pub fn judge(job: &Job, run: &Run, left: &[PathBuf]) -> Option<Failure> {
    let name = COMMANDS[job.command];
    let fail = |kind: String, detail: String| {
        Some(Failure {
            kind: format!("{name}: {kind}"),
            detail,
        })
    };
    if let Some((kind, detail)) = panic_of(&run.stderr) {
        return fail(kind, detail);
    }
    match run.ending {
        Ending::TimedOut => return fail("hang".into(), String::new()),
        Ending::Signal(s) => {
            let oom = run.stderr.contains("memory allocation of");
            let what = if oom { "out of memory, " } else { "" };
            return fail(
                format!("{what}killed by signal {s}"),
                first_line(&run.stderr),
            );
        }
        Ending::Exit(c) if !(0..=2).contains(&c) => {
            return fail(format!("exit {c}"), first_line(&run.stderr))
        }
        Ending::Exit(1) if name == "diff-self" => {
            return fail("a file differs from itself".into(), String::new())
        }
        Ending::Exit(_) => {}
    }
    let (_, output) = job.writes.as_ref()?;
    let ok = run.ending == Ending::Exit(0);
    // A success may also leave the companions it names on stderr (the `.mtl`
    // that carries an OBJ's texture links: "wrote DIR/out.mtl").
    let announced = |f: &PathBuf| {
        let line = format!("wrote {}", f.display());
        run.stderr
            .lines()
            .any(|l| l.trim_start_matches("chimesh: ") == line)
    };
    let stray: Vec<&PathBuf> = left
        .iter()
        .filter(|f| !ok || (*f != output && !announced(f)))
        .collect();
    if stray.is_empty() {
        return None;
    }
    let names: Vec<String> = stray
        .iter()
        .map(|f| {
            f.file_name()
                .unwrap_or_default()
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    let when = if ok { "success" } else { "failure" };
    fail(
        format!("files left after {when}"),
        format!("{} ({})", names.join(", "), first_line(&run.stderr)),
    )
}

/// A panic's location (the kind: one bug, whatever the mutant) and message.
fn panic_of(stderr: &str) -> Option<(String, String)> {
    let at = stderr.find("panicked at ")?;
    let rest = &stderr[at + "panicked at ".len()..];
    let mut lines = rest.lines();
    let location = lines.next().unwrap_or("").trim_end_matches(':');
    let message = lines.next().unwrap_or("").to_string();
    Some((format!("panic at {location}"), message))
}

fn first_line(s: &str) -> String {
    s.lines().next().unwrap_or("").to_string()
}
