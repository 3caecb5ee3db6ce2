//! A seeded FMI 3.0 calling-sequence fuzz run over the four FMI 3.0 archives
//! (`build/fmus/fmi3`, issue 16), with its own oracle of the FMI 3.0 state machines.
//!
//! The oracle is written from the FMI 3.0 standard (section 3.2, Model Exchange; section 4.2,
//! Co-Simulation), restricted to what the archives declare (`hasEventMode="false"`, no
//! clocks, no configuration mode): for every call it predicts `fmi3OK` or `fmi3Error` (or, where
//! the standard leaves the choice to the FMU, either) and the state afterwards. Each sequence
//! instantiates one FMU as CS or ME at random and makes random calls of 24 functions with valid
//! and invalid arguments (wrong order, NaN and out-of-range values, wrong nValues and nx, wrong
//! communication points, the unsupported functions); a status the oracle does not allow, a
//! crash or a fatal status fails the test. Refused calls must change nothing.

use std::ffi::{c_char, c_void, CString};
use std::ptr;

use seatvib_reliability::fmu3::{
    self, instantiate_co_simulation, Archive, InstantiateCoSimulation,
};
use seatvib_reliability::prng::Rng;

const OK: i32 = 0;
const ERROR: i32 = 3;

type Inst = *mut c_void;

/// The resolved fmi3 functions (signatures of fmi3FunctionTypes.h; fmi3Boolean as u8).
struct Api {
    inst_cs: InstantiateCoSimulation,
    inst_me: unsafe extern "C" fn(
        *const c_char,
        *const c_char,
        *const c_char,
        u8,
        u8,
        *mut c_void,
        *mut c_void,
    ) -> Inst,
    free: unsafe extern "C" fn(Inst),
    enter_init: unsafe extern "C" fn(Inst, u8, f64, f64, u8, f64) -> i32,
    exit_init: unsafe extern "C" fn(Inst) -> i32,
    enter_event: unsafe extern "C" fn(Inst) -> i32,
    enter_ct: unsafe extern "C" fn(Inst) -> i32,
    terminate: unsafe extern "C" fn(Inst) -> i32,
    reset: unsafe extern "C" fn(Inst) -> i32,
    get64: unsafe extern "C" fn(Inst, *const u32, usize, *mut f64, usize) -> i32,
    set64: unsafe extern "C" fn(Inst, *const u32, usize, *const f64, usize) -> i32,
    do_step: unsafe extern "C" fn(Inst, f64, f64, u8, *mut u8, *mut u8, *mut u8, *mut f64) -> i32,
    update:
        unsafe extern "C" fn(Inst, *mut u8, *mut u8, *mut u8, *mut u8, *mut u8, *mut f64) -> i32,
    set_time: unsafe extern "C" fn(Inst, f64) -> i32,
    set_x: unsafe extern "C" fn(Inst, *const f64, usize) -> i32,
    get_x: unsafe extern "C" fn(Inst, *mut f64, usize) -> i32,
    get_dx: unsafe extern "C" fn(Inst, *mut f64, usize) -> i32,
    completed: unsafe extern "C" fn(Inst, u8, *mut u8, *mut u8) -> i32,
    n_states: unsafe extern "C" fn(Inst, *mut usize) -> i32,
    get_state: unsafe extern "C" fn(Inst, *mut *mut c_void) -> i32,
    set_state: unsafe extern "C" fn(Inst, *mut c_void) -> i32,
    free_state: unsafe extern "C" fn(Inst, *mut *mut c_void) -> i32,
    config: unsafe extern "C" fn(Inst) -> i32,
    evaluate: unsafe extern "C" fn(Inst) -> i32,
    step_mode: unsafe extern "C" fn(Inst) -> i32,
}

struct Fmu {
    id: String,
    token: CString,
    nx: usize,
    /// Float64 inputs: (value reference, min, max).
    inputs: Vec<(u32, f64, f64)>,
    outputs: Vec<u32>,
    api: Api,
    /// The library `api` points into.
    _archive: Archive,
}

