//! `native-master`: times the packaged FMUs through their C API as a native master calls them.
//!
//! Usage: `native-master [--runs N] [--fmu-dir DIR] [--native-dir DIR] [--quick]
//! [--only SECTION]` (sections `single loop vehicles variable rk4 scale portable fmi3`). Prints progress to stderr and
//! one `ROW\tname\tmedian\tmin\tmax\tunit\ttarget\tmet` line per result to stdout (gathered
//! into one table by `scripts/bench.sh`). Every number is the median and min-max over `N`
//! timed runs (default 7) after one warm-up run.
//!
//! Sections: each FMU alone (doStep; setReal+doStep+getReal of all its Real inputs and
//! outputs; for the plant also a Model Exchange stage, fmi2SetContinuousStates +
//! fmi2GetDerivatives), the plant + controller loop, the vehicle + plant + controller loop (for each
//! vehicle archive present), 1/10/100/1000 plant instances stepped together and the memory per
//! instance, variable step sizes (first step at a new h, later steps, 20 step sizes cycled),
//! the RK4 peer against the exact zero-order hold, and (`portable`, when `--native-dir` holds
//! archives: `scripts/build_fmus.sh --native` writes build/fmus-native) the doStep time of every
//! FMU of `--fmu-dir` (the shipped glibc 2.17 build) beside the same FMU built natively, the
//! runs of the two interleaved, and their ratio (target: shipped within 5 % of native), and
//! (`fmi3`, when `--fmu-dir`/fmi3 holds the FMI 3.0 archives) fmi3DoStep beside fmi2DoStep of
//! every FMU, interleaved, and their ratio (target: within 5 %).

use std::hint::black_box;
use std::path::PathBuf;
use std::time::Instant;

use seatvib_bench::fmu::{Fmu, FmuError};
use seatvib_bench::fmu3::Fmu3Slave;
use seatvib_bench::master::{
    time_runs, ClosedLoop, Single, SingleTable, VehicleLoop, CONTROLLER, PLANT, VEHICLES,
};
use seatvib_bench::mem::rss_bytes;
use seatvib_bench::rk4::{self, Rk4Plant};
use seatvib_bench::stats::{Row, Summary, Target};
use seatvib_model::{LinearModel, Params, PlantSimulator};

/// The communication step of every fixed-step loop.
const H: f64 = 1e-3;

struct Config {
    runs: usize,
    /// Multiplies every step count (0.01 for --quick).
    scale: f64,
    fmu_dir: PathBuf,
    /// Run only this section (single, loop, vehicles, variable, rk4, scale, portable), or all.
    only: Option<String>,
    /// The natively built archives to compare the shipped ones with (section `portable`).
    native_dir: Option<PathBuf>,
}

impl Config {
    fn runs_section(&self, section: &str) -> bool {
        self.only.as_deref().is_none_or(|o| o == section)
    }

    fn steps(&self, n: usize) -> usize {
        ((n as f64 * self.scale) as usize).max(10)
    }
}

fn emit(row: Row) {
    eprintln!(
        "  {:<58} {:>10} [{} .. {}] {}",
        row.name,
        seatvib_bench::stats::fmt_num(row.summary.median),
        seatvib_bench::stats::fmt_num(row.summary.min),
        seatvib_bench::stats::fmt_num(row.summary.max),
        row.unit
    );
    println!("{row}");
}

fn single_fmu(cfg: &Config, fmu: &Fmu, target: Target) -> Result<(), FmuError> {
    let id = &fmu.model_identifier;
    let mut single = Single::new(fmu, H)?;
    single.set_step_get(0)?;
    let steps = cfg.steps(200_000);
    let s = time_runs(cfg.runs, steps, |_| single.do_step())?;
    emit(Row::new(format!("{id}: fmi2DoStep"), s, "ns", target));
    let s = time_runs(cfg.runs, steps, |k| single.set_step_get(k))?;
    emit(Row::new(
        format!("{id}: setReal+doStep+getReal (all Real in/out)"),
        s,
        "ns",
        Target::None,
    ));
    if !single.out_values.iter().all(|v| v.is_finite()) {
        return Err(FmuError(format!("{id}: non-finite outputs")));
    }
    Ok(())
}

