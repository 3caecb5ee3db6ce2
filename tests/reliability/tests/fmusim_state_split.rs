//! fmusim 0.0.39's two-part runs (`--final-fmu-state-file` then `--initial-fmu-state-file`)
//! replayed on the built archives, FMI 2.0 and FMI 3.0 Co-Simulation, every FMU (issue 21).
//!
//! The stock C fmusim v0.0.39 (Reference-FMUs) passes the FMU-state handle itself, not a
//! pointer to it, to fmi2FreeFMUstate / fmi3FreeFMUState. Its call pattern, reproduced here:
//! part one initializes, steps to the split time, then GetFMUState(&state),
//! SerializedFMUStateSize, SerializeFMUState (the bytes go to the file) and
//! FreeFMUState(state); part two instantiates a new instance, DeserializeFMUState(bytes,
//! &state), SetFMUState(state), FreeFMUState(state), and steps on from the saved time. Each
//! FreeFMUState with the bare handle must free it and return Warning (not Error: fmusim
//! stops with status 3 on an error), and the second part must continue the first bit for bit
//! (compared with an unsplit run of the same inputs).

use std::ffi::{c_void, CString};
use std::path::PathBuf;
use std::ptr;

use seatvib_reliability::ffi::{FmuState, OK, WARNING};
use seatvib_reliability::fmu::Fmu;
use seatvib_reliability::fmu3::{instantiate_co_simulation, Archive, InstantiateCoSimulation};
use seatvib_reliability::md::{Causality, Ty};

/// Steps before the split and after it.
const STEPS: usize = 200;

/// The input value at step `k` for input number `i` (small, inside every plausibility range).
fn input(k: usize, i: usize) -> f64 {
    1e-3 * ((k as f64) * 0.05 + i as f64).sin()
}

#[test]
fn fmi2_split_run_with_fmusims_free_continues_bit_for_bit() {
    let _alone = seatvib_reliability::rss_exclusive();
    let fmus = Fmu::load_all().unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(fmus.len(), 4, "the four shipped FMI 2.0 archives");
    for fmu in &fmus {
        let id = fmu.id().to_string();
        let api = &fmu.api;
        let real = |c: Causality| -> Vec<u32> {
            let vars = fmu.md.vars.iter();
            vars.filter(|v| v.causality == c && v.ty == Ty::Real)
                .map(|v| v.vr)
                .collect()
        };
        let (inputs, outputs) = (real(Causality::Input), real(Causality::Output));
        let h = fmu.md.default_step.unwrap_or(1e-3);
        let mut u = vec![0.0; inputs.len()];
        let mut y = vec![0.0; outputs.len()];
        let mut run_steps = |inst: &mut seatvib_reliability::fmu::Instance, from, to| {
            let mut trace = Vec::new();
            for k in from..to {
                for (i, v) in u.iter_mut().enumerate() {
                    *v = input(k, i);
                }
                inst.set_reals(&inputs, &u).unwrap();
                inst.step(k as f64 * h, h).unwrap();
                inst.get_reals(&outputs, &mut y).unwrap();
                trace.push(y.clone());
            }
            trace
        };
        // The unsplit reference.
        let mut whole = fmu.instantiate("whole", 1).unwrap();
        whole.initialize(0.0).unwrap();
        let reference = run_steps(&mut whole, 0, 2 * STEPS);
        drop(whole);
        // Part one: to the split, then fmusim's save.
        let mut one = fmu.instantiate("one", 2).unwrap();
        one.initialize(0.0).unwrap();
        run_steps(&mut one, 0, STEPS);
        let mut state: FmuState = ptr::null_mut();
        let mut size = 0usize;
        // SAFETY: live component; `state` is a live handle, passed bare to the free as fmusim
        // 0.0.39 does (the FMU compares its address and never reads through it).
        let bytes = unsafe {
            assert_eq!((api.get_fmu_state)(one.c, &mut state), OK, "{id}");
            assert_eq!((api.serialized_fmu_state_size)(one.c, state, &mut size), OK);
            let mut bytes = vec![0u8; size];
            let s = (api.serialize_fmu_state)(one.c, state, bytes.as_mut_ptr().cast(), size);
            assert_eq!(s, OK, "{id}");
            let s = (api.free_fmu_state)(one.c, state as *mut FmuState);
            assert_eq!(s, WARNING, "{id}: fmi2FreeFMUstate(c, handle) in part one");
            // Freed: no longer a state of this instance.
            assert_ne!((api.set_fmu_state)(one.c, state), OK, "{id}");
            bytes
        };
        drop(one);
        // Part two: a new instance restored from the bytes, fmusim's free, then on.
        let mut two = fmu.instantiate("two", 3).unwrap();
        let mut state: FmuState = ptr::null_mut();
        // SAFETY: live component; `bytes` valid for its length; the bare-handle free as above.
        unsafe {
            let s = (api.de_serialize_fmu_state)(two.c, bytes.as_ptr().cast(), size, &mut state);
            assert_eq!(s, OK, "{id}");
            assert_eq!((api.set_fmu_state)(two.c, state), OK, "{id}");
            let s = (api.free_fmu_state)(two.c, state as *mut FmuState);
            assert_eq!(s, WARNING, "{id}: fmi2FreeFMUstate(c, handle) in part two");
        }
        let continued = run_steps(&mut two, STEPS, 2 * STEPS);
        assert_eq!(continued, reference[STEPS..], "{id}: the split run differs");
        assert!(
            reference.iter().flatten().any(|&v| v != 0.0),
            "{id}: the outputs never moved"
        );
    }
}

