//! `fmi-fuzz`: seeded FMI 2.0 call-sequence fuzzer over every `build/fmus/*.fmu`.
//!
//! ```text
//! fmi-fuzz [--seconds N] [--sequences N] [--seed S] [--fmu ID] [--dir DIR] [--batch N]
//!          [--no-fork] [--hostile-handles] [--call-timeout-ms MS]
//! fmi-fuzz --replay SEQUENCE_SEED --fmu ID [--keep MASK] [--trace]
//! ```
//!
//! For each FMU, sequences are run in batches in child processes (this same binary with
//! `--child`), so a crash is reported with the seed of the sequence that caused it instead of
//! ending the run; a watchdog thread in the child reports any FMI call that takes longer than
//! `--call-timeout-ms` (default 5000) as a hang, and the parent kills a child that goes silent.
//! `--seconds` and `--sequences` bound the work per FMU (whichever comes first; default 2000
//! sequences). Each failure is shrunk to a minimal call sequence (actions are dropped while the
//! same failure still occurs) and printed with the command that replays it. The exit status
//! is non-zero if anything failed.
//!
//! `--no-fork` runs everything in this process (for valgrind); a crash then ends the run.
//! `--coverage` prints, per FMU, which statuses each function returned in each state.
//! `--hostile-handles` also passes other FMUs' component and FMU-state pointers (outside the
//! standard's contract: off by default).

use std::collections::BTreeMap;
use std::io::{BufRead, BufReader, Write};
use std::path::PathBuf;
use std::process::{Command, ExitCode, Stdio};
use std::sync::atomic::Ordering;
use std::sync::mpsc;
use std::time::{Duration, Instant};

use seatvib_reliability::fmu::{discover, fmu_dir, Fmu};
use seatvib_reliability::fuzz::{
    self, clock, generate, sequence_seed, Coverage, Runner, WATCH_ACTION, WATCH_CALL_START,
    WATCH_SEED,
};

#[derive(Clone, Debug)]
struct Args {
    seconds: Option<f64>,
    sequences: Option<u64>,
    seed: u64,
    fmu: Option<String>,
    dir: PathBuf,
    batch: u64,
    no_fork: bool,
    hostile: bool,
    call_timeout_ms: u64,
    child: bool,
    first: u64,
    count: u64,
    replay: Option<u64>,
    keep: Option<String>,
    trace: bool,
    coverage: bool,
}

fn parse_args() -> Result<Args, String> {
    let mut a = Args {
        seconds: None,
        sequences: None,
        seed: 1,
        fmu: None,
        dir: fmu_dir(),
        batch: 1000,
        no_fork: false,
        hostile: false,
        call_timeout_ms: 5000,
        child: false,
        first: 0,
        count: 0,
        replay: None,
        keep: None,
        trace: false,
        coverage: false,
    };
    let mut it = std::env::args().skip(1);
    while let Some(arg) = it.next() {
        let mut value = |name: &str| it.next().ok_or(format!("{name} needs a value"));
        match arg.as_str() {
            "--seconds" => a.seconds = Some(value(&arg)?.parse().map_err(|e| format!("{e}"))?),
            "--sequences" => a.sequences = Some(value(&arg)?.parse().map_err(|e| format!("{e}"))?),
            "--seed" => a.seed = value(&arg)?.parse().map_err(|e| format!("{e}"))?,
            "--fmu" => a.fmu = Some(value(&arg)?),
            "--dir" => a.dir = PathBuf::from(value(&arg)?),
            "--batch" => a.batch = value(&arg)?.parse().map_err(|e| format!("{e}"))?,
            "--call-timeout-ms" => {
                a.call_timeout_ms = value(&arg)?.parse().map_err(|e| format!("{e}"))?
            }
            "--no-fork" => a.no_fork = true,
            "--hostile-handles" => a.hostile = true,
            "--child" => a.child = true,
            "--first" => a.first = value(&arg)?.parse().map_err(|e| format!("{e}"))?,
            "--count" => a.count = value(&arg)?.parse().map_err(|e| format!("{e}"))?,
            "--replay" => a.replay = Some(value(&arg)?.parse().map_err(|e| format!("{e}"))?),
            "--keep" => a.keep = Some(value(&arg)?),
            "--trace" => a.trace = true,
            "--coverage" => a.coverage = true,
            "-h" | "--help" => {
                println!(
                    "fmi-fuzz [--seconds N] [--sequences N] [--seed S] [--fmu ID] [--dir DIR] \
                     [--batch N] [--no-fork] [--hostile-handles] [--call-timeout-ms MS]\n\
                     fmi-fuzz --replay SEQUENCE_SEED --fmu ID [--keep MASK] [--trace]"
                );
                std::process::exit(0);
            }
            other => return Err(format!("unknown argument {other}")),
        }
    }
    if a.batch == 0 {
        a.batch = 1;
    }
    Ok(a)
}