/// The plant's continuous states (5 degrees of freedom, their positions and rates, and the
/// three integrated seat displacements; the FMU refuses another count).
const PLANT_STATES: usize = 13;

/// Model Exchange: one integrator stage of the plant, fmi2SetContinuousStates +
/// fmi2GetDerivatives, in continuous-time mode (target <= 100 ns).
fn model_exchange_stage(cfg: &Config, plant: &Fmu) -> Result<(), FmuError> {
    let id = &plant.model_identifier;
    let mut inst = plant.start_me(&format!("{id}-me"))?;
    let mut x = [0.0; PLANT_STATES];
    let mut dx = [0.0; PLANT_STATES];
    let s = time_runs(cfg.runs, cfg.steps(200_000), |k| {
        x[k % PLANT_STATES] = 1e-3 * (k % 97) as f64;
        inst.set_continuous_states(black_box(&x))?;
        inst.get_derivatives(&mut dx)?;
        black_box(&dx);
        Ok(())
    })?;
    if !dx.iter().all(|v| v.is_finite()) {
        return Err(FmuError(format!("{id}: non-finite derivatives")));
    }
    emit(Row::new(
        format!("{id}: ME fmi2SetContinuousStates+fmi2GetDerivatives"),
        s,
        "ns",
        Target::AtMost(100.0),
    ));
    Ok(())
}

/// doStep of the shipped and the native build of one FMU, runs interleaved (each round times
/// one run of each after its own warm-up), and the shipped / native ratio in percent.
fn portable_vs_native(cfg: &Config, shipped: &Fmu, native: &Fmu) -> Result<(), FmuError> {
    let id = &shipped.model_identifier;
    let mut a = Single::new(shipped, H)?;
    let mut b = Single::new(native, H)?;
    a.set_step_get(0)?;
    b.set_step_get(0)?;
    let steps = cfg.steps(200_000);
    let (mut sa, mut sb, mut ratio) = (Vec::new(), Vec::new(), Vec::new());
    for round in 0..cfg.runs {
        // alternate which build goes first, so neither always runs on a warmer machine
        let (ta, tb) = if round % 2 == 0 {
            let ta = time_runs(1, steps, |_| a.do_step())?.median;
            (ta, time_runs(1, steps, |_| b.do_step())?.median)
        } else {
            let tb = time_runs(1, steps, |_| b.do_step())?.median;
            (time_runs(1, steps, |_| a.do_step())?.median, tb)
        };
        sa.push(ta);
        sb.push(tb);
        ratio.push(100.0 * ta / tb);
    }
    emit(Row::new(
        format!("{id}: fmi2DoStep, shipped build (glibc 2.17, zig)"),
        Summary::of(&sa),
        "ns",
        Target::None,
    ));
    emit(Row::new(
        format!("{id}: fmi2DoStep, native build (host glibc)"),
        Summary::of(&sb),
        "ns",
        Target::None,
    ));
    emit(Row::new(
        format!("{id}: shipped / native doStep time"),
        Summary::of(&ratio),
        "%",
        Target::AtMost(105.0),
    ));
    // On a shared, loaded machine the fastest run of each build is the steadier comparison.
    let best = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
    emit(Row::new(
        format!("{id}: shipped / native, fastest runs"),
        Summary::of(&[100.0 * best(&sa) / best(&sb)]),
        "%",
        Target::AtMost(105.0),
    ));
    Ok(())
}

fn closed_loop(cfg: &Config, plant: &Fmu, ctrl: &Fmu) -> Result<Summary, FmuError> {
    let mut cl = ClosedLoop::new(plant, ctrl, H)?;
    let s = time_runs(cfg.runs, cfg.steps(100_000), |k| cl.step(k))?;
    if !cl.all_finite() {
        return Err(FmuError(
            "plant + controller loop: non-finite values".into(),
        ));
    }
    emit(Row::new(
        "plant + controller loop: one step (7 FMI calls)",
        s,
        "ns",
        Target::None,
    ));
    let p = time_runs(cfg.runs, cfg.steps(100_000), |k| cl.plant_calls(k))?;
    emit(Row::new(
        "plant + controller loop: the plant's 4 calls of a step",
        p,
        "ns",
        Target::None,
    ));
    Ok(s)
}

