//! Regression tests for the bugs the reliability work found in the FMI layer and the models,
//! each a minimal reproducer (fuzzer seeds in tests/reliability/README.md's findings list). They were `#[ignore]`d while the bug was open; all are fixed and run by `cargo test`.
//! Every test holds `rss_exclusive()`: one of them measures the process's RSS.

use std::ptr;

use seatvib_reliability::ffi::{FmuState, ERROR, MODEL_EXCHANGE, OK, WARNING};
use seatvib_reliability::fmu::Fmu;
use seatvib_reliability::logger;
use seatvib_reliability::md::{Causality, Initial, Ty, Variability};

fn fmus() -> Vec<Fmu> {
    Fmu::load_all().unwrap_or_else(|e| panic!("{e}"))
}

/// FMI 2.0 CS calling-sequence table: fmi2Terminate is allowed in stepComplete, stepFailed
/// and stepCanceled, not in the `error` state a failed fmi2DoStep leads to.
#[test]
fn terminate_is_refused_after_a_failed_step() {
    let _alone = seatvib_reliability::rss_exclusive();
    for fmu in fmus() {
        let mut inst = fmu.instantiate("t", 1).unwrap();
        inst.initialize(0.0).unwrap();
        // A step that fails in the model (exp(A h) of h = f64::MAX is not finite).
        // SAFETY: live component.
        let status = unsafe { (fmu.api.do_step)(inst.c, 0.0, f64::MAX, 1) };
        if status != ERROR {
            continue; // this model does not fail on a huge step (e.g. a static controller)
        }
        logger::clear();
        // SAFETY: live component.
        let status = unsafe { (fmu.api.terminate)(inst.c) };
        assert_eq!(
            status,
            ERROR,
            "{}: fmi2Terminate in the error state",
            fmu.id()
        );
    }
}

/// A step that returns fmi2OK must leave every Real output finite.
#[test]
fn ok_step_never_leaves_non_finite_outputs() {
    let _alone = seatvib_reliability::rss_exclusive();
    for fmu in fmus() {
        let inputs = fmu.md.select(Ty::Real, Causality::Input);
        let outs: Vec<u32> = fmu
            .md
            .select(Ty::Real, Causality::Output)
            .iter()
            .map(|v| v.vr)
            .collect();
        let h = fmu.md.default_step.unwrap_or(1e-3);
        for v in &inputs {
            for value in [f64::MAX, -f64::MAX] {
                let mut inst = fmu.instantiate("n", 2).unwrap();
                inst.initialize(0.0).unwrap();
                if inst.set_reals(&[v.vr], &[value]).is_err() {
                    continue; // refused at the setter: fine
                }
                if inst.step(0.0, h).is_err() {
                    continue; // refused by the step: fine
                }
                let mut y = vec![0.0; outs.len()];
                inst.get_reals(&outs, &mut y).unwrap();
                assert!(
                    y.iter().all(|x| x.is_finite()),
                    "{}: {} = {value:e} accepted, step OK, outputs {y:?}",
                    fmu.id(),
                    v.name
                );
            }
        }
        logger::clear();
    }
}