/// The FMI 3.0 functions fmusim's CS run calls (fmi3FunctionTypes.h; fmi3Boolean as u8).
struct Api3 {
    inst_cs: InstantiateCoSimulation,
    free: unsafe extern "C" fn(*mut c_void),
    enter_init: unsafe extern "C" fn(*mut c_void, u8, f64, f64, u8, f64) -> i32,
    exit_init: unsafe extern "C" fn(*mut c_void) -> i32,
    get64: unsafe extern "C" fn(*mut c_void, *const u32, usize, *mut f64, usize) -> i32,
    set64: unsafe extern "C" fn(*mut c_void, *const u32, usize, *const f64, usize) -> i32,
    do_step:
        unsafe extern "C" fn(*mut c_void, f64, f64, u8, *mut u8, *mut u8, *mut u8, *mut f64) -> i32,
    get_state: unsafe extern "C" fn(*mut c_void, *mut *mut c_void) -> i32,
    set_state: unsafe extern "C" fn(*mut c_void, *mut c_void) -> i32,
    free_state: unsafe extern "C" fn(*mut c_void, *mut *mut c_void) -> i32,
    size: unsafe extern "C" fn(*mut c_void, *mut c_void, *mut usize) -> i32,
    serialize: unsafe extern "C" fn(*mut c_void, *mut c_void, *mut u8, usize) -> i32,
    deserialize: unsafe extern "C" fn(*mut c_void, *const u8, usize, *mut *mut c_void) -> i32,
}

struct Fmu3 {
    id: String,
    token: CString,
    inputs: Vec<u32>,
    outputs: Vec<u32>,
    step: f64,
    api: Api3,
    /// The library `api` points into.
    _archive: Archive,
}

fn load3(path: &std::path::Path) -> Fmu3 {
    let archive = Archive::open(path);
    let doc = roxmltree::Document::parse(&archive.xml).unwrap();
    let scalars = |causality: &str| -> Vec<u32> {
        doc.descendants()
            .filter(|n| {
                n.has_tag_name("Float64")
                    && n.attribute("causality") == Some(causality)
                    && !n.children().any(|c| c.has_tag_name("Dimension"))
            })
            .map(|n| n.attribute("valueReference").unwrap().parse().unwrap())
            .collect()
    };
    let step = doc
        .descendants()
        .find(|n| n.has_tag_name("DefaultExperiment"))
        .and_then(|n| n.attribute("stepSize"))
        .map_or(1e-3, |s| s.parse().unwrap());
    macro_rules! sym {
        ($name:literal) => {
            // SAFETY: the symbols have the declared signatures; `archive` outlives `api` (both
            // in the returned `Fmu3`).
            unsafe { archive.symbol($name) }
        };
    }
    let api = Api3 {
        inst_cs: sym!(b"fmi3InstantiateCoSimulation"),
        free: sym!(b"fmi3FreeInstance"),
        enter_init: sym!(b"fmi3EnterInitializationMode"),
        exit_init: sym!(b"fmi3ExitInitializationMode"),
        get64: sym!(b"fmi3GetFloat64"),
        set64: sym!(b"fmi3SetFloat64"),
        do_step: sym!(b"fmi3DoStep"),
        get_state: sym!(b"fmi3GetFMUState"),
        set_state: sym!(b"fmi3SetFMUState"),
        free_state: sym!(b"fmi3FreeFMUState"),
        size: sym!(b"fmi3SerializedFMUStateSize"),
        serialize: sym!(b"fmi3SerializeFMUState"),
        deserialize: sym!(b"fmi3DeserializeFMUState"),
    };
    let (inputs, outputs) = (scalars("input"), scalars("output"));
    Fmu3 {
        id: archive.id.clone(),
        token: archive.token.clone(),
        inputs,
        outputs,
        step,
        api,
        _archive: archive,
    }
}