fn vehicle_loop(cfg: &Config, vehicle: &Fmu, plant: &Fmu, ctrl: &Fmu) -> Result<(), FmuError> {
    let mut vl = VehicleLoop::new(vehicle, plant, ctrl, H)?;
    let s = time_runs(cfg.runs, cfg.steps(100_000), |_| vl.step())?;
    if !vl.all_finite() {
        return Err(FmuError(format!(
            "{} + plant + controller loop: non-finite values",
            vehicle.model_identifier
        )));
    }
    emit(Row::new(
        format!(
            "{} + plant + controller loop: one step",
            vehicle.model_identifier
        ),
        s,
        "ns",
        Target::None,
    ));
    Ok(())
}

/// Time per instance-step of `call` on every instance in turn (`rounds` rounds per run).
fn per_instance_step(
    cfg: &Config,
    all: &mut [Single],
    rounds: usize,
    call: impl Fn(&mut Single, usize) -> Result<(), FmuError>,
) -> Result<Summary, FmuError> {
    let n = all.len();
    Ok(time_runs(cfg.runs, rounds, |k| {
        for inst in all.iter_mut() {
            call(inst, k)?;
        }
        Ok(())
    })?
    .scaled(1.0 / n as f64))
}

fn scale(cfg: &Config, plant: &Fmu) -> Result<(), FmuError> {
    // Memory first, on a fresh heap: RSS delta of 1000 started and stepped instances.
    let n_mem = 1000;
    let table = SingleTable::new(plant, H);
    let before = rss_bytes().unwrap_or(0);
    {
        let mut many = Vec::with_capacity(n_mem);
        for i in 0..n_mem {
            let mut s = Single::with_table(plant, table.clone(), H)
                .map_err(|e| FmuError(format!("instance {i}: {e}")))?;
            s.set_step_get(0)?;
            many.push(s);
        }
        let after = rss_bytes().unwrap_or(0);
        let kib = after.saturating_sub(before) as f64 / n_mem as f64 / 1024.0;
        emit(Row::new(
            "plant memory per instance (RSS delta / 1000)",
            Summary::of(&[kib]),
            "KiB",
            Target::None,
        ));
    }
    let per_run = cfg.steps(400_000);
    let mut single_median = f64::NAN;
    for n in [1usize, 10, 100, 1000] {
        let mut all = Vec::with_capacity(n);
        for _ in 0..n {
            let mut s = Single::with_table(plant, table.clone(), H)?;
            s.set_step_get(0)?;
            all.push(s);
        }
        let rounds = (per_run / n).max(2);
        let s = per_instance_step(cfg, &mut all, rounds, |inst, _| inst.do_step())?;
        emit(Row::new(
            format!("scale: {n} plant instances, doStep per instance-step"),
            s,
            "ns",
            Target::None,
        ));
        let sg = per_instance_step(cfg, &mut all, rounds, |inst, k| inst.set_step_get(k))?;
        emit(Row::new(
            format!("scale: {n} plant instances, set+step+get per instance-step"),
            sg,
            "ns",
            Target::None,
        ));
        if n == 1 {
            single_median = s.median;
        } else if n == 1000 {
            emit(Row::new(
                "scale: 1000 instances / 1 instance (doStep per instance-step)",
                s.scaled(1.0 / single_median),
                "x",
                Target::AtMost(1.5),
            ));
        }
    }
    // The same 1000 instances, each with its own parameter set (m1 differs by 1e-6 relative
    // per instance): nothing is shared, each instance-step reads its own ~2.5 KiB of
    // matrices, so this is bound by the cache hierarchy, not by the FMU's code.
    let n = 1000;
    let m1 = seatvib_model::Params::DEFAULT.m1;
    let mut all = Vec::with_capacity(n);
    for i in 0..n {
        let params = [("m1", m1 * (1.0 + 1e-6 * i as f64))];
        let mut s = Single::with_params(plant, table.clone(), H, &params)?;
        s.set_step_get(0)?;
        all.push(s);
    }
    let rounds = (per_run / n).max(2);
    let s = per_instance_step(cfg, &mut all, rounds, |inst, _| inst.do_step())?;
    emit(Row::new(
        "scale: 1000 instances, 1000 distinct parameter sets, doStep per instance-step",
        s,
        "ns",
        Target::None,
    ));
    emit(Row::new(
        "scale: 1000 distinct instances / 1 instance (doStep per instance-step)",
        s.scaled(1.0 / single_median),
        "x",
        Target::None,
    ));
    Ok(())
}