fn mask_to_hex(mask: &[bool]) -> String {
    mask.chunks(4)
        .map(|c| {
            let v = c
                .iter()
                .enumerate()
                .fold(0u8, |acc, (i, &b)| acc | (u8::from(b) << i));
            char::from_digit(u32::from(v), 16).unwrap_or('0')
        })
        .collect()
}

fn hex_to_mask(hex: &str, len: usize) -> Vec<bool> {
    let mut out = Vec::with_capacity(len);
    for ch in hex.chars() {
        let v = ch.to_digit(16).unwrap_or(15);
        for i in 0..4 {
            out.push(v & (1 << i) != 0);
        }
    }
    out.resize(len, false);
    out
}

fn start_watchdog(timeout_ms: u64) {
    std::thread::spawn(move || loop {
        std::thread::sleep(Duration::from_millis(50));
        let start = WATCH_CALL_START.load(Ordering::Relaxed);
        if start != 0 && clock() + 1 > start + timeout_ms {
            let mut out = std::io::stdout().lock();
            let _ = writeln!(
                out,
                "H {} {}",
                WATCH_SEED.load(Ordering::Relaxed),
                WATCH_ACTION.load(Ordering::Relaxed)
            );
            let _ = out.flush();
            eprintln!("fmi-fuzz: an FMI call took more than {timeout_ms} ms: hang");
            std::process::abort();
        }
    });
}

fn load_all(args: &Args) -> Result<Vec<Fmu>, String> {
    discover(&args.dir)?.iter().map(|p| Fmu::load(p)).collect()
}

fn find(fmus: &[Fmu], id: &str) -> Result<usize, String> {
    fmus.iter()
        .position(|f| f.id() == id)
        .ok_or(format!("no FMU {id} in the FMU directory"))
}

/// `--child`: runs sequences `first .. first + count` of one FMU, reporting on stdout.
fn child(args: &Args) -> Result<ExitCode, String> {
    let fmus = load_all(args)?;
    let id = args.fmu.clone().ok_or("--child needs --fmu")?;
    let k = find(&fmus, &id)?;
    start_watchdog(args.call_timeout_ms);
    let mut runner = Runner::new(&fmus[k], &fmus, args.hostile);
    let mut out = std::io::stdout().lock();
    for n in args.first..args.first + args.count {
        let seed = sequence_seed(args.seed, &id, n);
        let o = runner.run(seed, None, false);
        match o.failure {
            None => writeln!(out, "D {}", o.calls),
            Some(f) => writeln!(
                out,
                "F {n} {seed} {}\nS {}\nM {}",
                o.calls,
                f.signature.replace('\n', " "),
                f.message.replace('\n', " ")
            ),
        }
        .and_then(|_| out.flush())
        .map_err(|e| e.to_string())?;
    }
    for line in runner.coverage.lines() {
        writeln!(out, "{line}").map_err(|e| e.to_string())?;
    }
    writeln!(out, "END").map_err(|e| e.to_string())?;
    runner.close(&fmus);
    Ok(ExitCode::SUCCESS)
}