/// In initialization mode, reading a calculated variable builds the model; changing a
/// parameter afterwards marks it stale. Saving and restoring the FMU state there must not
/// lose that: after fmi2ExitInitializationMode the model must use the parameter values the
/// instance reports, exactly as an instance that never saved its state.
#[test]
fn restore_in_initialization_mode_keeps_parameter_changes() {
    let _alone = seatvib_reliability::rss_exclusive();
    for fmu in fmus() {
        let md = &fmu.md;
        let Some(calc) = md
            .vars
            .iter()
            .find(|v| v.ty == Ty::Real && v.initial == Some(Initial::Calculated))
        else {
            continue;
        };
        // A fixed Real parameter that changes the model when scaled by 1.1.
        let params: Vec<_> = md
            .vars
            .iter()
            .filter(|v| {
                v.ty == Ty::Real
                    && v.causality == Causality::Parameter
                    && v.start.is_some_and(|s| s > 0.0)
            })
            .collect();
        let watch: Vec<u32> = md
            .vars
            .iter()
            .filter(|v| {
                v.ty == Ty::Real
                    && matches!(
                        v.causality,
                        Causality::Output | Causality::CalculatedParameter
                    )
            })
            .map(|v| v.vr)
            .collect();
        let h = md.default_step.unwrap_or(1e-3);
        let mut checked = false;
        for p in params.iter().take(6) {
            let changed = p.start.unwrap() * 1.1;
            let run = |with_restore: bool| -> Option<Vec<u64>> {
                let mut inst = fmu.instantiate("s", 3)?;
                let api = &fmu.api;
                // SAFETY: live component, valid arrays.
                unsafe {
                    if (api.setup_experiment)(inst.c, 0, 0.0, 0.0, 0, 0.0) != OK
                        || (api.enter_initialization_mode)(inst.c) != OK
                    {
                        return None;
                    }
                    let inputs: Vec<u32> = md
                        .select(Ty::Real, Causality::Input)
                        .iter()
                        .map(|v| v.vr)
                        .collect();
                    inst.set_reals(&inputs, &vec![1e-3; inputs.len()]).ok()?;
                    let mut y = 0.0;
                    if with_restore {
                        (api.get_real)(inst.c, &calc.vr, 1, &mut y);
                    }
                    inst.set_reals(&[p.vr], &[changed]).ok()?;
                    if with_restore {
                        let mut s: FmuState = ptr::null_mut();
                        assert_eq!((api.get_fmu_state)(inst.c, &mut s), OK);
                        assert_eq!((api.set_fmu_state)(inst.c, s), OK);
                        assert_eq!((api.free_fmu_state)(inst.c, &mut s), OK);
                    }
                    if (api.exit_initialization_mode)(inst.c) != OK {
                        return None;
                    }
                }
                inst.step(0.0, h).ok()?;
                let mut y = vec![0.0; watch.len()];
                inst.get_reals(&watch, &mut y).ok()?;
                Some(y.iter().map(|x| x.to_bits()).collect())
            };
            let (Some(plain), Some(restored)) = (run(false), run(true)) else {
                continue;
            };
            checked = true;
            assert_eq!(
                plain,
                restored,
                "{}: {} = {changed} set after reading {} in initialization mode, then \
                 fmi2GetFMUstate + fmi2SetFMUstate: the model ignores the new value",
                fmu.id(),
                p.name,
                calc.name
            );
        }
        assert!(
            checked || params.is_empty(),
            "{}: nothing checked",
            fmu.id()
        );
        logger::clear();
    }
}

/// fmpy's `deSerializeFMUstate(data, state=previous)` passes a previous FMU state in
/// `*FMUstate` for re-use (as fmi2GetFMUstate does); the layer overwrites the pointer with a
/// new state and the previous one is lost (valgrind: "definitely lost" in
/// fmi2DeSerializeFMUstate, about 18 KB per plant state).
#[test]
fn deserialize_reusing_a_state_does_not_leak() {
    let _alone = seatvib_reliability::rss_exclusive();
    for fmu in fmus() {
        let api = &fmu.api;
        let mut inst = fmu.instantiate("r", 4).unwrap();
        inst.initialize(0.0).unwrap();
        let bytes = inst.serialized_state().unwrap();
        let mut s: FmuState = ptr::null_mut();
        let run = |s: &mut FmuState, n: usize| {
            for _ in 0..n {
                // SAFETY: live component, valid bytes; *s is NULL or a state of this FMU.
                let status = unsafe {
                    (api.de_serialize_fmu_state)(inst.c, bytes.as_ptr().cast(), bytes.len(), s)
                };
                assert_eq!(status, OK);
            }
        };
        // Warm up long enough that the allocator's heap reaches its steady size with all the
        // FMUs loaded in this process (a leak keeps growing; fragmentation does not).
        run(&mut s, 5000);
        let before = seatvib_reliability::rss_bytes().unwrap();
        run(&mut s, 5000);
        let after = seatvib_reliability::rss_bytes().unwrap();
        // SAFETY: the last state is live.
        unsafe { (api.free_fmu_state)(inst.c, &mut s) };
        let growth = after.saturating_sub(before);
        println!(
            "{}: +{} KiB over 5000 re-using deserializations",
            fmu.id(),
            growth / 1024
        );
        assert!(
            growth < 1 << 20,
            "{}: 5000 fmi2DeSerializeFMUstate re-using *FMUstate grew RSS by {} KiB",
            fmu.id(),
            growth / 1024
        );
    }
}