fn variable_step(cfg: &Config, plant: &Fmu) -> Result<(), FmuError> {
    let mut single = Single::new(plant, H)?;
    single.set_step_get(0)?;
    let mut first = Vec::new();
    let mut later = Vec::new();
    let later_steps = cfg.steps(100_000);
    for j in 0..cfg.runs.max(5) {
        // A step size never seen before (distinct beyond the cache's same-step tolerance).
        let h = H * (1.0 + 1e-3 * (j + 1) as f64);
        let start = Instant::now();
        single.inst.do_step(h)?;
        first.push(start.elapsed().as_nanos() as f64 / 1e3);
        let start = Instant::now();
        for _ in 0..later_steps {
            single.inst.do_step(h)?;
        }
        later.push(start.elapsed().as_nanos() as f64 / later_steps as f64);
    }
    emit(Row::new(
        "variable h: first doStep at a new h (discretisation)",
        Summary::of(&first),
        "us",
        Target::None,
    ));
    emit(Row::new(
        "variable h: later doSteps at that h",
        Summary::of(&later),
        "ns",
        Target::None,
    ));
    // Step sizes in turn: 20 is more than the instance's cache holds (8) but within the shared
    // store (32): misses served from the store. 40 exceeds the store too: every step
    // recomputes the matrix exponential. Memory must not grow (bounded caches).
    for n_steps in [20usize, 40] {
        let hs: Vec<f64> = (0..n_steps).map(|i| H * (1.0 + 0.01 * i as f64)).collect();
        for &h in &hs {
            single.inst.do_step(h)?;
        }
        let before = rss_bytes().unwrap_or(0);
        let cycles = cfg.steps(100).max(5);
        let s = time_runs(cfg.runs, cycles, |_| {
            for &h in &hs {
                single.inst.do_step(h)?;
            }
            Ok(())
        })?
        .scaled(1.0 / hs.len() as f64 / 1e3);
        let growth = rss_bytes().unwrap_or(0).saturating_sub(before) as f64 / 1024.0;
        let what = if n_steps <= 32 {
            "instance cache misses, shared store hits"
        } else {
            "every step recomputes"
        };
        emit(Row::new(
            format!("variable h: {n_steps} step sizes cycled ({what})"),
            s,
            "us",
            Target::None,
        ));
        emit(Row::new(
            format!(
                "variable h: RSS growth over {} steps cycling {n_steps} h (bounded caches)",
                (cfg.runs + 1) * cycles * hs.len()
            ),
            Summary::of(&[growth]),
            "KiB",
            Target::AtMost(64.0),
        ));
    }
    Ok(())
}