/// `--replay`: one sequence (optionally a subset), exit 1 if it fails.
fn replay(args: &Args, seed: u64) -> Result<ExitCode, String> {
    let fmus = load_all(args)?;
    let id = args.fmu.clone().ok_or("--replay needs --fmu")?;
    let k = find(&fmus, &id)?;
    start_watchdog(args.call_timeout_ms);
    let n = generate(seed, &fmus[k].md, args.hostile).len();
    let mask = args.keep.as_ref().map(|h| hex_to_mask(h, n));
    let mut runner = Runner::new(&fmus[k], &fmus, args.hostile);
    if args.trace {
        // Each action is printed before it runs, so a crash still shows the calls before it.
        runner.stream = true;
        let o = runner.run(seed, mask.as_deref(), true);
        if let Some(f) = &o.failure {
            println!("S {}", f.signature);
            println!("M {}", f.message);
            return Ok(ExitCode::from(1));
        }
        println!("PASS");
        return Ok(ExitCode::SUCCESS);
    }
    let o = runner.run(seed, mask.as_deref(), false);
    runner.close(&fmus);
    match o.failure {
        Some(f) => {
            println!("S {}", f.signature);
            println!("M {}", f.message);
            Ok(ExitCode::from(1))
        }
        None => {
            println!("PASS");
            Ok(ExitCode::SUCCESS)
        }
    }
}

/// A failure found by the parent.
#[derive(Clone, Debug)]
struct Found {
    fmu: String,
    sequence: u64,
    seed: u64,
    signature: String,
    message: String,
}

/// Result of one replay in a child process.
#[derive(Clone, Debug, PartialEq)]
enum Replay {
    Pass,
    Fail(String),
    Crash(String),
    Hang,
}

fn exe() -> PathBuf {
    std::env::current_exe().unwrap_or_else(|_| PathBuf::from("fmi-fuzz"))
}

fn common_args(args: &Args, id: &str) -> Vec<String> {
    let mut v = vec![
        "--dir".to_string(),
        args.dir.display().to_string(),
        "--fmu".to_string(),
        id.to_string(),
        "--seed".to_string(),
        args.seed.to_string(),
        "--call-timeout-ms".to_string(),
        args.call_timeout_ms.to_string(),
    ];
    if args.hostile {
        v.push("--hostile-handles".into());
    }
    v
}

fn replay_in_child(
    args: &Args,
    id: &str,
    seed: u64,
    mask: Option<&[bool]>,
    trace: bool,
) -> (Replay, String) {
    let mut cmd = Command::new(exe());
    cmd.args(common_args(args, id))
        .arg("--replay")
        .arg(seed.to_string());
    if let Some(m) = mask {
        cmd.arg("--keep").arg(mask_to_hex(m));
    }
    if trace {
        cmd.arg("--trace");
    }
    let output = match cmd.stderr(Stdio::null()).output() {
        Ok(o) => o,
        Err(e) => return (Replay::Crash(format!("cannot run: {e}")), String::new()),
    };
    let text = String::from_utf8_lossy(&output.stdout).into_owned();
    let sig = text
        .lines()
        .find_map(|l| l.strip_prefix("S "))
        .map(str::to_string);
    let result = if text.lines().any(|l| l.starts_with("H ")) {
        Replay::Hang
    } else if output.status.success() {
        Replay::Pass
    } else if let Some(sig) = sig {
        Replay::Fail(sig)
    } else {
        Replay::Crash(describe_exit(&output.status))
    };
    (result, text)
}

fn describe_exit(status: &std::process::ExitStatus) -> String {
    use std::os::unix::process::ExitStatusExt;
    match (status.code(), status.signal()) {
        (_, Some(sig)) => format!("killed by signal {sig}"),
        (Some(code), _) => format!("exit code {code}"),
        _ => "unknown exit".into(),
    }
}

/// Drops actions while `fails(mask)` stays true; returns the minimal mask.
fn shrink(len: usize, mut fails: impl FnMut(&[bool]) -> bool, max_tries: usize) -> Vec<bool> {
    let mut mask = vec![true; len];
    let mut tries = 0;
    let mut chunk = len.div_ceil(2).max(1);
    loop {
        let mut changed = false;
        let mut start = 0;
        while start < len && tries < max_tries {
            let end = (start + chunk).min(len);
            if mask[start..end].iter().any(|&b| b) {
                let mut candidate = mask.clone();
                candidate[start..end].iter_mut().for_each(|b| *b = false);
                tries += 1;
                if fails(&candidate) {
                    mask = candidate;
                    changed = true;
                }
            }
            start = end;
        }
        if tries >= max_tries || (chunk == 1 && !changed) {
            break;
        }
        if !changed {
            chunk = (chunk / 2).max(1);
        }
    }
    mask
}

#[derive(Default)]
struct Tally {
    sequences: u64,
    calls: u64,
    failures: u64,
    coverage: Coverage,
    seconds: f64,
}