/// Same root cause as finding 3, seen by the fuzzer: in initialization mode, read a
/// calculated variable (builds the model), then set a parameter to a value the model would
/// refuse; the FMU state serialized now carries the old model with the new values, and
/// fmi2DeSerializeFMUstate refuses the FMU's own bytes (it rebuilds the model from the values).
#[test]
fn own_state_from_initialization_mode_deserializes() {
    let _alone = seatvib_reliability::rss_exclusive();
    for fmu in fmus() {
        let md = &fmu.md;
        let Some(calc) = md
            .vars
            .iter()
            .find(|v| v.ty == Ty::Real && v.initial == Some(Initial::Calculated))
        else {
            continue;
        };
        for p in md
            .vars
            .iter()
            .filter(|v| v.ty == Ty::Real && v.causality == Causality::Parameter)
            .take(8)
        {
            let mut inst = fmu.instantiate("d", 5).unwrap();
            let api = &fmu.api;
            // SAFETY: live component, valid arrays.
            unsafe {
                assert_eq!((api.enter_initialization_mode)(inst.c), OK);
                let mut y = 0.0;
                assert_eq!((api.get_real)(inst.c, &calc.vr, 1, &mut y), OK);
            }
            if inst.set_reals(&[p.vr], &[1e300]).is_err() {
                continue;
            }
            let bytes = inst.serialized_state().unwrap();
            logger::clear();
            let status = inst.try_deserialize(&bytes);
            let log: Vec<String> = logger::take().into_iter().map(|r| r.message).collect();
            assert_eq!(
                status,
                OK,
                "{}: own state (after {} = 1e300 in initialization mode) refused: {log:?}",
                fmu.id(),
                p.name
            );
        }
    }
}

/// A parameter set that fmi2ExitInitializationMode accepts must give a model that steps: a
/// positive but subnormal or tiny mass/inertia/stiffness (5e-324, 1e-300) passes the
/// "positive" check and then every fmi2DoStep fails (the state is not finite).
#[test]
fn accepted_parameters_give_a_steppable_model() {
    let _alone = seatvib_reliability::rss_exclusive();
    for fmu in fmus() {
        let h = fmu.md.default_step.unwrap_or(1e-3);
        for p in fmu.md.vars.iter().filter(|v| {
            v.ty == Ty::Real
                && v.causality == Causality::Parameter
                && v.start.is_some_and(|s| s > 0.0)
        }) {
            for tiny in [5e-324, 1e-300] {
                let mut inst = fmu.instantiate("p", 6).unwrap();
                if inst.set_reals(&[p.vr], &[tiny]).is_err() || inst.initialize(0.0).is_err() {
                    continue; // refused: fine
                }
                let r = inst.step(0.0, h);
                assert!(
                    r.is_ok(),
                    "{}: {} = {tiny:e} accepted at initialisation, then: {}",
                    fmu.id(),
                    p.name,
                    r.unwrap_err()
                );
            }
        }
        logger::clear();
    }
}

/// Finding 8: a parameter near `f64::MAX` that initialization accepted (the half car's seat
/// offset) made fmi2DoStep hang: the matrix exponential's scaling loop did not end on an
/// infinite norm. Every huge parameter value is refused at initialization or gives a step
/// that returns (OK with finite outputs, or an error).
#[test]
fn huge_parameters_never_hang_a_step() {
    let _alone = seatvib_reliability::rss_exclusive();
    for fmu in fmus() {
        let h = fmu.md.default_step.unwrap_or(1e-3);
        for p in fmu
            .md
            .vars
            .iter()
            .filter(|v| v.ty == Ty::Real && v.causality == Causality::Parameter)
        {
            for huge in [f64::MAX, -f64::MAX, 1e300] {
                let mut inst = fmu.instantiate("p", 8).unwrap();
                if inst.set_reals(&[p.vr], &[huge]).is_err() || inst.initialize(0.0).is_err() {
                    continue; // refused: fine
                }
                // returns (the bug: it did not); an error is an acceptable answer
                let _ = inst.step(0.0, h);
            }
        }
        logger::clear();
    }
}