fn load(id: &str) -> Fmu {
    let archive = Archive::open(&fmu3::path(id));
    let doc = roxmltree::Document::parse(&archive.xml).unwrap();
    let nx = doc
        .descendants()
        .filter(|n| n.has_tag_name("ContinuousStateDerivative"))
        .count();
    let float_vars = || {
        doc.descendants().filter(|n| {
            n.has_tag_name("Float64") && !n.children().any(|c| c.has_tag_name("Dimension"))
        })
    };
    let num =
        |n: roxmltree::Node, a: &str, d: f64| n.attribute(a).map_or(d, |v| v.parse().unwrap());
    let inputs = float_vars()
        .filter(|n| n.attribute("causality") == Some("input"))
        .map(|n| {
            let vr = n.attribute("valueReference").unwrap().parse().unwrap();
            (
                vr,
                num(n, "min", f64::NEG_INFINITY),
                num(n, "max", f64::INFINITY),
            )
        })
        .collect();
    let outputs = float_vars()
        .filter(|n| n.attribute("causality") == Some("output"))
        .map(|n| n.attribute("valueReference").unwrap().parse().unwrap())
        .collect();
    macro_rules! sym {
        ($name:literal) => {
            // SAFETY: the symbols have the declared signatures; `archive` outlives `api` (both
            // in the returned `Fmu`).
            unsafe { archive.symbol($name) }
        };
    }
    let api = Api {
        inst_cs: sym!(b"fmi3InstantiateCoSimulation"),
        inst_me: sym!(b"fmi3InstantiateModelExchange"),
        free: sym!(b"fmi3FreeInstance"),
        enter_init: sym!(b"fmi3EnterInitializationMode"),
        exit_init: sym!(b"fmi3ExitInitializationMode"),
        enter_event: sym!(b"fmi3EnterEventMode"),
        enter_ct: sym!(b"fmi3EnterContinuousTimeMode"),
        terminate: sym!(b"fmi3Terminate"),
        reset: sym!(b"fmi3Reset"),
        get64: sym!(b"fmi3GetFloat64"),
        set64: sym!(b"fmi3SetFloat64"),
        do_step: sym!(b"fmi3DoStep"),
        update: sym!(b"fmi3UpdateDiscreteStates"),
        set_time: sym!(b"fmi3SetTime"),
        set_x: sym!(b"fmi3SetContinuousStates"),
        get_x: sym!(b"fmi3GetContinuousStates"),
        get_dx: sym!(b"fmi3GetContinuousStateDerivatives"),
        completed: sym!(b"fmi3CompletedIntegratorStep"),
        n_states: sym!(b"fmi3GetNumberOfContinuousStates"),
        get_state: sym!(b"fmi3GetFMUState"),
        set_state: sym!(b"fmi3SetFMUState"),
        free_state: sym!(b"fmi3FreeFMUState"),
        config: sym!(b"fmi3EnterConfigurationMode"),
        evaluate: sym!(b"fmi3EvaluateDiscreteStates"),
        step_mode: sym!(b"fmi3EnterStepMode"),
    };
    Fmu {
        id: id.to_string(),
        token: archive.token.clone(),
        nx,
        inputs,
        outputs,
        api,
        _archive: archive,
    }
}

/// The FMI 3.0 states the archives can reach.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum S {
    Instantiated,
    Init,
    /// CS: Step Mode.
    Step,
    /// ME: Event Mode.
    Event,
    /// ME: Continuous-Time Mode.
    Ct,
    Terminated,
}

/// What the oracle allows: the status, and the state after an OK.
#[derive(Clone, Copy, Debug)]
enum Expect {
    Ok(S),
    Error,
    /// The standard leaves the choice to the FMU (after OK: the state given).
    Either(S),
}

struct Model {
    me: bool,
    state: S,
    time: f64,
}