/// Runs the batches of one FMU in child processes.
fn fuzz_fmu_forked(args: &Args, id: &str, found: &mut Vec<Found>) -> Tally {
    let mut t = Tally::default();
    let started = Instant::now();
    let limit = args.sequences.unwrap_or(if args.seconds.is_some() {
        u64::MAX
    } else {
        2000
    });
    let mut next = 0u64;
    while next < limit {
        if args
            .seconds
            .is_some_and(|s| started.elapsed().as_secs_f64() >= s)
        {
            break;
        }
        let count = args.batch.min(limit - next);
        let mut child = match Command::new(exe())
            .args(common_args(args, id))
            .arg("--child")
            .arg("--first")
            .arg(next.to_string())
            .arg("--count")
            .arg(count.to_string())
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
        {
            Ok(c) => c,
            Err(e) => {
                eprintln!("fmi-fuzz: cannot start a child: {e}");
                t.failures += 1;
                break;
            }
        };
        let stdout = child.stdout.take().expect("piped stdout");
        let (tx, rx) = mpsc::channel::<String>();
        let reader = std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines() {
                let Ok(line) = line else { break };
                if tx.send(line).is_err() {
                    break;
                }
            }
        });
        let mut done = 0u64;
        let mut ended = false;
        let mut hang = false;
        let mut pending: Option<(u64, u64)> = None;
        let mut sig = String::new();
        let silence = Duration::from_millis(args.call_timeout_ms * 4 + 20_000);
        loop {
            if args
                .seconds
                .is_some_and(|s| started.elapsed().as_secs_f64() >= s + 30.0)
            {
                let _ = child.kill();
                break;
            }
            match rx.recv_timeout(silence) {
                Ok(line) => {
                    if let Some(rest) = line.strip_prefix("D ") {
                        done += 1;
                        t.calls += rest.trim().parse::<u64>().unwrap_or(0);
                    } else if let Some(rest) = line.strip_prefix("F ") {
                        done += 1;
                        let p: Vec<u64> = rest
                            .split_whitespace()
                            .filter_map(|x| x.parse().ok())
                            .collect();
                        if let [n, seed, calls] = p[..] {
                            t.calls += calls;
                            pending = Some((n, seed));
                        }
                    } else if let Some(s) = line.strip_prefix("S ") {
                        sig = s.to_string();
                    } else if let Some(m) = line.strip_prefix("M ") {
                        if let Some((n, seed)) = pending.take() {
                            t.failures += 1;
                            found.push(Found {
                                fmu: id.to_string(),
                                sequence: n,
                                seed,
                                signature: std::mem::take(&mut sig),
                                message: m.to_string(),
                            });
                        }
                    } else if line.starts_with("C ") {
                        t.coverage.add_line(&line);
                    } else if line.starts_with("H ") {
                        hang = true;
                    } else if line == "END" {
                        ended = true;
                    }
                }
                Err(mpsc::RecvTimeoutError::Timeout) => {
                    hang = true;
                    let _ = child.kill();
                    break;
                }
                Err(mpsc::RecvTimeoutError::Disconnected) => break,
            }
        }
        let status = child.wait();
        let _ = reader.join();
        t.sequences += done;
        // Killed at the hard limit (the time budget plus 30 s) without a hang: not a failure.
        let cut_short = !hang
            && args
                .seconds
                .is_some_and(|s| started.elapsed().as_secs_f64() >= s + 30.0);
        if !ended && !cut_short {
            // A crash or a hang in sequence `next + done`.
            let n = next + done;
            let seed = sequence_seed(args.seed, id, n);
            let what = if hang {
                "hang (an FMI call did not return)".to_string()
            } else {
                format!(
                    "crash ({})",
                    status
                        .map(|s| describe_exit(&s))
                        .unwrap_or_else(|e| e.to_string())
                )
            };
            t.failures += 1;
            t.sequences += 1;
            found.push(Found {
                fmu: id.to_string(),
                sequence: n,
                seed,
                signature: what.clone(),
                message: what,
            });
            next = n + 1;
        } else {
            next += done.max(1);
        }
        if cut_short {
            break;
        }
    }
    t.seconds = started.elapsed().as_secs_f64();
    t
}