/// fmusim 0.0.39 (Reference-FMUs) calls `fmi2FreeFMUstate(c, state)` with the state handle
/// itself instead of a pointer to it; the layer read `*FMUstate` through the handle and
/// crashed (SIGSEGV). Every function taking `fmi2FMUstate*` must recognise a live handle
/// passed there without reading through it: fmi2GetFMUstate and fmi2DeSerializeFMUstate
/// refuse it with fmi2Error and a message, leaving the state usable; fmi2FreeFMUstate, where
/// the argument is unambiguous (a handle of this instance cannot be a pointer to a handle
/// variable), frees it and returns fmi2Warning, so that fmusim's two-part runs complete (issue
/// 21; `fmusim_state_split.rs` replays fmusim's calls). Every function taking `fmi2FMUstate`
/// must refuse a pointer that is not a live state (a pointer to a handle, a freed handle).
#[test]
fn state_handle_passed_as_a_pointer_to_one() {
    let _alone = seatvib_reliability::rss_exclusive();
    for fmu in fmus() {
        let api = &fmu.api;
        let mut inst = fmu.instantiate("h", 5).unwrap();
        inst.initialize(0.0).unwrap();
        let h = fmu.md.default_step.unwrap_or(1e-3);
        inst.step(0.0, h).unwrap();
        let mut s: FmuState = ptr::null_mut();
        // SAFETY: live component; pointer to a NULL handle.
        assert_eq!(unsafe { (api.get_fmu_state)(inst.c, &mut s) }, OK);
        assert!(!s.is_null());
        let as_pointer = s as *mut FmuState;
        let bytes = [0u8; 16];
        logger::clear();
        // SAFETY: the misuse under test; the FMU must not read through `as_pointer`.
        let refused = unsafe {
            [
                ("fmi2GetFMUstate", (api.get_fmu_state)(inst.c, as_pointer)),
                (
                    "fmi2DeSerializeFMUstate",
                    (api.de_serialize_fmu_state)(
                        inst.c,
                        bytes.as_ptr().cast(),
                        bytes.len(),
                        as_pointer,
                    ),
                ),
            ]
        };
        let records = logger::take();
        for (f, status) in refused {
            assert_eq!(
                status,
                ERROR,
                "{}: {f} with a handle as FMUstate*",
                fmu.id()
            );
            let expected = format!("{f}: FMUstate is a state handle, not a pointer to one");
            assert!(
                records
                    .iter()
                    .any(|r| r.status == ERROR && r.message.starts_with(&expected)),
                "{}: no '{expected}' logged; got {:?}",
                fmu.id(),
                records.iter().map(|r| &r.message).collect::<Vec<_>>()
            );
        }
        // A pointer to the handle where the handle is expected.
        let mut handle = s;
        let pointer_to_handle = &mut handle as *mut FmuState as FmuState;
        let mut size = 0usize;
        // SAFETY: the misuse under test; the FMU must not read through it as a state.
        unsafe {
            assert_eq!((api.set_fmu_state)(inst.c, pointer_to_handle), ERROR);
            assert_eq!(
                (api.serialized_fmu_state_size)(inst.c, pointer_to_handle, &mut size),
                ERROR
            );
        }
        assert_eq!(size, 0);
        // The state survived every refusal: restore it, serialize it.
        // SAFETY: live component and state.
        unsafe {
            assert_eq!((api.set_fmu_state)(inst.c, s), OK, "{}", fmu.id());
            assert_eq!((api.serialized_fmu_state_size)(inst.c, s, &mut size), OK);
            assert!(size > 0);
        }
        // fmusim's free: the handle itself is freed, with a warning.
        // SAFETY: the misuse under test (a live handle of this instance as FMUstate*).
        unsafe {
            assert_eq!(
                (api.free_fmu_state)(inst.c, s as *mut FmuState),
                WARNING,
                "{}: fmi2FreeFMUstate with the handle itself",
                fmu.id()
            );
            // Freed: not a state any more (checked by address, not read).
            assert_eq!((api.set_fmu_state)(inst.c, s), ERROR);
        }
        // A proper free still sets the handle to NULL.
        let mut t: FmuState = ptr::null_mut();
        // SAFETY: live component; pointer to a NULL handle, then to the new handle.
        unsafe {
            assert_eq!((api.get_fmu_state)(inst.c, &mut t), OK);
            assert_eq!((api.free_fmu_state)(inst.c, &mut t), OK);
        }
        assert!(t.is_null());
        inst.step(h, h).unwrap();
        logger::clear();
    }
}