fn rk4_peer(cfg: &Config) -> Result<(), FmuError> {
    let model = LinearModel::new(&Params::DEFAULT).map_err(|e| FmuError(e.to_string()))?;
    let mut zoh = PlantSimulator::new(model.clone());
    let mut rk = Rk4Plant::new(&model);
    let n = 4096;
    let inputs: Vec<_> = (0..n).map(|k| rk4::input(k, H)).collect();
    let steps = cfg.steps(1_000_000);
    let (mut tz, mut tr, mut ratio) = (Vec::new(), Vec::new(), Vec::new());
    zoh.step(&inputs[0], H);
    for run in 0..=cfg.runs {
        let start = Instant::now();
        for k in 0..steps {
            zoh.step(black_box(&inputs[k % n]), H);
        }
        let z = start.elapsed().as_nanos() as f64 / steps as f64;
        let start = Instant::now();
        for k in 0..steps {
            rk.step(black_box(&inputs[k % n]), H);
        }
        let r = start.elapsed().as_nanos() as f64 / steps as f64;
        if run > 0 {
            tz.push(z);
            tr.push(r);
            ratio.push(r / z);
        }
    }
    black_box((&zoh.x, &rk.x));
    emit(Row::new(
        "peer: exact ZOH model step (PlantSimulator::step)",
        Summary::of(&tz),
        "ns",
        Target::None,
    ));
    emit(Row::new(
        "peer: RK4 model step, same h",
        Summary::of(&tr),
        "ns",
        Target::None,
    ));
    emit(Row::new(
        "peer: RK4 step time / exact ZOH step time",
        Summary::of(&ratio),
        "x",
        Target::None,
    ));
    let e = rk4::max_relative_error(&model, H, 10_000);
    emit(Row::new(
        "peer: RK4 max relative state error vs exact (h = 1 ms, 10 s)",
        Summary::of(&[e]),
        "1",
        Target::None,
    ));
    Ok(())
}

fn run(cfg: &Config) -> Result<(), FmuError> {
    let plant = Fmu::load_from(&cfg.fmu_dir, PLANT)?;
    let ctrl = Fmu::load_from(&cfg.fmu_dir, CONTROLLER)?;
    eprintln!("native master: {} runs per number", cfg.runs);
    if cfg.runs_section("single") {
        single_fmu(cfg, &plant, Target::AtMost(100.0))?;
        model_exchange_stage(cfg, &plant)?;
        single_fmu(cfg, &ctrl, Target::AtMost(100.0))?;
    }
    if cfg.runs_section("loop") {
        closed_loop(cfg, &plant, &ctrl)?;
    }
    let mut vehicles = 0;
    for id in VEHICLES {
        if !cfg.runs_section("vehicles") {
            break;
        }
        if !cfg.fmu_dir.join(format!("{id}.fmu")).is_file() {
            eprintln!(
                "  ({id}.fmu not in {}: not benchmarked)",
                cfg.fmu_dir.display()
            );
            continue;
        }
        let vehicle = Fmu::load_from(&cfg.fmu_dir, id)?;
        single_fmu(cfg, &vehicle, Target::None)?;
        vehicle_loop(cfg, &vehicle, &plant, &ctrl)?;
        vehicles += 1;
    }
    if vehicles == 0 && cfg.runs_section("vehicles") {
        println!("NOTE\tno vehicle FMU archive found: vehicle rows not measured");
    }
    if cfg.runs_section("variable") {
        variable_step(cfg, &plant)?;
    }
    if cfg.runs_section("rk4") {
        rk4_peer(cfg)?;
    }
    if cfg.runs_section("portable") {
        portable(cfg)?;
    }
    if cfg.runs_section("scale") {
        scale(cfg, &plant)?;
    }
    if cfg.runs_section("fmi3") {
        fmi3_vs_fmi2(cfg)?;
    }
    Ok(())
}