impl Model {
    fn judge(&mut self, what: &str, status: i32, expect: Expect, failures: &mut Vec<String>) {
        let ok_state = match (expect, status) {
            (Expect::Ok(s), OK) | (Expect::Either(s), OK) => Some(s),
            (Expect::Error, ERROR) | (Expect::Either(_), ERROR) => None,
            _ => {
                failures.push(format!(
                    "{what} in {:?} ({}): status {status}, oracle {expect:?}",
                    self.state,
                    if self.me { "ME" } else { "CS" }
                ));
                return;
            }
        };
        if let Some(s) = ok_state {
            self.state = s;
        }
    }
}

fn run_sequence(fmu: &Fmu, rng: &mut Rng, calls: usize, failures: &mut Vec<String>) -> usize {
    let a = &fmu.api;
    let me = rng.chance(0.5);
    let c = if me {
        let name = CString::new("fuzz3").unwrap();
        // SAFETY: valid strings, no callbacks (NULL logger).
        unsafe {
            (a.inst_me)(
                name.as_ptr(),
                fmu.token.as_ptr(),
                ptr::null(),
                0,
                0,
                ptr::null_mut(),
                ptr::null_mut(),
            )
        }
    } else {
        instantiate_co_simulation(a.inst_cs, "fuzz3", &fmu.token)
    };
    assert!(!c.is_null(), "{}: instantiate", fmu.id);
    let mut m = Model {
        me,
        state: S::Instantiated,
        time: 0.0,
    };
    let mut saved: Option<(*mut c_void, S, f64)> = None;
    let mut made = 0;
    for _ in 0..calls {
        use S::*;
        let st = m.state;
        let which = rng.below(20);
        // SAFETY (all calls below): a live instance and arrays of the lengths passed (or, for
        // the deliberately wrong lengths, larger buffers).
        unsafe {
            match which {
                0 => {
                    let e = if st == Instantiated {
                        Expect::Ok(Init)
                    } else {
                        Expect::Error
                    };
                    let s = (a.enter_init)(c, 0, 0.0, 0.0, 0, 0.0);
                    m.judge("EnterInitializationMode", s, e, failures);
                    if s == OK {
                        m.time = 0.0;
                    }
                }
                1 => {
                    let e = if st == Init {
                        Expect::Ok(if me { Event } else { Step })
                    } else {
                        Expect::Error
                    };
                    m.judge("ExitInitializationMode", (a.exit_init)(c), e, failures);
                }
                2 => {
                    // CS has no event mode here; ME enters it from continuous-time mode (and
                    // the FMU may accept a repeated call in event mode).
                    let e = match (me, st) {
                        (true, Ct) => Expect::Ok(Event),
                        (true, Event) => Expect::Either(Event),
                        _ => Expect::Error,
                    };
                    m.judge("EnterEventMode", (a.enter_event)(c), e, failures);
                }
                3 => {
                    let e = if me && st == Event {
                        Expect::Ok(Ct)
                    } else {
                        Expect::Error
                    };
                    m.judge("EnterContinuousTimeMode", (a.enter_ct)(c), e, failures);
                }
                4 => {
                    let (mut b1, mut b2, mut b3, mut b4, mut b5, mut t) =
                        (9u8, 9u8, 9u8, 9u8, 9u8, 0.0);
                    let e = if me && st == Event {
                        Expect::Ok(Event)
                    } else {
                        Expect::Error
                    };
                    let s = (a.update)(c, &mut b1, &mut b2, &mut b3, &mut b4, &mut b5, &mut t);
                    m.judge("UpdateDiscreteStates", s, e, failures);
                    if s == OK && (b1, b2) != (0, 0) {
                        failures.push(format!("{}: UpdateDiscreteStates flags {b1} {b2}", fmu.id));
                    }
                }
                5 => {
                    let e = match (me, st) {
                        (true, Event | Ct) | (false, Step) => Expect::Ok(Terminated),
                        _ => Expect::Error,
                    };
                    m.judge("Terminate", (a.terminate)(c), e, failures);
                }
                6 => {
                    m.judge("Reset", (a.reset)(c), Expect::Ok(Instantiated), failures);
                }
                7 | 8 => {
                    // A step: mostly from the FMU's time, sometimes from elsewhere or with h <= 0.
                    let (t, h) = match rng.below(6) {
                        0 => (m.time + 0.5, 1e-3),
                        1 => (m.time, -1e-3),
                        _ => (m.time, 1e-3 * (1 + rng.below(3)) as f64),
                    };
                    let (mut e1, mut e2, mut e3, mut last) = (9u8, 9u8, 9u8, -1.0);
                    let valid = !me && st == Step && t == m.time && h > 0.0;
                    let e = if valid {
                        Expect::Ok(Step)
                    } else {
                        Expect::Error
                    };
                    let s = (a.do_step)(c, t, h, 1, &mut e1, &mut e2, &mut e3, &mut last);
                    m.judge("DoStep", s, e, failures);
                    if s == OK {
                        m.time = t + h;
                        if (e1, e2, e3) != (0, 0, 0) || (last - m.time).abs() > 1e-12 {
                            failures
                                .push(format!("{}: DoStep outputs {e1} {e2} {e3} {last}", fmu.id));
                        }
                    }
                }
                9 | 10 => {
                    // Set an input: valid, NaN or beyond its max.
                    let Some(&(vr, lo, hi)) = fmu.inputs.get(rng.below(fmu.inputs.len().max(1)))
                    else {
                        continue;
                    };
                    let kind = rng.below(5);
                    let v = match kind {
                        0 => f64::NAN,
                        1 if hi.is_finite() => hi * 2.0 + 1.0,
                        _ => (1e-3 * rng.unit()).clamp(lo, hi),
                    };
                    let allowed_state = matches!(
                        (me, st),
                        (_, Instantiated | Init) | (false, Step) | (true, Event | Ct)
                    );
                    let e = if allowed_state && v.is_finite() && v <= hi && v >= lo {
                        Expect::Ok(st)
                    } else {
                        Expect::Error
                    };
                    m.judge("SetFloat64", (a.set64)(c, &vr, 1, &v, 1), e, failures);
                }
                11 | 12 => {
                    let n = fmu.outputs.len().min(4);
                    let mut out = [0.0; 8];
                    let wrong_n = rng.chance(0.2);
                    let n_values = if wrong_n { n + 1 } else { n };
                    let allowed_state = !matches!(st, Instantiated);
                    let e = if allowed_state && !wrong_n {
                        Expect::Ok(st)
                    } else {
                        Expect::Error
                    };
                    let s = (a.get64)(c, fmu.outputs.as_ptr(), n, out.as_mut_ptr(), n_values);
                    m.judge("GetFloat64", s, e, failures);
                    if s == OK && out[..n].iter().any(|v| !v.is_finite()) {
                        failures.push(format!("{}: non-finite output {:?}", fmu.id, &out[..n]));
                    }
                }
                13 => {
                    let e = if me && matches!(st, Event | Ct) {
                        Expect::Ok(st)
                    } else {
                        Expect::Error
                    };
                    let t = m.time + 1e-4;
                    let s = (a.set_time)(c, t);
                    m.judge("SetTime", s, e, failures);
                    if s == OK {
                        m.time = t;
                    }
                }
                14 => {
                    // Get the states, set them back (sometimes with a wrong nx).
                    let mut x = vec![0.0; fmu.nx + 1];
                    let nx = if rng.chance(0.2) { fmu.nx + 1 } else { fmu.nx };
                    let get_ok = me && matches!(st, Init | Event | Ct | Terminated) && nx == fmu.nx;
                    let e = if get_ok {
                        Expect::Either(st)
                    } else {
                        Expect::Error
                    };
                    let s = (a.get_x)(c, x.as_mut_ptr(), nx);
                    m.judge("GetContinuousStates", s, e, failures);
                    let e = if me && st == Ct && nx == fmu.nx && s == OK {
                        Expect::Ok(st)
                    } else {
                        Expect::Error
                    };
                    if s == OK || !me || st != Ct {
                        m.judge(
                            "SetContinuousStates",
                            (a.set_x)(c, x.as_ptr(), nx),
                            e,
                            failures,
                        );
                    }
                }
                15 => {
                    let mut dx = vec![0.0; fmu.nx + 1];
                    let nx = if rng.chance(0.2) { fmu.nx + 1 } else { fmu.nx };
                    let e = match (me, st) {
                        (true, Event | Ct | Terminated) if nx == fmu.nx => Expect::Ok(st),
                        // Initialization mode: the standard allows it, an FMU may refuse.
                        (true, Init) if nx == fmu.nx => Expect::Either(st),
                        _ => Expect::Error,
                    };
                    m.judge(
                        "GetContinuousStateDerivatives",
                        (a.get_dx)(c, dx.as_mut_ptr(), nx),
                        e,
                        failures,
                    );
                }
                16 => {
                    let (mut enter, mut term) = (9u8, 9u8);
                    let e = if me && st == Ct {
                        Expect::Ok(Ct)
                    } else {
                        Expect::Error
                    };
                    let s = (a.completed)(c, 1, &mut enter, &mut term);
                    m.judge("CompletedIntegratorStep", s, e, failures);
                    let mut n = 0usize;
                    let e = if me {
                        Expect::Ok(m.state)
                    } else {
                        Expect::Error
                    };
                    let s = (a.n_states)(c, &mut n);
                    m.judge("GetNumberOfContinuousStates", s, e, failures);
                    if s == OK && n != fmu.nx {
                        failures.push(format!("{}: {n} states, XML {}", fmu.id, fmu.nx));
                    }
                }
                17 => {
                    // FMU state: save, or restore the saved one (its state and time return).
                    if let (Some((h, s_saved, t_saved)), true) = (saved, rng.chance(0.5)) {
                        m.judge(
                            "SetFMUState",
                            (a.set_state)(c, h),
                            Expect::Ok(s_saved),
                            failures,
                        );
                        m.time = t_saved;
                    } else {
                        let mut h = saved.map_or(ptr::null_mut(), |s| s.0);
                        let s = (a.get_state)(c, &mut h);
                        m.judge("GetFMUState", s, Expect::Ok(st), failures);
                        if s == OK {
                            saved = Some((h, st, m.time));
                        }
                    }
                }
                _ => {
                    // The unsupported parts: always refused, nothing changes.
                    let s = match rng.below(3) {
                        0 => (a.config)(c),
                        1 => (a.evaluate)(c),
                        _ => (a.step_mode)(c),
                    };
                    m.judge("unsupported", s, Expect::Error, failures);
                }
            }
        }
        made += 1;
        if failures.len() > 20 {
            break;
        }
    }
    // SAFETY: the saved state and the live instance, each freed once.
    unsafe {
        if let Some((mut h, _, _)) = saved {
            assert_eq!((a.free_state)(c, &mut h), OK);
        }
        (a.free)(c);
    }
    made
}

#[test]
fn fmi3_call_sequences_follow_the_standard() {
    let sequences: usize = std::env::var("SEATVIB_FMI3_SEQUENCES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1500);
    let mut total = 0;
    let mut failures = Vec::new();
    for (k, id) in [
        "SeatedBody5DOF",
        "PolePlacementController",
        "QuarterCarSeat",
        "HalfCarSeat",
    ]
    .into_iter()
    .enumerate()
    {
        let fmu = load(id);
        let mut rng = Rng::new(20261216 + k as u64);
        let mut calls = 0;
        for _ in 0..sequences {
            calls += run_sequence(&fmu, &mut rng, 40, &mut failures);
        }
        println!("{id}: {sequences} FMI 3.0 sequences, {calls} calls");
        total += calls;
        assert!(failures.is_empty(), "{id}:\n{}", failures.join("\n"));
    }
    assert!(total > 0);
}