/// A bare handle of another instance of the same FMU passed to fmi2FreeFMUstate is not this
/// instance's to free: refused with fmi2Error, the state left usable by its owner.
#[test]
fn another_instances_handle_as_a_pointer_is_refused() {
    let _alone = seatvib_reliability::rss_exclusive();
    for fmu in fmus() {
        let api = &fmu.api;
        let mut a = fmu.instantiate("a", 6).unwrap();
        let mut b = fmu.instantiate("b", 7).unwrap();
        a.initialize(0.0).unwrap();
        b.initialize(0.0).unwrap();
        let mut s: FmuState = ptr::null_mut();
        // SAFETY: live components; `s` is a's live state, misused as FMUstate* on b.
        unsafe {
            assert_eq!((api.get_fmu_state)(a.c, &mut s), OK);
            assert_eq!(
                (api.free_fmu_state)(b.c, s as *mut FmuState),
                ERROR,
                "{}",
                fmu.id()
            );
            assert_eq!((api.set_fmu_state)(a.c, s), OK, "{}", fmu.id());
            assert_eq!((api.free_fmu_state)(a.c, &mut s), OK);
        }
        logger::clear();
    }
}

/// FMI 2.0 ME calling-sequence table (section 3.2.3): in continuous-time mode fmi2SetInteger,
/// fmi2SetBoolean and fmi2SetString are not allowed, and fmi2SetReal only for continuous
/// inputs (footnote 5); a tunable parameter waits for event mode, where it is accepted. The
/// layer allowed all of them (fmi-fuzz, ME sequences).
#[test]
fn continuous_time_mode_refuses_discrete_sets_and_tunables() {
    let _alone = seatvib_reliability::rss_exclusive();
    let mut tunables = 0;
    for fmu in fmus() {
        let api = &fmu.api;
        let mut inst = fmu.instantiate_as(MODEL_EXCHANGE, "ct", 3).unwrap();
        inst.initialize(0.0).unwrap(); // now in event mode
                                       // SAFETY: live component.
        assert_eq!(unsafe { (api.enter_continuous_time_mode)(inst.c) }, OK);
        let one: i32 = 1;
        // SAFETY: live component; n = 0 arrays are not read.
        unsafe {
            assert_eq!((api.set_integer)(inst.c, ptr::null(), 0, &one), ERROR);
            assert_eq!((api.set_boolean)(inst.c, ptr::null(), 0, &one), ERROR);
            assert_eq!((api.set_string)(inst.c, ptr::null(), 0, ptr::null()), ERROR);
        }
        for v in fmu.md.vars.iter().filter(|v| {
            v.ty.access() == Ty::Real
                && v.causality == Causality::Parameter
                && v.variability == Variability::Tunable
        }) {
            tunables += 1;
            let value = v.start.unwrap_or(0.0);
            // SAFETY: live component, one value.
            let ct = unsafe { (api.set_real)(inst.c, &v.vr, 1, &value) };
            assert_eq!(
                ct,
                ERROR,
                "{}: {} in continuous-time mode",
                fmu.id(),
                v.name
            );
            // SAFETY: live component.
            assert_eq!(unsafe { (api.enter_event_mode)(inst.c) }, OK);
            // SAFETY: live component, one value.
            let ev = unsafe { (api.set_real)(inst.c, &v.vr, 1, &value) };
            assert_eq!(ev, OK, "{}: {} in event mode", fmu.id(), v.name);
            // SAFETY: live component.
            assert_eq!(unsafe { (api.enter_continuous_time_mode)(inst.c) }, OK);
        }
    }
    assert!(tunables > 0, "no FMU has a tunable Real parameter to test");
}