impl Fmu3 {
    fn instantiate(&self, name: &str) -> *mut c_void {
        let c = instantiate_co_simulation(self.api.inst_cs, name, &self.token);
        assert!(!c.is_null(), "{}", self.id);
        c
    }

    /// Steps `from..to` with the inputs of [`input`], returning the outputs after each step.
    fn run(&self, c: *mut c_void, from: usize, to: usize) -> Vec<Vec<f64>> {
        let (api, h) = (&self.api, self.step);
        let mut trace = Vec::new();
        let mut y = vec![0.0; self.outputs.len()];
        for k in from..to {
            let u: Vec<f64> = (0..self.inputs.len()).map(|i| input(k, i)).collect();
            let (mut event, mut term, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
            let (n_in, n_out) = (self.inputs.len(), self.outputs.len());
            // SAFETY: a live instance; arrays of the given lengths.
            unsafe {
                let s = (api.set64)(c, self.inputs.as_ptr(), n_in, u.as_ptr(), n_in);
                assert_eq!(s, OK, "{}", self.id);
                let t = k as f64 * h;
                let s = (api.do_step)(c, t, h, 1, &mut event, &mut term, &mut early, &mut last);
                assert_eq!(s, OK, "{}", self.id);
                let s = (api.get64)(c, self.outputs.as_ptr(), n_out, y.as_mut_ptr(), n_out);
                assert_eq!(s, OK, "{}", self.id);
            }
            trace.push(y.clone());
        }
        trace
    }
}

#[test]
fn fmi3_split_run_with_fmusims_free_continues_bit_for_bit() {
    let _alone = seatvib_reliability::rss_exclusive();
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../build/fmus/fmi3");
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e} (run scripts/build_fmus.sh)", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "fmu"))
        .collect();
    paths.sort();
    assert_eq!(paths.len(), 4, "the four shipped FMI 3.0 archives");
    for path in paths {
        let fmu = load3(&path);
        let (api, id) = (&fmu.api, fmu.id.as_str());
        let start = |c| {
            // SAFETY: a live instance.
            unsafe {
                assert_eq!((api.enter_init)(c, 0, 0.0, 0.0, 0, 0.0), OK, "{id}");
                assert_eq!((api.exit_init)(c), OK, "{id}");
            }
        };
        let whole = fmu.instantiate("whole");
        start(whole);
        let reference = fmu.run(whole, 0, 2 * STEPS);
        // SAFETY: live instance, freed once.
        unsafe { (api.free)(whole) };

        let one = fmu.instantiate("one");
        start(one);
        fmu.run(one, 0, STEPS);
        let mut state: *mut c_void = ptr::null_mut();
        let mut size = 0usize;
        // SAFETY: live instance; the bare-handle free is fmusim 0.0.39's call (the FMU compares
        // the address with its live states and never reads through it).
        let bytes = unsafe {
            assert_eq!((api.get_state)(one, &mut state), OK, "{id}");
            assert_eq!((api.size)(one, state, &mut size), OK, "{id}");
            let mut bytes = vec![0u8; size];
            assert_eq!((api.serialize)(one, state, bytes.as_mut_ptr(), size), OK);
            let s = (api.free_state)(one, state as *mut *mut c_void);
            assert_eq!(
                s, WARNING,
                "{id}: fmi3FreeFMUState(instance, handle) in part one"
            );
            assert_ne!((api.set_state)(one, state), OK, "{id}: freed");
            (api.free)(one);
            bytes
        };

        let two = fmu.instantiate("two");
        let mut state: *mut c_void = ptr::null_mut();
        // SAFETY: live instance; `bytes` valid for its length; the bare-handle free as above.
        unsafe {
            assert_eq!((api.deserialize)(two, bytes.as_ptr(), size, &mut state), OK);
            assert_eq!((api.set_state)(two, state), OK, "{id}");
            let s = (api.free_state)(two, state as *mut *mut c_void);
            assert_eq!(
                s, WARNING,
                "{id}: fmi3FreeFMUState(instance, handle) in part two"
            );
        }
        let continued = fmu.run(two, STEPS, 2 * STEPS);
        // SAFETY: live instance, freed once.
        unsafe { (api.free)(two) };
        assert_eq!(continued, reference[STEPS..], "{id}: the split run differs");
        assert!(
            reference.iter().flatten().any(|&v| v != 0.0),
            "{id}: the outputs never moved"
        );
    }
}
