//! 10,000 instantiate / initialise / step / free cycles per FMU with the resident set size
//! (from /proc/self/statm) measured after a warm-up and at the end: growth below 1 MiB.
//!
//! Every cycle also takes, serializes, deserializes, restores and frees an FMU state and makes
//! one refused call (so the error path and its logged message are exercised too). Both tests
//! measure the process's RSS, so each holds `rss_exclusive()`.

use std::ptr;

use seatvib_reliability::ffi::{FmuState, OK};
use seatvib_reliability::fmu::Fmu;
use seatvib_reliability::{logger, rss_bytes};

const WARM_UP: usize = 500;
const CYCLES: usize = 10_000;
/// Allowed RSS growth over the measured cycles.
const BOUND: u64 = 1 << 20;

fn cycle(fmu: &Fmu, k: usize) {
    let api = &fmu.api;
    let h = fmu.md.default_step.unwrap_or(1e-3);
    let mut inst = fmu.instantiate(&format!("m{k}"), k).expect("instantiate");
    inst.initialize(0.0).expect("initialize");
    for s in 0..5 {
        inst.step(s as f64 * h, h).expect("step");
    }
    let bytes = inst.serialized_state().expect("serialize");
    // SAFETY: live component; the states are freed below.
    unsafe {
        let mut s: FmuState = ptr::null_mut();
        assert_eq!(
            (api.de_serialize_fmu_state)(inst.c, bytes.as_ptr().cast(), bytes.len(), &mut s),
            OK
        );
        assert_eq!((api.set_fmu_state)(inst.c, s), OK);
        let mut again = s;
        assert_eq!((api.get_fmu_state)(inst.c, &mut again), OK);
        assert_eq!((api.free_fmu_state)(inst.c, &mut again), OK);
        // One refused call: a step from the wrong time.
        assert_ne!((api.do_step)(inst.c, 1e6, h, 1), OK);
        assert_eq!((api.terminate)(inst.c), OK);
    }
    drop(inst);
    logger::clear();
}

#[test]
fn instantiate_free_cycles_keep_memory_flat() {
    let _alone = seatvib_reliability::rss_exclusive();
    let fmus = Fmu::load_all().unwrap_or_else(|e| panic!("{e}"));
    let mut report = Vec::new();
    for fmu in &fmus {
        for k in 0..WARM_UP {
            cycle(fmu, k);
        }
        let before = rss_bytes().expect("/proc/self/statm");
        for k in 0..CYCLES {
            cycle(fmu, k);
        }
        let after = rss_bytes().expect("/proc/self/statm");
        let growth = after.saturating_sub(before);
        report.push(format!(
            "{}: RSS {} KiB -> {} KiB over {CYCLES} cycles (+{} KiB)",
            fmu.id(),
            before / 1024,
            after / 1024,
            growth / 1024
        ));
        assert!(
            growth < BOUND,
            "{}: RSS grew by {} KiB over {CYCLES} cycles (bound {} KiB)",
            fmu.id(),
            growth / 1024,
            BOUND / 1024
        );
    }
    println!("{}", report.join("\n"));
}

/// One cycle whose master never frees its FMU states: two taken by fmi2GetFMUstate and one by
/// fmi2DeSerializeFMUstate on instance `a`, and one of `a`'s states handed to instance `b`'s
/// fmi2GetFMUstate (which reuses it, so `b` owns it from then on). Freeing `a` must leave that
/// one usable by `b`; freeing `b` frees it.
fn cycle_with_unfreed_states(fmu: &Fmu, k: usize) {
    let api = &fmu.api;
    let h = fmu.md.default_step.unwrap_or(1e-3);
    let mut a = fmu.instantiate(&format!("a{k}"), k).expect("instantiate");
    let mut b = fmu.instantiate(&format!("b{k}"), k).expect("instantiate");
    a.initialize(0.0).expect("initialize");
    b.initialize(0.0).expect("initialize");
    a.step(0.0, h).expect("step");
    let bytes = a.serialized_state().expect("serialize");
    // SAFETY: live components; `handed` is used only while its owner `b` lives.
    unsafe {
        let mut kept: [FmuState; 3] = [ptr::null_mut(); 3];
        assert_eq!((api.get_fmu_state)(a.c, &mut kept[0]), OK);
        assert_eq!((api.get_fmu_state)(a.c, &mut kept[1]), OK);
        assert_eq!(
            (api.de_serialize_fmu_state)(a.c, bytes.as_ptr().cast(), bytes.len(), &mut kept[2]),
            OK
        );
        let mut handed: FmuState = ptr::null_mut();
        assert_eq!((api.get_fmu_state)(a.c, &mut handed), OK);
        let made_by_a = handed;
        assert_eq!((api.get_fmu_state)(b.c, &mut handed), OK);
        assert_eq!(handed, made_by_a, "the state passed in is reused");
        drop(a);
        b.step(0.0, h).expect("step");
        assert_eq!((api.set_fmu_state)(b.c, handed), OK, "b's state outlives a");
    }
    drop(b);
    logger::clear();
}

#[test]
fn free_instance_frees_the_states_the_master_did_not() {
    let _alone = seatvib_reliability::rss_exclusive();
    let fmus = Fmu::load_all().unwrap_or_else(|e| panic!("{e}"));
    for fmu in &fmus {
        for k in 0..WARM_UP {
            cycle_with_unfreed_states(fmu, k);
        }
        let before = rss_bytes().expect("/proc/self/statm");
        for k in 0..CYCLES {
            cycle_with_unfreed_states(fmu, k);
        }
        let growth = rss_bytes()
            .expect("/proc/self/statm")
            .saturating_sub(before);
        println!(
            "{}: +{} KiB over {CYCLES} cycles with 4 unfreed states each",
            fmu.id(),
            growth / 1024
        );
        assert!(
            growth < BOUND,
            "{}: RSS grew by {} KiB over {CYCLES} cycles leaving states to fmi2FreeInstance \
             (bound {} KiB)",
            fmu.id(),
            growth / 1024,
            BOUND / 1024
        );
    }
}