/// Section `fmi3`: fmi3DoStep (FMI 3.0 archive) beside fmi2DoStep (FMI 2.0 archive) of every
/// FMU, the same library behind both, runs interleaved as in `portable`.
fn fmi3_vs_fmi2(cfg: &Config) -> Result<(), FmuError> {
    let mut ids = vec![PLANT, CONTROLLER];
    ids.extend(VEHICLES);
    for id in ids {
        if !cfg.fmu_dir.join("fmi3").join(format!("{id}.fmu")).is_file() {
            println!(
                "NOTE	{id}: no FMI 3.0 archive in {}/fmi3: fmi3DoStep not measured",
                cfg.fmu_dir.display()
            );
            continue;
        }
        let fmu2 = Fmu::load_from(&cfg.fmu_dir, id)?;
        let mut two = Single::new(&fmu2, H)?;
        let mut three = Fmu3Slave::start(&cfg.fmu_dir, id, H)?;
        two.do_step()?;
        three.do_step()?;
        let steps = cfg.steps(200_000);
        let (mut s3, mut s2, mut ratio) = (Vec::new(), Vec::new(), Vec::new());
        for round in 0..cfg.runs {
            let (t3, t2) = if round % 2 == 0 {
                let t3 = time_runs(1, steps, |_| three.do_step())?.median;
                (t3, time_runs(1, steps, |_| two.do_step())?.median)
            } else {
                let t2 = time_runs(1, steps, |_| two.do_step())?.median;
                (time_runs(1, steps, |_| three.do_step())?.median, t2)
            };
            s3.push(t3);
            s2.push(t2);
            ratio.push(100.0 * t3 / t2);
        }
        emit(Row::new(
            format!("{id}: fmi3DoStep"),
            Summary::of(&s3),
            "ns",
            Target::None,
        ));
        emit(Row::new(
            format!("{id}: fmi2DoStep (same runs, interleaved)"),
            Summary::of(&s2),
            "ns",
            Target::None,
        ));
        emit(Row::new(
            format!("{id}: fmi3DoStep / fmi2DoStep time"),
            Summary::of(&ratio),
            "%",
            Target::AtMost(105.0),
        ));
    }
    Ok(())
}

/// Section `portable`: every FMU of the shipped folder against its native build.
fn portable(cfg: &Config) -> Result<(), FmuError> {
    let Some(dir) = cfg.native_dir.as_deref() else {
        println!("NOTE\tno --native-dir: shipped vs native doStep not measured");
        return Ok(());
    };
    let mut ids = vec![PLANT, CONTROLLER];
    ids.extend(VEHICLES);
    for id in ids {
        if !dir.join(format!("{id}.fmu")).is_file()
            || !cfg.fmu_dir.join(format!("{id}.fmu")).is_file()
        {
            println!(
                "NOTE\t{id}: not in both {} and {}: shipped vs native not measured",
                cfg.fmu_dir.display(),
                dir.display()
            );
            continue;
        }
        let shipped = Fmu::load_from(&cfg.fmu_dir, id)?;
        let native = Fmu::load_from(dir, id)?;
        portable_vs_native(cfg, &shipped, &native)?;
    }
    Ok(())
}

fn main() {
    let mut cfg = Config {
        runs: 7,
        scale: 1.0,
        fmu_dir: seatvib_bench::fmu_dir(),
        only: None,
        native_dir: None,
    };
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--runs" => {
                cfg.runs = args
                    .next()
                    .and_then(|v| v.parse().ok())
                    .filter(|&n| n > 0)
                    .unwrap_or_else(|| usage("--runs needs a positive integer"))
            }
            "--fmu-dir" => {
                cfg.fmu_dir = args
                    .next()
                    .map(PathBuf::from)
                    .unwrap_or_else(|| usage("--fmu-dir needs a directory"))
            }
            "--native-dir" => {
                cfg.native_dir = Some(
                    args.next()
                        .map(PathBuf::from)
                        .unwrap_or_else(|| usage("--native-dir needs a directory")),
                )
            }
            "--quick" => cfg.scale = 0.01,
            "--only" => {
                cfg.only = Some(
                    args.next()
                        .unwrap_or_else(|| usage("--only needs a section")),
                )
            }
            "-h" | "--help" => usage(""),
            other => usage(&format!("unknown argument '{other}'")),
        }
    }
    if let Err(e) = run(&cfg) {
        eprintln!("native-master: {e}");
        std::process::exit(1);
    }
}

fn usage(message: &str) -> ! {
    if !message.is_empty() {
        eprintln!("native-master: {message}");
    }
    eprintln!("usage: native-master [--runs N] [--fmu-dir DIR] [--native-dir DIR] [--quick] [--only SECTION]\n  sections: single loop vehicles variable rk4 scale portable");
    std::process::exit(2);
}