/// Runs one FMU in this process.
fn fuzz_fmu_inline(args: &Args, fmus: &[Fmu], k: usize, found: &mut Vec<Found>) -> Tally {
    let mut t = Tally::default();
    let started = Instant::now();
    let id = fmus[k].id().to_string();
    let limit = args.sequences.unwrap_or(if args.seconds.is_some() {
        u64::MAX
    } else {
        2000
    });
    let mut runner = Runner::new(&fmus[k], fmus, args.hostile);
    for n in 0..limit {
        if args
            .seconds
            .is_some_and(|s| started.elapsed().as_secs_f64() >= s)
        {
            break;
        }
        let seed = sequence_seed(args.seed, &id, n);
        let o = runner.run(seed, None, false);
        t.sequences += 1;
        t.calls += o.calls;
        if let Some(f) = o.failure {
            t.failures += 1;
            found.push(Found {
                fmu: id.clone(),
                sequence: n,
                seed,
                signature: f.signature,
                message: f.message,
            });
        }
    }
    t.coverage = runner.coverage.clone();
    runner.close(fmus);
    t.seconds = started.elapsed().as_secs_f64();
    t
}

fn report_failure(args: &Args, fmus: &[Fmu], f: &Found) {
    let Ok(k) = find(fmus, &f.fmu) else { return };
    let actions = generate(f.seed, &fmus[k].md, args.hostile);
    let n = actions.len();
    println!(
        "\n--- FAILURE in {} sequence {} (seed {}) ---",
        f.fmu, f.sequence, f.seed
    );
    println!("  {}", f.signature);
    println!("  {}", f.message);
    let target = f.signature.clone();
    let is_crash = target.starts_with("crash") || target.starts_with("hang");
    let (mask, trace) = if args.no_fork {
        let mut runner = Runner::new(&fmus[k], fmus, args.hostile);
        let mask = shrink(
            n,
            |m| {
                runner
                    .run(f.seed, Some(m), false)
                    .failure
                    .is_some_and(|x| x.signature == target)
            },
            400,
        );
        let o = runner.run(f.seed, Some(&mask), true);
        runner.close(fmus);
        (mask, o.trace.join("\n"))
    } else {
        let same = |r: &Replay| match r {
            Replay::Fail(s) => *s == target,
            Replay::Crash(_) => target.starts_with("crash"),
            Replay::Hang => target.starts_with("hang"),
            Replay::Pass => false,
        };
        let mask = shrink(
            n,
            |m| same(&replay_in_child(args, &f.fmu, f.seed, Some(m), false).0),
            if target.starts_with("hang") {
                30
            } else if is_crash {
                150
            } else {
                400
            },
        );
        let (_, text) = replay_in_child(args, &f.fmu, f.seed, Some(&mask), true);
        (mask, text)
    };
    let kept = mask.iter().filter(|&&b| b).count();
    println!("  minimal failing call sequence ({kept} of {n} actions):");
    for line in trace
        .lines()
        .filter(|l| l.starts_with('#') && !l.contains(" > "))
    {
        println!("    {line}");
    }
    println!("  abstract actions:");
    print!("{}", fuzz::describe_actions(&actions, Some(&mask)));
    println!(
        "  replay: fmi-fuzz --replay {} --fmu {} --keep {} --trace{}",
        f.seed,
        f.fmu,
        mask_to_hex(&mask),
        if args.hostile {
            " --hostile-handles"
        } else {
            ""
        }
    );
}

/// Prints which statuses each function returned in each state (O=OK, D=Discard, E=Error,
/// F=Fatal).
fn print_coverage(id: &str, c: &Coverage) {
    use seatvib_reliability::ffi::FUNCTIONS;
    use seatvib_reliability::oracle::St;
    println!(
        "\ncoverage of {id} (statuses returned per state; O OK, D Discard, E Error, F Fatal):"
    );
    let states = [
        St::Instantiated,
        St::InitializationMode,
        St::StepComplete,
        St::Terminated,
        St::Error,
        St::Fatal,
    ];
    let head: Vec<String> = states
        .iter()
        .map(|s| format!("{:>12.12}", format!("{s:?}")))
        .collect();
    println!("  {:<30}{}", "function", head.join(""));
    for (f, name) in FUNCTIONS.iter().enumerate() {
        let cells: Vec<String> = states
            .iter()
            .map(|&st| {
                let counts = c.counts[f][st as usize];
                let marks: String = [(0, 'O'), (2, 'D'), (3, 'E'), (4, 'F')]
                    .iter()
                    .filter(|(i, _)| counts[*i] > 0)
                    .map(|(_, m)| *m)
                    .collect();
                format!(
                    "{:>12}",
                    if marks.is_empty() {
                        "-".to_string()
                    } else {
                        marks
                    }
                )
            })
            .collect();
        println!("  {name:<30}{}", cells.join(""));
    }
}

fn parent(args: &Args) -> Result<ExitCode, String> {
    let fmus = load_all(args)?;
    let ids: Vec<String> = fmus
        .iter()
        .map(|f| f.id().to_string())
        .filter(|id| args.fmu.as_ref().is_none_or(|w| w == id))
        .collect();
    if ids.is_empty() {
        return Err("no FMU selected".into());
    }
    println!(
        "fmi-fuzz: seed {}, {} FMU(s) from {}: {}{}",
        args.seed,
        ids.len(),
        args.dir.display(),
        ids.join(", "),
        if args.no_fork { " (in-process)" } else { "" }
    );
    if args.no_fork {
        start_watchdog(args.call_timeout_ms);
    }
    let mut found = Vec::new();
    let mut rows = Vec::new();
    for id in &ids {
        let t = if args.no_fork {
            fuzz_fmu_inline(args, &fmus, find(&fmus, id)?, &mut found)
        } else {
            fuzz_fmu_forked(args, id, &mut found)
        };
        println!(
            "  {id}: {} sequences, {} calls, {} failures, {:.1} s",
            t.sequences, t.calls, t.failures, t.seconds
        );
        rows.push((id.clone(), t));
    }
    // Group failures by signature; shrink and print the first of each.
    let mut groups: BTreeMap<(String, String), (usize, Found)> = BTreeMap::new();
    for f in &found {
        groups
            .entry((f.fmu.clone(), f.signature.clone()))
            .and_modify(|g| g.0 += 1)
            .or_insert((1, f.clone()));
    }
    for ((_, _), (count, f)) in groups.iter().take(12) {
        report_failure(args, &fmus, f);
        println!("  ({count} sequence(s) failed with this signature)");
    }
    println!("\n| FMU | sequences | calls | (function, state) pairs | (function, state, status) cases | failures | time |");
    println!("|---|---:|---:|---:|---:|---:|---:|");
    let mut total = (0u64, 0u64, 0u64);
    let (mut checked, mut me) = (0u64, 0u64);
    let (mut ct, mut ct_ok) = (0u64, 0u64);
    for (id, t) in &rows {
        let (a, m) = t.coverage.me_calls();
        checked += a;
        me += m;
        let (c, o) = t.coverage.continuous_time_calls();
        ct += c;
        ct_ok += o;
        println!(
            "| {id} | {} | {} | {} | {} | {} | {:.0} s |",
            t.sequences,
            t.calls,
            t.coverage.pairs(),
            t.coverage.cases(),
            t.failures,
            t.seconds
        );
        total.0 += t.sequences;
        total.1 += t.calls;
        total.2 += t.failures;
    }
    if args.coverage {
        for (id, t) in &rows {
            print_coverage(id, &t.coverage);
        }
    }
    println!(
        "fmi-fuzz: {} sequences, {} calls, {} failures ({} distinct); Model Exchange: {} of {} \
         checked calls ({:.1} %) to ME functions or in event/continuous-time mode; {} in \
         continuous-time mode ({} returned fmi2OK)",
        total.0,
        total.1,
        total.2,
        groups.len(),
        me,
        checked,
        100.0 * me as f64 / checked.max(1) as f64,
        ct,
        ct_ok
    );
    Ok(if total.2 == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

fn main() -> ExitCode {
    let args = match parse_args() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("fmi-fuzz: {e}");
            return ExitCode::from(2);
        }
    };
    let result = if let Some(seed) = args.replay {
        replay(&args, seed)
    } else if args.child {
        child(&args)
    } else {
        parent(&args)
    };
    result.unwrap_or_else(|e| {
        eprintln!("fmi-fuzz: {e}");
        ExitCode::from(2)
    })
}
