//! The call-sequence fuzzer: a seeded generator of abstract call sequences and an executor
//! that runs them against a loaded FMU and checks every call against the [`crate::oracle`].
//!
//! A sequence is generated up front from its seed as a list of [`Action`]s whose arguments are
//! abstract where they depend on the run (which instance, which saved state, "the current
//! communication point"); the executor resolves them when it gets there. Any subset of a
//! sequence is therefore still executable, which is what the shrinker uses: it re-runs the
//! sequence with actions left out (the `keep` mask) until no action can be dropped.
//!
//! Checks after every call: the status is one the oracle allows; an `fmi2Error`/`fmi2Fatal`
//! (and an `fmi2Discard` while warnings are logged) comes with a logged message naming the
//! function; the logger gets format `"%s"` and the instance's own `componentEnvironment`; a
//! successful call logs no error; the memory callbacks are never called. After a refused call
//! and after accepted sets and state restores, every parameter and input is read back and must
//! equal the oracle's value ("a refused call changes nothing"); after a successful step every
//! Real output must be finite and the last successful time must be the oracle's time.

use std::ffi::{CStr, CString};
use std::fmt::Write as _;
use std::os::raw::{c_char, c_int};
use std::ptr;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::OnceLock;
use std::time::Instant;

use crate::ffi::{self, Component, FmuState, Status, Str, F};
use crate::fmu::Fmu;
use crate::logger;
use crate::md::{Causality, ModelDescription, Ty};
use crate::oracle::{cell_in, Allowed, Cell, InstModel, St, HUGE, HUGE_STEP};
use crate::prng::Rng;

/// At most this many live instances of the FMU under test per sequence.
pub const MAX_INSTANCES: usize = 3;
/// At most this many FMU states held per sequence.
pub const MAX_SLOTS: usize = 6;

/// How an `fmi2Instantiate` call is made.
#[derive(Clone, Debug)]
pub enum InstVariant {
    /// Valid arguments.
    Valid {
        /// `loggingOn` (any int).
        logging_on: c_int,
        /// `visible` (any int).
        visible: c_int,
        /// No logger callback.
        silent: bool,
        /// 0: the unpacked resources URI, 1: NULL, 2: `file:/` form with a trailing slash and
        /// percent-encoding, 3: not a URI.
        resources: u8,
        /// 0: plain name, 1: name with `%` directives, 2: a 2000-character name, 3: invalid
        /// UTF-8.
        name: u8,
    },
    /// `instanceName` NULL.
    NullName,
    /// `instanceName` "".
    EmptyName,
    /// `fmuGUID` NULL.
    NullGuid,
    /// A GUID of another FMU.
    WrongGuid,
    /// `fmi2ModelExchange`: the instance lives on and follows the oracle's ME table.
    ModelExchange,
    /// An `fmuType` that is neither.
    BadType(c_int),
    /// `functions` NULL.
    NullFunctions,
}

/// The `categories` argument of `fmi2SetDebugLogging`.
#[derive(Clone, Debug)]
pub enum Cats {
    /// n = 0, the array NULL or not.
    Zero {
        /// Pass NULL.
        null: bool,
    },
    /// Known categories, by index into the description's list.
    Known(Vec<usize>),
    /// A category the FMU does not declare.
    Unknown,
    /// n > 0 with a NULL array.
    NullArray,
    /// n = 1 with a NULL entry.
    NullEntry,
}

/// The value-reference argument of a get or set.
#[derive(Clone, Debug)]
pub enum Vrs {
    /// n = 0; NULL arrays or not.
    Empty {
        /// Pass NULL arrays.
        null: bool,
    },
    /// These value references (may be unknown, of another type, repeated).
    List(Vec<u32>),
    /// n > 0 with a NULL `vr` array.
    Null(usize),
}

impl Vrs {
    fn len(&self) -> usize {
        match self {
            Vrs::Empty { .. } => 0,
            Vrs::List(v) => v.len(),
            Vrs::Null(n) => *n,
        }
    }
}

/// `currentCommunicationPoint` of `fmi2DoStep`.
#[derive(Clone, Copy, Debug)]
pub enum TimeArg {
    /// The oracle's current time.
    Current,
    /// The current time plus `factor * max(1, |t|)` (well outside the tolerance).
    Off(f64),
    /// A fixed value (NaN, inf, ...).
    Raw(f64),
}

/// The `size` argument of `fmi2SerializeFMUstate`, relative to the needed size.
#[derive(Clone, Copy, Debug)]
pub enum SizeArg {
    /// Exactly the size `fmi2SerializedFMUstateSize` reported.
    Exact,
    /// One byte short.
    Short,
    /// One byte more (the standard leaves it to the FMU).
    Long,
    /// Zero.
    Zero,
}

/// Bytes for `fmi2DeSerializeFMUstate`.
#[derive(Clone, Copy, Debug)]
pub enum Bytes {
    /// An earlier serialized state of this sequence, unchanged.
    Blob(u8),
    /// ... cut to `frac` of its length (0 <= frac < 1).
    Truncated(u8, f64),
    /// ... with one bit flipped (position as a fraction of the length, bit).
    Flipped(u8, f64, u8),
    /// ... with one byte appended.
    Extended(u8),
    /// ... with the format version changed and the checksum recomputed (an "older
    /// version's" bytes).
    OtherVersion(u8),
    /// ... with the GUID hash changed and the checksum recomputed (a forged foreign state).
    OtherGuid(u8),
    /// ... with the state-machine code set to an invalid value, checksum recomputed.
    BadStateByte(u8),
    /// A serialized state of another FMU.
    Foreign(u8),
    /// Random bytes of this length.
    Garbage(u16, u64),
    /// size 0 with a NULL pointer.
    Empty,
}

/// Hostile handles: pointers of another FMU loaded in the same process.
#[derive(Clone, Copy, Debug)]
pub enum Hostile {
    /// Calls `fmi2<function>` of the FMU under test with another FMU's live component.
    ForeignComponent(u8),
    /// `fmi2SetFMUstate` with another FMU's FMU state.
    ForeignStateSet(u8),
    /// `fmi2FreeFMUstate` with another FMU's FMU state.
    ForeignStateFree(u8),
    /// One of this FMU's own live state handles passed where a pointer to a handle is expected
    /// (what fmusim 0.0.39 does in fmi2FreeFMUstate). `which`: 0 fmi2FreeFMUstate,
    /// 1 fmi2GetFMUstate, 2 fmi2DeSerializeFMUstate. fmi2FreeFMUstate frees a handle of the
    /// instance it is called on with fmi2Warning (interoperability with fmusim) and refuses
    /// another instance's; the others refuse without reading through it, and the state must
    /// stay usable.
    HandleAsPointer { i: u8, slot: u8, which: u8 },
    /// A pointer to a (live) state handle passed where the handle is expected. `which`:
    /// 0 fmi2SetFMUstate, 1 fmi2SerializedFMUstateSize, 2 fmi2SerializeFMUstate.
    PointerAsHandle { i: u8, slot: u8, which: u8 },
}

/// One abstract call (instance and slot selectors are taken modulo what exists).
#[derive(Clone, Debug)]
#[allow(missing_docs)]
pub enum Action {
    TypesPlatform,
    Version,
    Instantiate(InstVariant),
    FreeInstance(u8),
    SetDebugLogging {
        i: u8,
        on: c_int,
        cats: Cats,
    },
    SetupExperiment {
        i: u8,
        tol_defined: c_int,
        tol: f64,
        start: f64,
        stop_defined: c_int,
        /// stop = start + delta.
        stop_delta: f64,
    },
    Enter(u8),
    Exit(u8),
    Terminate(u8),
    Reset(u8),
    Get {
        i: u8,
        ty: Ty,
        vrs: Vrs,
        null_out: bool,
    },
    Set {
        i: u8,
        ty: Ty,
        vrs: Vrs,
        values: Vec<f64>,
        null_values: bool,
    },
    GetState {
        i: u8,
        slot: u8,
        null_arg: bool,
    },
    SetState {
        i: u8,
        slot: u8,
        null: bool,
    },
    FreeState {
        i: u8,
        slot: u8,
        null_arg: bool,
    },
    StateSize {
        i: u8,
        slot: u8,
        null_size: bool,
    },
    Serialize {
        i: u8,
        slot: u8,
        size: SizeArg,
        null_buf: bool,
    },
    Deserialize {
        i: u8,
        bytes: Bytes,
        null_state: bool,
    },
    /// 0: GetDirectionalDerivative, 1: SetRealInputDerivatives, 2: GetRealOutputDerivatives,
    /// 3: CancelStep.
    Unsupported {
        i: u8,
        which: u8,
        null_args: bool,
    },
    DoStep {
        i: u8,
        t: TimeArg,
        h: f64,
        no_prior: c_int,
    },
    /// which: 0 Status, 1 Real, 2 Integer, 3 Boolean, 4 String.
    StatusQuery {
        i: u8,
        which: u8,
        kind: c_int,
        null_out: bool,
    },
    /// A component function called with a NULL component (index into the component
    /// functions).
    NullComponent(u8),
    Hostile(Hostile),
    /// A Model Exchange function. which: 0 SetTime, 1 SetContinuousStates, 2 GetDerivatives,
    /// 3 GetEventIndicators, 4 GetContinuousStates, 5 GetNominalsOfContinuousStates,
    /// 6 EnterEventMode, 7 NewDiscreteStates, 8 EnterContinuousTimeMode,
    /// 9 CompletedIntegratorStep. `dn` is added to the right array size (nx or nz), `null`
    /// passes a NULL array or output pointer, `value` is the time (as a delta to the last
    /// time) or the state value written.
    Me {
        i: u8,
        which: u8,
        dn: i8,
        null: bool,
        value: f64,
    },
    /// A guided continuous-time loop on a Model Exchange instance, as an integrator calls
    /// it: (from event mode fmi2EnterContinuousTimeMode, then) `steps` times fmi2SetTime(t +
    /// h), fmi2SetContinuousStates (every state `x` times the step number),
    /// fmi2GetDerivatives, fmi2GetEventIndicators and fmi2CompletedIntegratorStep, all with
    /// valid sizes, and every `event_every`-th step an event (fmi2EnterEventMode,
    /// fmi2NewDiscreteStates, fmi2EnterContinuousTimeMode). Each call is checked by the
    /// oracle like a single [`Action::Me`].
    MeLoop {
        i: u8,
        steps: u8,
        h: f64,
        x: f64,
        event_every: u8,
    },
}

// ---------------------------------------------------------------------------------------------
// Generation
// ---------------------------------------------------------------------------------------------

fn special_real(rng: &mut Rng) -> f64 {
    const SPECIAL: [f64; 14] = [
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        0.0,
        -0.0,
        5e-324,
        1e-300,
        HUGE,
        -HUGE,
        1e300,
        f64::MAX,
        -f64::MAX,
        f64::MIN_POSITIVE,
        -1.0,
    ];
    SPECIAL[rng.below(SPECIAL.len())]
}

fn gen_real(rng: &mut Rng, start: f64, causality: Causality) -> f64 {
    let keep_start = if causality == Causality::Parameter {
        55
    } else {
        20
    };
    match rng.weighted(&[keep_start, 15, 20, 15, 8]) {
        0 => start,
        1 => start * (1.0 + (rng.unit() - 0.5) * 0.2),
        2 => (rng.unit() - 0.5) * 2.0,
        3 => special_real(rng),
        _ => (rng.unit() - 0.5) * 10f64.powf(rng.unit() * 15.0 - 5.0),
    }
}

fn gen_int(rng: &mut Rng, v: Option<&crate::md::Var>) -> f64 {
    let (lo, hi) = v
        .map(|v| (v.min.unwrap_or(-5.0), v.max.unwrap_or(5.0)))
        .unwrap_or((-5.0, 5.0));
    match rng.weighted(&[60, 10, 10, 5, 5, 10]) {
        0 => lo + rng.below((hi - lo).clamp(0.0, 1000.0) as usize + 1) as f64,
        1 => lo - 1.0,
        2 => hi + 1.0,
        3 => f64::from(i32::MIN),
        4 => f64::from(i32::MAX),
        _ => rng.below(3) as f64,
    }
}

fn gen_vrs(rng: &mut Rng, md: &ModelDescription, ty: Ty, for_set: bool) -> Vrs {
    match rng.weighted(&[8, 4, 70, 8, 3]) {
        0 => Vrs::Empty { null: true },
        1 => Vrs::Empty { null: false },
        3 => {
            // every variable of the type (readback of all outputs, bulk sets)
            let all: Vec<u32> = md
                .vars
                .iter()
                .filter(|v| v.ty.access() == ty)
                .map(|v| v.vr)
                .collect();
            if all.is_empty() {
                Vrs::List(vec![rng.below(200) as u32])
            } else {
                Vrs::List(all)
            }
        }
        4 => Vrs::Null(1 + rng.below(3)),
        _ => {
            let n = 1 + rng.weighted(&[50, 20, 10, 5]);
            let of_type: Vec<&crate::md::Var> =
                md.vars.iter().filter(|v| v.ty.access() == ty).collect();
            let settable: Vec<&crate::md::Var> = of_type
                .iter()
                .copied()
                .filter(|v| matches!(v.causality, Causality::Input | Causality::Parameter))
                .collect();
            let inputs: Vec<&crate::md::Var> = of_type
                .iter()
                .copied()
                .filter(|v| v.causality == Causality::Input)
                .collect();
            let mut list = Vec::with_capacity(n);
            for _ in 0..n {
                let vr = match rng.weighted(&[40, 25, 25, 4, 3, 3]) {
                    0 if for_set && !inputs.is_empty() => inputs[rng.below(inputs.len())].vr,
                    0 | 1 if for_set && !settable.is_empty() => {
                        settable[rng.below(settable.len())].vr
                    }
                    0..=2 if !of_type.is_empty() => of_type[rng.below(of_type.len())].vr,
                    3 => md.vars[rng.below(md.vars.len())].vr,
                    4 => md.vars.len() as u32 + rng.below(3) as u32,
                    _ => [u32::MAX, 9999, 1 << 31][rng.below(3)],
                };
                list.push(vr);
            }
            Vrs::List(list)
        }
    }
}

fn gen_values(rng: &mut Rng, md: &ModelDescription, ty: Ty, vrs: &Vrs) -> Vec<f64> {
    let n = vrs.len();
    (0..n)
        .map(|k| {
            let var = match vrs {
                Vrs::List(l) => md.var(l[k], ty),
                _ => None,
            };
            match ty {
                Ty::Real => {
                    let (start, causality) = var
                        .map(|v| (v.start.unwrap_or(0.0), v.causality))
                        .unwrap_or((0.0, Causality::Input));
                    gen_real(rng, start, causality)
                }
                Ty::Boolean => [0.0, 1.0, 1.0, 0.0, 2.0, -1.0, f64::from(i32::MIN)][rng.below(7)],
                _ => gen_int(rng, var),
            }
        })
        .collect()
}

fn gen_step(rng: &mut Rng, default: f64) -> f64 {
    match rng.weighted(&[45, 25, 10, 20]) {
        0 => default,
        1 => 10f64.powf(-6.0 + rng.unit() * 5.0),
        2 => [default * 0.5, default * 2.0, 0.1, 1.0][rng.below(4)],
        _ => [
            0.0,
            -0.0,
            -default,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            5e-324,
            1e-300,
            HUGE_STEP * 10.0,
            1e300,
            f64::MAX,
        ][rng.below(11)],
    }
}

fn gen_ty(rng: &mut Rng) -> Ty {
    [
        Ty::Real,
        Ty::Real,
        Ty::Real,
        Ty::Integer,
        Ty::Boolean,
        Ty::String,
    ][rng.below(6)]
}

/// The seed of sequence `n` of FMU `id` in a run with seed `seed` (the FMU is identified by
/// its model identifier, so adding FMUs to `build/fmus` does not change the others' seeds).
pub fn sequence_seed(seed: u64, id: &str, n: u64) -> u64 {
    crate::prng::mix(&[seed, fnv1a(id.as_bytes()), n])
}

/// Generates the abstract actions of one sequence.
pub fn generate(seed: u64, md: &ModelDescription, hostile: bool) -> Vec<Action> {
    let mut rng = Rng::new(seed);
    let default_step = md.default_step.unwrap_or(1e-3);
    let len = 1 + match rng.weighted(&[20, 50, 25, 5]) {
        0 => rng.below(8),
        1 => rng.below(40),
        2 => rng.below(80),
        _ => rng.below(200),
    };
    let mut out = Vec::with_capacity(len + 4);
    let valid = |rng: &mut Rng| InstVariant::Valid {
        logging_on: [0, 1, 0, 2][rng.below(4)],
        visible: [0, 1, -1][rng.below(3)],
        silent: rng.chance(0.05),
        resources: [0, 0, 0, 1, 2, 3][rng.below(6)],
        name: [0, 0, 0, 0, 1, 2, 3][rng.below(7)],
    };
    if rng.chance(0.95) {
        out.push(Action::Instantiate(
            if md.model_exchange && rng.chance(0.4) {
                InstVariant::ModelExchange
            } else {
                valid(&mut rng)
            },
        ));
    }
    if rng.chance(0.5) {
        out.push(Action::SetupExperiment {
            i: 0,
            tol_defined: 0,
            tol: 0.0,
            start: 0.0,
            stop_defined: 0,
            stop_delta: 0.0,
        });
        out.push(Action::Enter(0));
        out.push(Action::Exit(0));
    }
    let weights: [u32; 24] = [
        1,  // 0 types/version
        3,  // 1 instantiate
        2,  // 2 free
        3,  // 3 debug logging
        5,  // 4 setup
        6,  // 5 enter
        6,  // 6 exit
        3,  // 7 terminate
        3,  // 8 reset
        12, // 9 get
        14, // 10 set
        4,  // 11 get state
        4,  // 12 set state
        3,  // 13 free state
        2,  // 14 state size
        3,  // 15 serialize
        4,  // 16 deserialize
        2,  // 17 unsupported
        18, // 18 do step
        3,  // 19 status
        1,  // 20 null component
        u32::from(hostile),
        u32::from(md.model_exchange) * 16, // 22 ME functions
        u32::from(md.model_exchange) * 4,  // 23 guided continuous-time loop
    ];
    for _ in 0..len {
        let i = rng.below(4) as u8;
        let slot = rng.below(MAX_SLOTS) as u8;
        let action = match rng.weighted(&weights) {
            0 => {
                if rng.chance(0.5) {
                    Action::TypesPlatform
                } else {
                    Action::Version
                }
            }
            1 => Action::Instantiate(match rng.weighted(&[70, 4, 4, 4, 4, 4, 4, 4]) {
                0 => valid(&mut rng),
                1 => InstVariant::NullName,
                2 => InstVariant::EmptyName,
                3 => InstVariant::NullGuid,
                4 => InstVariant::WrongGuid,
                5 => InstVariant::ModelExchange,
                6 => InstVariant::BadType([2, -1, 77][rng.below(3)]),
                _ => InstVariant::NullFunctions,
            }),
            2 => Action::FreeInstance(i),
            3 => Action::SetDebugLogging {
                i,
                on: [0, 1, 1, 5][rng.below(4)],
                cats: match rng.weighted(&[30, 10, 40, 8, 6, 6]) {
                    0 => Cats::Zero { null: true },
                    1 => Cats::Zero { null: false },
                    2 => {
                        let n = md.log_categories.len().max(1);
                        Cats::Known((0..1 + rng.below(n)).map(|_| rng.below(n)).collect())
                    }
                    3 => Cats::Unknown,
                    4 => Cats::NullArray,
                    _ => Cats::NullEntry,
                },
            },
            4 => {
                let start = match rng.weighted(&[60, 20, 20]) {
                    0 => 0.0,
                    1 => (rng.unit() - 0.5) * 20.0,
                    _ => special_real(&mut rng),
                };
                Action::SetupExperiment {
                    i,
                    tol_defined: rng.below(2) as c_int,
                    tol: if rng.chance(0.8) {
                        1e-6
                    } else {
                        special_real(&mut rng)
                    },
                    start,
                    stop_defined: if rng.chance(0.4) { 1 } else { 0 },
                    stop_delta: [0.0, 0.01, 0.5, 5.0, -1.0, f64::NAN, f64::INFINITY][rng.below(7)],
                }
            }
            5 => Action::Enter(i),
            6 => Action::Exit(i),
            7 => Action::Terminate(i),
            8 => Action::Reset(i),
            9 => {
                let ty = gen_ty(&mut rng);
                Action::Get {
                    i,
                    ty,
                    vrs: gen_vrs(&mut rng, md, ty, false),
                    null_out: rng.chance(0.04),
                }
            }
            10 => {
                let ty = gen_ty(&mut rng);
                let vrs = gen_vrs(&mut rng, md, ty, true);
                let values = gen_values(&mut rng, md, ty, &vrs);
                Action::Set {
                    i,
                    ty,
                    vrs,
                    values,
                    null_values: rng.chance(0.04),
                }
            }
            11 => Action::GetState {
                i,
                slot,
                null_arg: rng.chance(0.05),
            },
            12 => Action::SetState {
                i,
                slot,
                null: rng.chance(0.1),
            },
            13 => Action::FreeState {
                i,
                slot,
                null_arg: rng.chance(0.1),
            },
            14 => Action::StateSize {
                i,
                slot,
                null_size: rng.chance(0.1),
            },
            15 => Action::Serialize {
                i,
                slot,
                size: [
                    SizeArg::Exact,
                    SizeArg::Exact,
                    SizeArg::Exact,
                    SizeArg::Short,
                    SizeArg::Long,
                    SizeArg::Zero,
                ][rng.below(6)],
                null_buf: rng.chance(0.05),
            },
            16 => {
                let k = rng.below(8) as u8;
                Action::Deserialize {
                    i,
                    bytes: match rng.weighted(&[30, 12, 12, 5, 5, 5, 5, 12, 6, 3]) {
                        0 => Bytes::Blob(k),
                        1 => Bytes::Truncated(k, rng.unit()),
                        2 => Bytes::Flipped(k, rng.unit(), rng.below(8) as u8),
                        3 => Bytes::Extended(k),
                        4 => Bytes::OtherVersion(k),
                        5 => Bytes::OtherGuid(k),
                        6 => Bytes::BadStateByte(k),
                        7 => Bytes::Foreign(k),
                        8 => Bytes::Garbage(rng.below(700) as u16, rng.next_u64()),
                        _ => Bytes::Empty,
                    },
                    null_state: rng.chance(0.04),
                }
            }
            17 => Action::Unsupported {
                i,
                which: rng.below(4) as u8,
                null_args: rng.chance(0.3),
            },
            18 => Action::DoStep {
                i,
                t: match rng.weighted(&[88, 8, 4]) {
                    0 => TimeArg::Current,
                    1 => TimeArg::Off([-1.0, 1.0, 1e-3, -1e-3, 1e6][rng.below(5)]),
                    _ => TimeArg::Raw(special_real(&mut rng)),
                },
                h: gen_step(&mut rng, default_step),
                no_prior: rng.below(2) as c_int,
            },
            19 => Action::StatusQuery {
                i,
                which: rng.below(5) as u8,
                kind: [0, 1, 2, 3, 2, 3, -1, 99][rng.below(8)],
                null_out: rng.chance(0.15),
            },
            20 => Action::NullComponent(rng.below(NULL_COMPONENT_CALLS) as u8),
            22 => Action::Me {
                i,
                which: rng.below(10) as u8,
                dn: if rng.chance(0.85) {
                    0
                } else {
                    [-1, 1, -2, 3, -100][rng.below(5)]
                },
                null: rng.chance(0.05),
                value: match rng.weighted(&[60, 15, 5, 5, 5, 10]) {
                    0 => rng.below(1000) as f64 * 1e-4,
                    1 => -(rng.below(1000) as f64) * 1e-4,
                    2 => f64::NAN,
                    3 => f64::INFINITY,
                    4 => f64::NEG_INFINITY,
                    _ => special_real(&mut rng).clamp(-1e3, 1e3),
                },
            },
            23 => Action::MeLoop {
                i,
                steps: 1 + rng.below(12) as u8,
                h: [1e-3, 1e-4, 0.01, 0.05][rng.below(4)],
                x: [1e-4, -1e-3, 1e-2, 0.0][rng.below(4)],
                event_every: [0, 2, 3, 5][rng.below(4)],
            },
            _ => Action::Hostile(match rng.below(5) {
                0 => Hostile::ForeignComponent(rng.below(NULL_COMPONENT_CALLS) as u8),
                1 => Hostile::ForeignStateSet(k8(&mut rng)),
                2 => Hostile::ForeignStateFree(k8(&mut rng)),
                3 => Hostile::HandleAsPointer {
                    i,
                    slot,
                    which: rng.below(3) as u8,
                },
                _ => Hostile::PointerAsHandle {
                    i,
                    slot,
                    which: rng.below(3) as u8,
                },
            }),
        };
        out.push(action);
    }
    out
}

fn k8(rng: &mut Rng) -> u8 {
    rng.below(8) as u8
}

// ---------------------------------------------------------------------------------------------
// Execution
// ---------------------------------------------------------------------------------------------

/// Which FMU function each `NullComponent`/`ForeignComponent` index calls.
const NULL_COMPONENT_CALLS: usize = 26;

/// A failed check.
#[derive(Clone, Debug)]
pub struct Failure {
    /// Index of the action (in the full sequence) during which it failed.
    pub action: usize,
    /// Short, stable description used to group failures (function, state, what).
    pub signature: String,
    /// Full description.
    pub message: String,
}

/// What running one sequence gave.
#[derive(Clone, Debug, Default)]
pub struct Outcome {
    /// FMI calls made (including probes and cleanup).
    pub calls: u64,
    /// The first failed check, if any.
    pub failure: Option<Failure>,
    /// The executed calls, one line each (only when tracing).
    pub trace: Vec<String>,
}

/// Counts of (function, oracle state, returned status) over a run.
#[derive(Clone, Debug)]
pub struct Coverage {
    /// `counts[f][state][status]`.
    pub counts: Vec<[[u64; 6]; 11]>,
}

impl Default for Coverage {
    fn default() -> Self {
        Coverage {
            counts: vec![[[0; 6]; 11]; ffi::FUNCTIONS.len()],
        }
    }
}

impl Coverage {
    fn add(&mut self, f: F, st: St, status: Status) {
        let s = status.clamp(0, 5) as usize;
        self.counts[f as usize][st as usize][s] += 1;
    }

    /// Checked calls counted, and of them the Model Exchange ones: calls of the ten
    /// ME-only functions or in event or continuous-time mode (ME calls of the common
    /// functions in instantiated, initialization, terminated or error are not told apart).
    pub fn me_calls(&self) -> (u64, u64) {
        let mut all = 0;
        let mut me = 0;
        for (f, row) in self.counts.iter().enumerate() {
            for (st, statuses) in row.iter().enumerate() {
                let n: u64 = statuses.iter().sum();
                all += n;
                if f >= F::SetTime as usize
                    || st == St::EventMode as usize
                    || st == St::ContinuousTimeMode as usize
                {
                    me += n;
                }
            }
        }
        (all, me)
    }

    /// Checked calls in continuous-time mode, and of them those that returned `fmi2OK`
    /// (how often the integrator's cells of the ME table are exercised).
    pub fn continuous_time_calls(&self) -> (u64, u64) {
        let ct = St::ContinuousTimeMode as usize;
        let all = self
            .counts
            .iter()
            .map(|row| row[ct].iter().sum::<u64>())
            .sum();
        let ok = self
            .counts
            .iter()
            .map(|row| row[ct][ffi::OK as usize])
            .sum();
        (all, ok)
    }

    /// Distinct (function, state, status) triples seen.
    pub fn cases(&self) -> usize {
        self.counts
            .iter()
            .flat_map(|f| f.iter().flat_map(|s| s.iter()))
            .filter(|&&c| c > 0)
            .count()
    }

    /// Distinct (function, state) pairs called.
    pub fn pairs(&self) -> usize {
        self.counts
            .iter()
            .flat_map(|f| f.iter())
            .filter(|s| s.iter().any(|&c| c > 0))
            .count()
    }

    /// Merges another coverage.
    pub fn merge(&mut self, other: &Coverage) {
        for (a, b) in self.counts.iter_mut().zip(&other.counts) {
            for (sa, sb) in a.iter_mut().zip(b) {
                for (x, y) in sa.iter_mut().zip(sb) {
                    *x += y;
                }
            }
        }
    }

    /// Lines `C f st status count` (for the child-to-parent protocol).
    pub fn lines(&self) -> Vec<String> {
        let mut out = Vec::new();
        for (f, row) in self.counts.iter().enumerate() {
            for (st, statuses) in row.iter().enumerate() {
                for (s, &c) in statuses.iter().enumerate() {
                    if c > 0 {
                        out.push(format!("C {f} {st} {s} {c}"));
                    }
                }
            }
        }
        out
    }

    /// Parses one `C ...` line.
    pub fn add_line(&mut self, line: &str) {
        let p: Vec<u64> = line
            .split_whitespace()
            .skip(1)
            .filter_map(|x| x.parse().ok())
            .collect();
        if let [f, st, s, c] = p[..] {
            if (f as usize) < self.counts.len() && st < 11 && s < 6 {
                self.counts[f as usize][st as usize][s as usize] += c;
            }
        }
    }
}

/// Watchdog shared state: the sequence seed and action index being run, and when the current
/// FMI call started (ms since [`clock`] start + 1; 0 when no call is running).
pub static WATCH_SEED: AtomicU64 = AtomicU64::new(0);
/// See [`WATCH_SEED`].
pub static WATCH_ACTION: AtomicUsize = AtomicUsize::new(0);
/// See [`WATCH_SEED`].
pub static WATCH_CALL_START: AtomicU64 = AtomicU64::new(0);

/// Milliseconds since the first call.
pub fn clock() -> u64 {
    static START: OnceLock<Instant> = OnceLock::new();
    START.get_or_init(Instant::now).elapsed().as_millis() as u64
}

/// Runs `f` as one watched FMI call.
fn watched<T>(f: impl FnOnce() -> T) -> T {
    WATCH_CALL_START.store(clock() + 1, Ordering::Relaxed);
    let r = f();
    WATCH_CALL_START.store(0, Ordering::Relaxed);
    r
}

struct Live {
    c: Component,
    id: usize,
    env: usize,
    name: String,
    logger: bool,
    model: InstModel,
    /// Whether warnings (fmi2Discard) are logged: None when unknown.
    warn_log: Option<bool>,
}

struct Slot {
    ptr: FmuState,
    snap: InstModel,
    creator: usize,
}

struct Blob {
    bytes: Vec<u8>,
}

/// Another FMU loaded in the same process: its serialized states (foreign bytes) and, for
/// hostile-handle tests, a live component and state.
pub struct Foreign {
    /// Model identifier.
    pub id: String,
    /// Serialized states.
    pub blobs: Vec<Vec<u8>>,
    /// A live component (kept for the runner's lifetime).
    pub component: Component,
    /// A live FMU state of that component (NULL once an FMU under test wrongly freed it).
    pub state: std::cell::Cell<FmuState>,
}

/// Runs sequences against one FMU.
pub struct Runner<'a> {
    fmu: &'a Fmu,
    foreign: Vec<Foreign>,
    /// Statistics over all sequences run.
    pub coverage: Coverage,
    hostile: bool,
    next_id: usize,
    /// When tracing, print each line at once (so a crash still shows the calls before it)
    /// instead of collecting them in [`Outcome::trace`].
    pub stream: bool,
}

const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(FNV_OFFSET, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// Re-seals bytes in the seatvib state layout (FNV-1a checksum in the last 8 bytes) after a
/// deliberate edit, so the edit itself, not the checksum, is what must be refused.
fn reseal(bytes: &mut [u8]) {
    if bytes.len() >= 8 {
        let n = bytes.len() - 8;
        let sum = fnv1a(&bytes[..n]);
        bytes[n..].copy_from_slice(&sum.to_le_bytes());
    }
}

fn c_name(name: &str) -> CString {
    CString::new(name).unwrap_or_default()
}

impl<'a> Runner<'a> {
    /// A runner for `fmu`; `others` are the other FMUs of the run (for foreign bytes and
    /// hostile handles).
    pub fn new(fmu: &'a Fmu, others: &'a [Fmu], hostile: bool) -> Self {
        let mut foreign = Vec::new();
        for other in others {
            if other.md.guid == fmu.md.guid {
                continue;
            }
            if let Some(f) = Self::foreign_from(other) {
                foreign.push(f);
            }
        }
        Runner {
            fmu,
            foreign,
            coverage: Coverage::default(),
            hostile,
            next_id: 0,
            stream: false,
        }
    }

    fn foreign_from(other: &Fmu) -> Option<Foreign> {
        let api = &other.api;
        let mut inst = other.instantiate("foreign", 0xF0F0)?;
        let mut blobs = Vec::new();
        blobs.push(inst.serialized_state().ok()?);
        inst.initialize(0.0).ok()?;
        let h = other.md.default_step.unwrap_or(1e-3);
        inst.step(0.0, h).ok()?;
        blobs.push(inst.serialized_state().ok()?);
        let mut state: FmuState = ptr::null_mut();
        // SAFETY: live component.
        unsafe { (api.get_fmu_state)(inst.c, &mut state) };
        let component = inst.c;
        std::mem::forget(inst);
        logger::clear();
        Some(Foreign {
            id: other.id().to_string(),
            blobs,
            component,
            state: std::cell::Cell::new(state),
        })
    }

    /// Runs one sequence (`keep[i] == false` leaves action `i` out).
    pub fn run(&mut self, seed: u64, keep: Option<&[bool]>, trace: bool) -> Outcome {
        let actions = generate(seed, &self.fmu.md, self.hostile);
        WATCH_SEED.store(seed, Ordering::Relaxed);
        self.next_id = 0;
        let mut ex = Exec {
            fmu: self.fmu,
            md: &self.fmu.md,
            foreign: &self.foreign,
            coverage: &mut self.coverage,
            next_id: &mut self.next_id,
            live: Vec::new(),
            slots: (0..MAX_SLOTS).map(|_| None).collect(),
            blobs: Vec::new(),
            out: Outcome::default(),
            trace,
            stream: self.stream,
            action: 0,
        };
        for (k, action) in actions.iter().enumerate() {
            if keep.is_some_and(|m| !m.get(k).copied().unwrap_or(true)) {
                continue;
            }
            ex.action = k;
            WATCH_ACTION.store(k, Ordering::Relaxed);
            if trace && self.stream {
                println!("#{k:<3} > {action:?}");
            }
            selftest(seed, k);
            if let Err(f) = ex.step(action) {
                ex.out.failure = Some(f);
                break;
            }
        }
        if let Err(f) = ex.cleanup() {
            if ex.out.failure.is_none() {
                ex.out.failure = Some(f);
            }
        }
        std::mem::take(&mut ex.out)
    }

    /// Frees the foreign components and states.
    pub fn close(self, others: &[Fmu]) {
        for f in &self.foreign {
            if let Some(other) = others.iter().find(|o| o.id() == f.id) {
                let mut s = f.state.get();
                // SAFETY: the component and state were made by this FMU and are live.
                unsafe {
                    (other.api.free_fmu_state)(f.component, &mut s);
                    (other.api.free_instance)(f.component);
                }
            }
        }
        logger::clear();
    }
}

struct Exec<'r, 'a> {
    fmu: &'a Fmu,
    md: &'a ModelDescription,
    foreign: &'r [Foreign],
    coverage: &'r mut Coverage,
    next_id: &'r mut usize,
    live: Vec<Live>,
    slots: Vec<Option<Slot>>,
    blobs: Vec<Blob>,
    out: Outcome,
    trace: bool,
    stream: bool,
    action: usize,
}

type Check = Result<(), Failure>;

fn fmt_vals(v: &[f64]) -> String {
    let parts: Vec<String> = v.iter().take(8).map(|x| format!("{x:e}")).collect();
    let more = if v.len() > 8 {
        format!(", ... ({} values)", v.len())
    } else {
        String::new()
    };
    format!("[{}{}]", parts.join(", "), more)
}

fn fmt_vrs(v: &Vrs) -> String {
    match v {
        Vrs::Empty { null } => format!("n=0 (arrays {})", if *null { "NULL" } else { "non-NULL" }),
        Vrs::Null(n) => format!("vr=NULL n={n}"),
        Vrs::List(l) => {
            let parts: Vec<String> = l.iter().take(8).map(|x| x.to_string()).collect();
            if l.len() > 8 {
                format!("vr=[{}, ... ({} refs)]", parts.join(", "), l.len())
            } else {
                format!("vr=[{}]", parts.join(", "))
            }
        }
    }
}

impl Exec<'_, '_> {
    fn fail(&self, signature: String, message: String) -> Failure {
        Failure {
            action: self.action,
            signature,
            message,
        }
    }

    fn note(&mut self, line: impl FnOnce() -> String) {
        if self.trace {
            let l = format!("#{:<3} {}", self.action, line());
            if self.stream {
                use std::io::Write as _;
                let mut out = std::io::stdout().lock();
                let _ = writeln!(out, "{l}");
                let _ = out.flush();
            } else {
                self.out.trace.push(l);
            }
        }
    }

    fn pick(&self, i: u8) -> Option<usize> {
        (!self.live.is_empty()).then(|| i as usize % self.live.len())
    }

    /// Checks a status and the log of a call on live instance `li` (None: a call without an
    /// instance, e.g. with a NULL component).
    fn check(
        &mut self,
        f: F,
        li: Option<usize>,
        st: St,
        status: Status,
        allowed: Allowed,
        what: &str,
    ) -> Check {
        self.out.calls += 1;
        self.coverage.add(f, st, status);
        let records = logger::take();
        let name = f.name();
        let trace_line = || {
            format!(
                "{name}({what}) in {st:?} -> {} (oracle allows {})",
                ffi::status_name(status),
                allowed.describe()
            )
        };
        if self.trace {
            let l = trace_line();
            self.note(|| l);
        }
        if logger::MEMORY_CALLBACKS.load(Ordering::Relaxed) != 0 {
            return Err(self.fail(
                format!("{name}: memory callback used"),
                format!(
                    "{}: the FMU called allocateMemory/freeMemory although it declares \
                     canNotUseMemoryManagementFunctions",
                    trace_line()
                ),
            ));
        }
        if !allowed.contains(status) {
            return Err(self.fail(
                format!(
                    "{name} in {st:?}: returned {} not in {}",
                    ffi::status_name(status),
                    allowed.describe()
                ),
                trace_line(),
            ));
        }
        let live = li.map(|i| &self.live[i]);
        for r in &records {
            if r.format != "%s" {
                return Err(self.fail(
                    format!("{name}: logger format"),
                    format!("{}: logger called with format {:?}", trace_line(), r.format),
                ));
            }
            if let Some(l) = live {
                if !l.logger {
                    return Err(self.fail(
                        format!("{name}: logged without a logger"),
                        format!(
                            "{}: a logger was called for an instance without one",
                            trace_line()
                        ),
                    ));
                }
                if r.env != l.env || r.instance != l.name {
                    return Err(self.fail(
                        format!("{name}: logger environment/name"),
                        format!(
                            "{}: logged with environment {:#x} / instance '{}', expected {:#x} / \
                             '{}'",
                            trace_line(),
                            r.env,
                            r.instance,
                            l.env,
                            l.name
                        ),
                    ));
                }
            }
        }
        let has_logger = live.map(|l| l.logger).unwrap_or(false);
        let named = |min: Status| {
            records
                .iter()
                .any(|r| r.status >= min && r.message.contains(name))
        };
        if has_logger && (status == ffi::ERROR || status == ffi::FATAL) && !named(ffi::ERROR) {
            return Err(self.fail(
                format!(
                    "{name} in {st:?}: {} without a message",
                    ffi::status_name(status)
                ),
                format!(
                    "{}: no logged message with status >= fmi2Error naming {name} (got {:?})",
                    trace_line(),
                    records.iter().map(|r| &r.message).collect::<Vec<_>>()
                ),
            ));
        }
        if has_logger
            && status == ffi::DISCARD
            && live.and_then(|l| l.warn_log) == Some(true)
            && !named(ffi::DISCARD)
        {
            return Err(self.fail(
                format!("{name} in {st:?}: Discard without a message"),
                format!(
                    "{}: warnings are logged but no message named {name}",
                    trace_line()
                ),
            ));
        }
        if status == ffi::OK && records.iter().any(|r| r.status >= ffi::ERROR) {
            return Err(self.fail(
                format!("{name} in {st:?}: OK but logged an error"),
                format!("{}: returned OK but logged {:?}", trace_line(), records),
            ));
        }
        if status == ffi::FATAL {
            if let Some(i) = li {
                self.live[i].model.st = St::Fatal;
            }
        }
        Ok(())
    }

    fn step(&mut self, action: &Action) -> Check {
        let api = self.fmu.api;
        match action {
            Action::TypesPlatform | Action::Version => {
                let (f, want) = if matches!(action, Action::TypesPlatform) {
                    (F::GetTypesPlatform, "default")
                } else {
                    (F::GetVersion, "2.0")
                };
                // SAFETY: no arguments; returns a static string.
                let p = watched(|| unsafe {
                    if f == F::GetTypesPlatform {
                        (api.get_types_platform)()
                    } else {
                        (api.get_version)()
                    }
                });
                self.out.calls += 1;
                self.coverage.add(f, St::Instantiated, ffi::OK);
                // SAFETY: checked for NULL; a static NUL-terminated string.
                let got = (!p.is_null())
                    .then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned());
                self.note(|| format!("{}() -> {got:?}", f.name()));
                if got.as_deref() != Some(want) {
                    return Err(self.fail(
                        format!("{} returned {got:?}", f.name()),
                        format!("{} returned {got:?}, expected {want:?}", f.name()),
                    ));
                }
                Ok(())
            }
            Action::Instantiate(v) => self.instantiate(v),
            Action::FreeInstance(i) => {
                let Some(k) = self.pick(*i) else {
                    return Ok(());
                };
                let l = self.live.remove(k);
                // SAFETY: a live component, not used afterwards.
                watched(|| unsafe { (api.free_instance)(l.c) });
                self.out.calls += 1;
                // fmi2FreeInstance frees the FMU states the instance made (FMI 2.0: all it
                // allocated): they are gone with it.
                for slot in self.slots.iter_mut() {
                    if slot.as_ref().is_some_and(|s| s.creator == l.id) {
                        *slot = None;
                    }
                }
                self.coverage.add(F::FreeInstance, l.model.st, ffi::OK);
                let records = logger::take();
                self.note(|| format!("fmi2FreeInstance(inst{}) in {:?}", l.id, l.model.st));
                if records.iter().any(|r| r.status >= ffi::ERROR) {
                    return Err(self.fail(
                        "fmi2FreeInstance logged an error".into(),
                        format!("fmi2FreeInstance in {:?} logged {records:?}", l.model.st),
                    ));
                }
                Ok(())
            }
            Action::SetDebugLogging { i, on, cats } => {
                let Some(k) = self.pick(*i) else {
                    return Ok(());
                };
                let st = self.live[k].model.st;
                let names: Vec<CString> = match cats {
                    Cats::Known(idx) => idx
                        .iter()
                        .filter_map(|&j| self.md.log_categories.get(j))
                        .map(|s| c_name(s))
                        .collect(),
                    Cats::Unknown => vec![c_name("noSuchCategory")],
                    _ => Vec::new(),
                };
                let mut ptrs: Vec<Str> = names.iter().map(|s| s.as_ptr()).collect();
                let (n, p): (usize, *const Str) = match cats {
                    Cats::Zero { null: true } => (0, ptr::null()),
                    Cats::Zero { null: false } => (0, [ptr::null()].as_ptr()),
                    Cats::NullArray => (2, ptr::null()),
                    Cats::NullEntry => {
                        ptrs = vec![ptr::null()];
                        (1, ptrs.as_ptr())
                    }
                    _ => (ptrs.len(), ptrs.as_ptr()),
                };
                let allowed = if cell_in(self.live[k].model.me, F::SetDebugLogging, st) == Cell::No
                {
                    Allowed::ERROR
                } else {
                    match cats {
                        Cats::Zero { .. } | Cats::Known(_) => Allowed::OK,
                        Cats::Unknown => Allowed::EITHER,
                        Cats::NullArray | Cats::NullEntry => Allowed::ERROR,
                    }
                };
                let c = self.live[k].c;
                // SAFETY: `p` points to `n` valid entries (or is NULL as the case demands).
                let status = watched(|| unsafe { (api.set_debug_logging)(c, *on, n, p) });
                let what = format!("inst{}, loggingOn={on}, {cats:?}", self.live[k].id);
                self.check(F::SetDebugLogging, Some(k), st, status, allowed, &what)?;
                if status == ffi::OK {
                    let warn_index = self
                        .md
                        .log_categories
                        .iter()
                        .position(|c| c == "logStatusWarning");
                    let l = &mut self.live[k];
                    match cats {
                        Cats::Zero { .. } => l.warn_log = Some(*on != 0),
                        Cats::Known(idx) => {
                            if warn_index.is_some_and(|w| idx.contains(&w)) {
                                l.warn_log = Some(*on != 0);
                            }
                        }
                        _ => l.warn_log = None,
                    }
                }
                Ok(())
            }
            Action::SetupExperiment {
                i,
                tol_defined,
                tol,
                start,
                stop_defined,
                stop_delta,
            } => {
                let Some(k) = self.pick(*i) else {
                    return Ok(());
                };
                let st = self.live[k].model.st;
                let stop = start + stop_delta;
                let mut allowed = if cell_in(self.live[k].model.me, F::SetupExperiment, st)
                    == Cell::No
                    || !start.is_finite()
                    || (*stop_defined != 0 && (!stop.is_finite() || stop < *start))
                {
                    Allowed::ERROR
                } else {
                    Allowed::OK
                };
                if allowed == Allowed::OK && *tol_defined != 0 && !(tol.is_finite() && *tol > 0.0) {
                    allowed = Allowed::EITHER;
                }
                let c = self.live[k].c;
                // SAFETY: live component, scalar arguments.
                let status = watched(|| unsafe {
                    (api.setup_experiment)(c, *tol_defined, *tol, *start, *stop_defined, stop)
                });
                let what = format!(
                    "inst{}, tol {tol_defined}/{tol:e}, start {start:e}, stop {stop_defined}/{stop:e}",
                    self.live[k].id
                );
                self.check(F::SetupExperiment, Some(k), st, status, allowed, &what)?;
                if status == ffi::OK {
                    let m = &mut self.live[k].model;
                    m.time = *start;
                    m.stop = (*stop_defined != 0).then_some(stop);
                } else {
                    self.probe(k)?;
                }
                Ok(())
            }
            Action::Enter(i) | Action::Exit(i) | Action::Terminate(i) | Action::Reset(i) => {
                let Some(k) = self.pick(*i) else {
                    return Ok(());
                };
                let (f, fp) = match action {
                    Action::Enter(_) => (F::EnterInitializationMode, api.enter_initialization_mode),
                    Action::Exit(_) => (F::ExitInitializationMode, api.exit_initialization_mode),
                    Action::Terminate(_) => (F::Terminate, api.terminate),
                    _ => (F::Reset, api.reset),
                };
                let m = &self.live[k].model;
                let st = m.st;
                let mut allowed = if cell_in(self.live[k].model.me, f, st) == Cell::No {
                    Allowed::ERROR
                } else {
                    Allowed::OK
                };
                if f == F::ExitInitializationMode && allowed == Allowed::OK && m.params_changed {
                    allowed = Allowed::EITHER;
                }
                let c = self.live[k].c;
                // SAFETY: live component.
                let status = watched(|| unsafe { fp(c) });
                let what = format!("inst{}", self.live[k].id);
                self.check(f, Some(k), st, status, allowed, &what)?;
                if status == ffi::OK {
                    let m = &mut self.live[k].model;
                    match f {
                        F::EnterInitializationMode => m.st = St::InitializationMode,
                        F::ExitInitializationMode if m.me => m.st = St::EventMode,
                        F::ExitInitializationMode => m.st = St::StepComplete,
                        F::Terminate => m.st = St::Terminated,
                        _ => *m = InstModel::new_in(self.md, m.me),
                    }
                } else {
                    self.probe(k)?;
                }
                Ok(())
            }
            Action::Get {
                i,
                ty,
                vrs,
                null_out,
            } => {
                let Some(k) = self.pick(*i) else {
                    return Ok(());
                };
                self.get(k, *ty, vrs, *null_out)
            }
            Action::Set {
                i,
                ty,
                vrs,
                values,
                null_values,
            } => {
                let Some(k) = self.pick(*i) else {
                    return Ok(());
                };
                self.set(k, *ty, vrs, values, *null_values)
            }
            Action::GetState { i, slot, null_arg } => {
                let Some(k) = self.pick(*i) else {
                    return Ok(());
                };
                self.get_state(k, *slot as usize, *null_arg)
            }
            Action::SetState { i, slot, null } => {
                let Some(k) = self.pick(*i) else {
                    return Ok(());
                };
                self.set_state(k, *slot as usize, *null)
            }
            Action::FreeState { i, slot, null_arg } => {
                let Some(k) = self.pick(*i) else {
                    return Ok(());
                };
                self.free_state(k, *slot as usize, *null_arg)
            }
            Action::StateSize { i, slot, null_size } => {
                let Some(k) = self.pick(*i) else {
                    return Ok(());
                };
                self.state_size(k, *slot as usize, *null_size).map(|_| ())
            }
            Action::Serialize {
                i,
                slot,
                size,
                null_buf,
            } => {
                let Some(k) = self.pick(*i) else {
                    return Ok(());
                };
                self.serialize(k, *slot as usize, *size, *null_buf)
            }
            Action::Deserialize {
                i,
                bytes,
                null_state,
            } => {
                let Some(k) = self.pick(*i) else {
                    return Ok(());
                };
                self.deserialize(k, *bytes, *null_state)
            }
            Action::Unsupported {
                i,
                which,
                null_args,
            } => {
                let Some(k) = self.pick(*i) else {
                    return Ok(());
                };
                self.unsupported(k, *which, *null_args)
            }
            Action::DoStep { i, t, h, no_prior } => {
                let Some(k) = self.pick(*i) else {
                    return Ok(());
                };
                self.do_step(k, *t, *h, *no_prior)
            }
            Action::StatusQuery {
                i,
                which,
                kind,
                null_out,
            } => {
                let Some(k) = self.pick(*i) else {
                    return Ok(());
                };
                self.status_query(k, *which, *kind, *null_out)
            }
            Action::NullComponent(which) => {
                let (f, status) = call_component_fn(&api, ptr::null_mut(), *which);
                let allowed = if f == F::FreeInstance {
                    Allowed::OK
                } else {
                    Allowed::ERROR
                };
                self.check(f, None, St::Instantiated, status, allowed, "component=NULL")
            }
            Action::Hostile(h) => self.hostile(*h),
            Action::Me {
                i,
                which,
                dn,
                null,
                value,
            } => {
                let Some(k) = self.pick(*i) else {
                    return Ok(());
                };
                self.me_call(k, *which, *dn, *null, *value)
            }
            Action::MeLoop {
                i,
                steps,
                h,
                x,
                event_every,
            } => {
                let Some(k) = self.pick(*i) else {
                    return Ok(());
                };
                self.me_loop(k, *steps, *h, *x, *event_every)
            }
        }
    }

    /// [`Action::MeLoop`] on instance `k`. The `which` codes are those of [`Action::Me`].
    fn me_loop(&mut self, k: usize, steps: u8, h: f64, x: f64, event_every: u8) -> Check {
        const SET_TIME: u8 = 0;
        const SET_STATES: u8 = 1;
        const DERIVATIVES: u8 = 2;
        const INDICATORS: u8 = 3;
        const ENTER_EVENT: u8 = 6;
        const NEW_DISCRETE: u8 = 7;
        const ENTER_CONTINUOUS: u8 = 8;
        const COMPLETED: u8 = 9;
        if self.live[k].model.st == St::EventMode {
            self.me_call(k, ENTER_CONTINUOUS, 0, false, 0.0)?;
        }
        for step in 1..=steps {
            // The instance may have been freed or moved to another state by a refusal.
            if k >= self.live.len() || self.live[k].model.st != St::ContinuousTimeMode {
                return Ok(());
            }
            self.me_call(k, SET_TIME, 0, false, h)?;
            self.me_call(k, SET_STATES, 0, false, x * f64::from(step))?;
            self.me_call(k, DERIVATIVES, 0, false, 0.0)?;
            self.me_call(k, INDICATORS, 0, false, 0.0)?;
            self.me_call(k, COMPLETED, 0, false, 0.0)?;
            if event_every > 0 && step % event_every == 0 {
                self.me_call(k, ENTER_EVENT, 0, false, 0.0)?;
                self.me_call(k, NEW_DISCRETE, 0, false, 0.0)?;
                self.me_call(k, ENTER_CONTINUOUS, 0, false, 0.0)?;
            }
        }
        Ok(())
    }

    fn instantiate(&mut self, v: &InstVariant) -> Check {
        if self.live.len() >= MAX_INSTANCES {
            return Ok(());
        }
        let api = self.fmu.api;
        let id = *self.next_id;
        let env = 0x1000 + id * 16;
        let mut cb = logger::callbacks(env);
        let mut name = format!("inst{id}");
        let mut guid = c_name(&self.md.guid);
        let mut kind = ffi::CO_SIMULATION;
        let mut res = Some(c_name(&self.fmu.resource_uri));
        let mut name_bytes: Option<Vec<u8>> = None;
        let (mut logging_on, mut visible) = (0, 0);
        let mut expect_ok = false;
        let mut either = false;
        let mut functions_null = false;
        let mut name_null = false;
        match v {
            InstVariant::Valid {
                logging_on: on,
                visible: vis,
                silent,
                resources,
                name: nm,
            } => {
                expect_ok = true;
                logging_on = *on;
                visible = *vis;
                if *silent {
                    cb = logger::silent_callbacks(env);
                }
                match resources {
                    1 => res = None,
                    2 => res = Some(c_name("file:/tmp/seat%20vib/resources/")),
                    3 => {
                        res = Some(c_name("::not a uri::"));
                        either = true;
                    }
                    _ => {}
                }
                match nm {
                    1 => name = format!("inst{id}%s%n%d"),
                    2 => name = format!("inst{id}{}", "x".repeat(2000)),
                    3 => {
                        let mut b = format!("inst{id}").into_bytes();
                        b.extend_from_slice(&[0xff, 0xfe, b'!']);
                        name_bytes = Some(b);
                    }
                    _ => {}
                }
            }
            InstVariant::NullName => name_null = true,
            InstVariant::EmptyName => name = String::new(),
            InstVariant::NullGuid => guid = CString::default(),
            InstVariant::WrongGuid => guid = c_name("{00000000-0000-0000-0000-000000000000}"),
            InstVariant::ModelExchange => {
                kind = ffi::MODEL_EXCHANGE;
                // Accepted exactly when the FMU declares <ModelExchange>.
                expect_ok = self.md.model_exchange;
            }
            InstVariant::BadType(t) => kind = *t,
            InstVariant::NullFunctions => functions_null = true,
        }
        let name_c = match &name_bytes {
            Some(b) => CString::new(b.clone()).unwrap_or_default(),
            None => c_name(&name),
        };
        let reported_name = name_c.to_string_lossy().into_owned();
        let guid_p = if matches!(v, InstVariant::NullGuid) {
            ptr::null()
        } else {
            guid.as_ptr()
        };
        let name_p = if name_null {
            ptr::null()
        } else {
            name_c.as_ptr()
        };
        let res_p = res.as_ref().map_or(ptr::null(), |r| r.as_ptr());
        let cb_p: *const ffi::CallbackFunctions = if functions_null { ptr::null() } else { &cb };
        // SAFETY: every pointer is NULL or valid for the call.
        let c = watched(|| unsafe {
            (api.instantiate)(name_p, kind, guid_p, res_p, cb_p, visible, logging_on)
        });
        self.out.calls += 1;
        let returned = if c.is_null() { ffi::ERROR } else { ffi::OK };
        self.coverage
            .add(F::Instantiate, St::Instantiated, returned);
        let records = logger::take();
        self.note(|| {
            format!(
                "fmi2Instantiate({v:?}, name {:?}) -> {}",
                reported_name.chars().take(40).collect::<String>(),
                if c.is_null() { "NULL" } else { "instance" }
            )
        });
        let has_logger = !functions_null && cb.logger.is_some();
        // An FMU declaring <ModelExchange> must accept it; the instance lives on and follows
        // the oracle's Model Exchange table.
        let me = matches!(v, InstVariant::ModelExchange);
        if !c.is_null() {
            *self.next_id += 1;
            self.live.push(Live {
                c,
                id,
                env,
                name: reported_name.clone(),
                logger: has_logger,
                model: InstModel::new_in(self.md, me),
                warn_log: Some(logging_on != 0),
            });
        }
        if c.is_null() && (expect_ok && !either) {
            return Err(self.fail(
                "fmi2Instantiate: valid call returned NULL".into(),
                format!("fmi2Instantiate({v:?}) returned NULL; log {records:?}"),
            ));
        }
        if !c.is_null() && !expect_ok {
            return Err(self.fail(
                format!("fmi2Instantiate: accepted {v:?}"),
                format!("fmi2Instantiate({v:?}) returned an instance"),
            ));
        }
        for r in &records {
            if r.format != "%s" || r.env != env {
                return Err(self.fail(
                    "fmi2Instantiate: logger format/environment".into(),
                    format!("fmi2Instantiate({v:?}) logged {r:?} (expected env {env:#x})"),
                ));
            }
        }
        if c.is_null()
            && has_logger
            && !records
                .iter()
                .any(|r| r.status >= ffi::ERROR && r.message.contains("fmi2Instantiate"))
        {
            return Err(self.fail(
                format!("fmi2Instantiate: NULL without a message ({v:?})"),
                format!("fmi2Instantiate({v:?}) returned NULL without a logged error naming it"),
            ));
        }
        if !c.is_null() && records.iter().any(|r| r.status >= ffi::ERROR) {
            return Err(self.fail(
                "fmi2Instantiate: success logged an error".into(),
                format!("fmi2Instantiate({v:?}) logged {records:?}"),
            ));
        }
        Ok(())
    }

    /// Reads every tracked variable back and compares with the oracle (when the state allows
    /// reading them).
    fn probe(&mut self, k: usize) -> Check {
        let st = self.live[k].model.st;
        if !matches!(
            st,
            St::StepComplete | St::Terminated | St::Error | St::InitializationMode
        ) {
            return Ok(());
        }
        let api = self.fmu.api;
        let c = self.live[k].c;
        for ty in [Ty::Real, Ty::Integer, Ty::Boolean] {
            let idx: Vec<usize> = self
                .md
                .vars
                .iter()
                .enumerate()
                .filter(|(_, v)| v.ty.access() == ty && InstModel::tracked(v))
                .map(|(i, _)| i)
                .collect();
            if idx.is_empty() {
                continue;
            }
            let vrs: Vec<u32> = idx.iter().map(|&i| self.md.vars[i].vr).collect();
            let mut got = vec![0f64; vrs.len()];
            let status = match ty {
                Ty::Real => {
                    // SAFETY: arrays of vrs.len() elements.
                    watched(|| unsafe {
                        (api.get_real)(c, vrs.as_ptr(), vrs.len(), got.as_mut_ptr())
                    })
                }
                _ => {
                    let mut ints = vec![0 as c_int; vrs.len()];
                    let fp = if ty == Ty::Integer {
                        api.get_integer
                    } else {
                        api.get_boolean
                    };
                    // SAFETY: arrays of vrs.len() elements.
                    let s =
                        watched(|| unsafe { fp(c, vrs.as_ptr(), vrs.len(), ints.as_mut_ptr()) });
                    for (g, i) in got.iter_mut().zip(&ints) {
                        *g = f64::from(*i);
                    }
                    s
                }
            };
            let f = match ty {
                Ty::Real => F::GetReal,
                Ty::Integer => F::GetInteger,
                _ => F::GetBoolean,
            };
            let allowed = if st == St::InitializationMode {
                Allowed::EITHER
            } else {
                Allowed::OK
            };
            let what = format!(
                "probe inst{}, all {} parameters and inputs",
                self.live[k].id,
                vrs.len()
            );
            self.check(f, Some(k), st, status, allowed, &what)?;
            if status != ffi::OK {
                continue;
            }
            for (j, &i) in idx.iter().enumerate() {
                let want = self.live[k].model.values[i];
                let want = if ty == Ty::Boolean {
                    f64::from(u8::from(want != 0.0))
                } else {
                    want
                };
                if got[j] != want && !(got[j].is_nan() && want.is_nan()) {
                    let v = &self.md.vars[i];
                    return Err(self.fail(
                        format!("{} in {st:?}: value changed", f.name()),
                        format!(
                            "'{}' (vr {}) reads {:e}, the oracle expects {:e} (set by the last \
                             accepted call; a refused call must change nothing)",
                            v.name, v.vr, got[j], want
                        ),
                    ));
                }
            }
        }
        Ok(())
    }

    fn get(&mut self, k: usize, ty: Ty, vrs: &Vrs, null_out: bool) -> Check {
        let api = self.fmu.api;
        let n = vrs.len();
        let list: Option<Vec<u32>> = match vrs {
            Vrs::List(l) => Some(l.clone()),
            Vrs::Empty { null: false } => Some(Vec::new()),
            _ => None,
        };
        let st = self.live[k].model.st;
        let allowed = self.live[k]
            .model
            .expect_get(self.md, ty, list.as_deref(), null_out, n);
        let null_arrays = matches!(vrs, Vrs::Empty { null: true });
        let vr_p = match (&list, null_arrays) {
            (Some(l), false) if !l.is_empty() => l.as_ptr(),
            (Some(_), false) => [0u32].as_ptr(),
            _ => ptr::null(),
        };
        let c = self.live[k].c;
        let mut reals = vec![0f64; n.max(1)];
        let mut ints = vec![0 as c_int; n.max(1)];
        let mut strs: Vec<Str> = vec![ptr::null(); n.max(1)];
        let out_null = null_out || null_arrays;
        let (f, status) = match ty {
            Ty::Real => (
                F::GetReal,
                // SAFETY: arrays of n elements or NULL.
                watched(|| unsafe {
                    (api.get_real)(
                        c,
                        vr_p,
                        n,
                        if out_null {
                            ptr::null_mut()
                        } else {
                            reals.as_mut_ptr()
                        },
                    )
                }),
            ),
            Ty::Integer | Ty::Boolean | Ty::Enumeration => {
                let (f, fp) = if ty == Ty::Boolean {
                    (F::GetBoolean, api.get_boolean)
                } else {
                    (F::GetInteger, api.get_integer)
                };
                // SAFETY: as above.
                let s = watched(|| unsafe {
                    fp(
                        c,
                        vr_p,
                        n,
                        if out_null {
                            ptr::null_mut()
                        } else {
                            ints.as_mut_ptr()
                        },
                    )
                });
                (f, s)
            }
            Ty::String => (
                F::GetString,
                // SAFETY: as above.
                watched(|| unsafe {
                    (api.get_string)(
                        c,
                        vr_p,
                        n,
                        if out_null {
                            ptr::null_mut()
                        } else {
                            strs.as_mut_ptr()
                        },
                    )
                }),
            ),
        };
        let what = format!(
            "inst{}, {}{}",
            self.live[k].id,
            fmt_vrs(vrs),
            if null_out { ", value=NULL" } else { "" }
        );
        self.check(f, Some(k), st, status, allowed, &what)?;
        if status == ffi::OK {
            if let Some(l) = &list {
                // Booleans must read 0 or 1; tracked values must match the oracle.
                for (j, &vr) in l.iter().enumerate() {
                    let Some(i) = self
                        .md
                        .vars
                        .iter()
                        .position(|v| v.vr == vr && v.ty.access() == ty.access())
                    else {
                        continue;
                    };
                    let v = &self.md.vars[i];
                    let got = match ty {
                        Ty::Real => reals[j],
                        _ => f64::from(ints[j]),
                    };
                    if ty == Ty::Boolean && got != 0.0 && got != 1.0 {
                        return Err(self.fail(
                            "fmi2GetBoolean: not 0/1".into(),
                            format!("'{}' reads {got} (fmi2True is 1)", v.name),
                        ));
                    }
                    if InstModel::tracked(v) {
                        let want = self.live[k].model.values[i];
                        let want = if ty == Ty::Boolean {
                            f64::from(u8::from(want != 0.0))
                        } else {
                            want
                        };
                        if got != want {
                            return Err(self.fail(
                                format!("{} in {st:?}: wrong value", f.name()),
                                format!(
                                    "'{}' (vr {vr}) reads {got:e}, oracle expects {want:e}",
                                    v.name
                                ),
                            ));
                        }
                    }
                }
            }
        } else {
            self.probe(k)?;
        }
        Ok(())
    }

    fn set(&mut self, k: usize, ty: Ty, vrs: &Vrs, values: &[f64], null_values: bool) -> Check {
        let api = self.fmu.api;
        let n = vrs.len();
        let list: Option<Vec<u32>> = match vrs {
            Vrs::List(l) => Some(l.clone()),
            Vrs::Empty { null: false } => Some(Vec::new()),
            _ => None,
        };
        let null_arrays = matches!(vrs, Vrs::Empty { null: true });
        // What the FMU sees: Integers/Booleans as C ints.
        let ints: Vec<c_int> = values.iter().map(|&v| v as c_int).collect();
        let seen: Vec<f64> = match ty {
            Ty::Real => values.to_vec(),
            _ => ints.iter().map(|&i| f64::from(i)).collect(),
        };
        let st = self.live[k].model.st;
        let vals_opt = if null_values { None } else { Some(&seen[..]) };
        let allowed = self.live[k]
            .model
            .expect_set(self.md, ty, list.as_deref(), vals_opt, n);
        let vr_p = match (&list, null_arrays) {
            (Some(l), false) if !l.is_empty() => l.as_ptr(),
            (Some(_), false) => [0u32].as_ptr(),
            _ => ptr::null(),
        };
        let c = self.live[k].c;
        let cstr = c_name("text");
        let strs: Vec<Str> = vec![cstr.as_ptr(); n.max(1)];
        let vnull = null_values || null_arrays;
        let (f, status) = match ty {
            Ty::Real => (
                F::SetReal,
                // SAFETY: arrays of n elements or NULL.
                watched(|| unsafe {
                    (api.set_real)(
                        c,
                        vr_p,
                        n,
                        if vnull || values.is_empty() {
                            ptr::null()
                        } else {
                            values.as_ptr()
                        },
                    )
                }),
            ),
            Ty::Integer | Ty::Boolean | Ty::Enumeration => {
                let (f, fp) = if ty == Ty::Boolean {
                    (F::SetBoolean, api.set_boolean)
                } else {
                    (F::SetInteger, api.set_integer)
                };
                // SAFETY: as above.
                let s = watched(|| unsafe {
                    fp(
                        c,
                        vr_p,
                        n,
                        if vnull || ints.is_empty() {
                            ptr::null()
                        } else {
                            ints.as_ptr()
                        },
                    )
                });
                (f, s)
            }
            Ty::String => (
                F::SetString,
                // SAFETY: as above.
                watched(|| unsafe {
                    (api.set_string)(c, vr_p, n, if vnull { ptr::null() } else { strs.as_ptr() })
                }),
            ),
        };
        let what = format!(
            "inst{}, {}, value={}",
            self.live[k].id,
            fmt_vrs(vrs),
            if vnull {
                "NULL".to_string()
            } else {
                fmt_vals(&seen)
            }
        );
        self.check(f, Some(k), st, status, allowed, &what)?;
        if status == ffi::OK {
            if let Some(l) = &list {
                let stored: Vec<f64> = match ty {
                    Ty::Boolean => seen
                        .iter()
                        .map(|&v| f64::from(u8::from(v != 0.0)))
                        .collect(),
                    _ => seen.clone(),
                };
                self.live[k]
                    .model
                    .apply_set(self.md, ty.access(), l, &stored);
            }
        }
        self.probe(k)
    }

    fn take_slot_for(&mut self, k: usize, slot: usize) -> Option<usize> {
        let id = self.live[k].id;
        match &self.slots[slot] {
            Some(s) if s.creator == id => Some(slot),
            None => Some(slot),
            Some(_) => self.slots.iter().position(|s| s.is_none()),
        }
    }

    fn get_state(&mut self, k: usize, slot: usize, null_arg: bool) -> Check {
        let api = self.fmu.api;
        let st = self.live[k].model.st;
        let Some(slot) = self.take_slot_for(k, slot) else {
            return Ok(());
        };
        let allowed = if cell_in(self.live[k].model.me, F::GetFmuState, st) == Cell::No
            || null_arg
            || !self.md.can_get_set_state
        {
            Allowed::ERROR
        } else {
            Allowed::OK
        };
        let mut p: FmuState = self.slots[slot].as_ref().map_or(ptr::null_mut(), |s| s.ptr);
        let c = self.live[k].c;
        let arg: *mut FmuState = if null_arg { ptr::null_mut() } else { &mut p };
        // SAFETY: `arg` is NULL or points to NULL / a state of this instance.
        let status = watched(|| unsafe { (api.get_fmu_state)(c, arg) });
        let what = format!(
            "inst{}, slot {slot}{}",
            self.live[k].id,
            if null_arg {
                ", FMUstate*=NULL"
            } else if self.slots[slot].is_some() {
                " (reused)"
            } else {
                ""
            }
        );
        self.check(F::GetFmuState, Some(k), st, status, allowed, &what)?;
        if status == ffi::OK {
            if p.is_null() {
                return Err(self.fail(
                    "fmi2GetFMUstate: OK with NULL state".into(),
                    "fmi2GetFMUstate returned OK but left *FMUstate NULL".into(),
                ));
            }
            let snap = self.live[k].model.clone();
            self.slots[slot] = Some(Slot {
                ptr: p,
                snap,
                creator: self.live[k].id,
            });
        } else {
            self.probe(k)?;
        }
        Ok(())
    }

    fn set_state(&mut self, k: usize, slot: usize, null: bool) -> Check {
        let api = self.fmu.api;
        let st = self.live[k].model.st;
        let id = self.live[k].id;
        let (p, cross) = match (&self.slots[slot], null) {
            (Some(s), false) => (s.ptr, s.creator != id),
            _ => (ptr::null_mut(), false),
        };
        let other_interface = self.slots[slot]
            .as_ref()
            .is_some_and(|s| s.snap.me != self.live[k].model.me);
        let allowed = if cell_in(self.live[k].model.me, F::SetFmuState, st) == Cell::No
            || p.is_null()
            || !self.md.can_get_set_state
            || other_interface
        {
            Allowed::ERROR
        } else if cross {
            Allowed::EITHER
        } else {
            Allowed::OK
        };
        let c = self.live[k].c;
        // SAFETY: `p` is NULL or a live state of this FMU.
        let status = watched(|| unsafe { (api.set_fmu_state)(c, p) });
        let what = format!(
            "inst{id}, {}",
            if p.is_null() {
                "FMUstate=NULL".to_string()
            } else {
                format!(
                    "slot {slot}{}",
                    if cross { " (of another instance)" } else { "" }
                )
            }
        );
        self.check(F::SetFmuState, Some(k), st, status, allowed, &what)?;
        if status == ffi::OK {
            if let Some(s) = &self.slots[slot] {
                self.live[k].model = s.snap.clone();
            }
        }
        self.probe(k)
    }

    fn free_state(&mut self, k: usize, slot: usize, null_arg: bool) -> Check {
        let api = self.fmu.api;
        let st = self.live[k].model.st;
        let id = self.live[k].id;
        let cross = self.slots[slot].as_ref().is_some_and(|s| s.creator != id);
        let mut p: FmuState = self.slots[slot].as_ref().map_or(ptr::null_mut(), |s| s.ptr);
        let allowed = if cell_in(self.live[k].model.me, F::FreeFmuState, st) == Cell::No
            || !self.md.can_get_set_state
        {
            Allowed::ERROR
        } else if null_arg || cross {
            Allowed::EITHER
        } else {
            Allowed::OK
        };
        let had = !p.is_null();
        let c = self.live[k].c;
        let arg: *mut FmuState = if null_arg { ptr::null_mut() } else { &mut p };
        // SAFETY: `arg` is NULL or points to NULL / a live state of this FMU.
        let status = watched(|| unsafe { (api.free_fmu_state)(c, arg) });
        let what = format!(
            "inst{id}, {}",
            if null_arg {
                "FMUstate*=NULL".to_string()
            } else if had {
                format!("slot {slot}")
            } else {
                "*FMUstate=NULL".to_string()
            }
        );
        self.check(F::FreeFmuState, Some(k), st, status, allowed, &what)?;
        if status == ffi::OK && !null_arg && had {
            if !p.is_null() {
                return Err(self.fail(
                    "fmi2FreeFMUstate: *FMUstate not set to NULL".into(),
                    "fmi2FreeFMUstate returned OK but did not set *FMUstate = NULL".into(),
                ));
            }
            self.slots[slot] = None;
        }
        self.probe(k)
    }

    fn state_size(
        &mut self,
        k: usize,
        slot: usize,
        null_size: bool,
    ) -> Result<Option<usize>, Failure> {
        let api = self.fmu.api;
        let st = self.live[k].model.st;
        let id = self.live[k].id;
        let (p, cross) = match &self.slots[slot] {
            Some(s) => (s.ptr, s.creator != id),
            None => (ptr::null_mut(), false),
        };
        let allowed = if cell_in(self.live[k].model.me, F::SerializedFmuStateSize, st) == Cell::No
            || p.is_null()
            || null_size
            || !self.md.can_serialize_state
        {
            Allowed::ERROR
        } else if cross {
            Allowed::EITHER
        } else {
            Allowed::OK
        };
        let mut size = 0usize;
        let c = self.live[k].c;
        let arg: *mut usize = if null_size {
            ptr::null_mut()
        } else {
            &mut size
        };
        // SAFETY: `p` NULL or a live state; `arg` NULL or valid.
        let status = watched(|| unsafe { (api.serialized_fmu_state_size)(c, p, arg) });
        let what = format!(
            "inst{id}, {}{}",
            if p.is_null() {
                "FMUstate=NULL".to_string()
            } else {
                format!("slot {slot}")
            },
            if null_size { ", size=NULL" } else { "" }
        );
        self.check(
            F::SerializedFmuStateSize,
            Some(k),
            st,
            status,
            allowed,
            &what,
        )?;
        if status == ffi::OK {
            if size == 0 {
                return Err(self.fail(
                    "fmi2SerializedFMUstateSize: size 0".into(),
                    "fmi2SerializedFMUstateSize returned OK with size 0".into(),
                ));
            }
            return Ok(Some(size));
        }
        self.probe(k)?;
        Ok(None)
    }

    fn serialize(&mut self, k: usize, slot: usize, size_arg: SizeArg, null_buf: bool) -> Check {
        let api = self.fmu.api;
        let needed = self.state_size(k, slot, false)?;
        let st = self.live[k].model.st;
        let id = self.live[k].id;
        let (p, cross) = match &self.slots[slot] {
            Some(s) => (s.ptr, s.creator != id),
            None => (ptr::null_mut(), false),
        };
        let base = needed.unwrap_or(64);
        let size = match size_arg {
            SizeArg::Exact => base,
            SizeArg::Short => base - 1,
            SizeArg::Long => base + 1,
            SizeArg::Zero => 0,
        };
        let mut allowed = if cell_in(self.live[k].model.me, F::SerializeFmuState, st) == Cell::No
            || p.is_null()
            || needed.is_none()
            || (null_buf && size > 0)
            || size < base
        {
            Allowed::ERROR
        } else if size > base || cross {
            Allowed::EITHER
        } else {
            Allowed::OK
        };
        if !self.md.can_serialize_state {
            allowed = Allowed::ERROR;
        }
        let mut buf = vec![0u8; size.max(1)];
        let c = self.live[k].c;
        let bp: *mut c_char = if null_buf {
            ptr::null_mut()
        } else {
            buf.as_mut_ptr().cast()
        };
        // SAFETY: `bp` is NULL or has `size` bytes.
        let status = watched(|| unsafe { (api.serialize_fmu_state)(c, p, bp, size) });
        let what = format!(
            "inst{id}, {}, size {size} ({size_arg:?} of {base}){}",
            if p.is_null() {
                "FMUstate=NULL".to_string()
            } else {
                format!("slot {slot}")
            },
            if null_buf { ", buffer=NULL" } else { "" }
        );
        self.check(F::SerializeFmuState, Some(k), st, status, allowed, &what)?;
        if status == ffi::OK && size == base {
            buf.truncate(size);
            if self.blobs.len() < 8 {
                self.blobs.push(Blob { bytes: buf });
                self.blob_snaps_push(slot);
            }
        }
        self.probe(k)
    }

    fn blob_snaps_push(&mut self, slot: usize) {
        let snap = self.slots[slot].as_ref().map(|s| s.snap.clone());
        BLOB_SNAPS.with(|b| b.borrow_mut().push(snap));
    }

    fn deserialize(&mut self, k: usize, bytes: Bytes, null_state: bool) -> Check {
        let api = self.fmu.api;
        let st = self.live[k].model.st;
        let id = self.live[k].id;
        let nb = self.blobs.len();
        let blob = |j: u8| -> Option<(usize, Vec<u8>)> {
            (nb > 0).then(|| {
                let j = j as usize % nb;
                (j, self.blobs[j].bytes.clone())
            })
        };
        // (bytes, valid: Some(blob index) if the bytes are an unchanged blob)
        let (data, valid, label): (Option<Vec<u8>>, Option<usize>, String) = match bytes {
            Bytes::Blob(j) => match blob(j) {
                Some((j, b)) => (Some(b), Some(j), format!("blob {j}")),
                None => return Ok(()),
            },
            Bytes::Truncated(j, frac) => match blob(j) {
                Some((j, mut b)) => {
                    let len = ((b.len() as f64) * frac) as usize;
                    b.truncate(len.min(b.len() - 1));
                    let l = b.len();
                    (Some(b), None, format!("blob {j} truncated to {l} bytes"))
                }
                None => return Ok(()),
            },
            Bytes::Flipped(j, pos, bit) => match blob(j) {
                Some((j, mut b)) => {
                    let at = ((b.len() as f64) * pos) as usize % b.len();
                    b[at] ^= 1 << (bit % 8);
                    (
                        Some(b),
                        None,
                        format!("blob {j} with bit {bit} of byte {at} flipped"),
                    )
                }
                None => return Ok(()),
            },
            Bytes::Extended(j) => match blob(j) {
                Some((j, mut b)) => {
                    b.push(0);
                    (Some(b), None, format!("blob {j} plus one byte"))
                }
                None => return Ok(()),
            },
            Bytes::OtherVersion(j) | Bytes::OtherGuid(j) | Bytes::BadStateByte(j) => {
                match blob(j) {
                    Some((j, mut b)) => {
                        let what = match bytes {
                            Bytes::OtherVersion(_) => {
                                if b.len() > 12 {
                                    b[8] = b[8].wrapping_add(1);
                                }
                                "format version + 1"
                            }
                            Bytes::OtherGuid(_) => {
                                if b.len() > 20 {
                                    b[12] ^= 0x5a;
                                }
                                "GUID hash changed"
                            }
                            _ => {
                                // Serialized layout version 2: the state code (u32) at 24.
                                if b.len() > 28 {
                                    b[24] = 0x7f;
                                }
                                "state code 0x7f"
                            }
                        };
                        reseal(&mut b);
                        (
                            Some(b),
                            None,
                            format!("blob {j}, {what}, checksum resealed"),
                        )
                    }
                    None => return Ok(()),
                }
            }
            Bytes::Foreign(j) => {
                let all: Vec<(&str, &Vec<u8>)> = self
                    .foreign
                    .iter()
                    .flat_map(|f| f.blobs.iter().map(move |b| (f.id.as_str(), b)))
                    .collect();
                if all.is_empty() {
                    return Ok(());
                }
                let (from, b) = all[j as usize % all.len()];
                (
                    Some(b.clone()),
                    None,
                    format!("{} bytes of {from}", b.len()),
                )
            }
            Bytes::Garbage(len, seed) => {
                let mut r = Rng::new(seed);
                let b: Vec<u8> = (0..len).map(|_| r.next_u64() as u8).collect();
                (Some(b), None, format!("{len} random bytes"))
            }
            Bytes::Empty => (None, None, "NULL, size 0".into()),
        };
        // A state serialized by an instance of the other interface (CS vs ME) is refused: the
        // layer's policy, since the FMU state holds the interface's state machine.
        let other_interface = valid
            .and_then(|j| BLOB_SNAPS.with(|b| b.borrow().get(j).cloned().flatten()))
            .is_some_and(|snap| snap.me != self.live[k].model.me);
        let allowed = if cell_in(self.live[k].model.me, F::DeSerializeFmuState, st) == Cell::No
            || valid.is_none()
            || other_interface
            || null_state
            || !self.md.can_serialize_state
        {
            Allowed::ERROR
        } else {
            Allowed::OK
        };
        let (dp, dn) = match &data {
            Some(d) if !d.is_empty() => (d.as_ptr().cast::<c_char>(), d.len()),
            Some(d) => ([0 as c_char].as_ptr(), d.len()),
            None => (ptr::null(), 0),
        };
        let mut out: FmuState = ptr::null_mut();
        let arg: *mut FmuState = if null_state {
            ptr::null_mut()
        } else {
            &mut out
        };
        let c = self.live[k].c;
        // SAFETY: `dp` has `dn` bytes (or is NULL with 0); `arg` NULL or valid.
        let status = watched(|| unsafe { (api.de_serialize_fmu_state)(c, dp, dn, arg) });
        let what = format!(
            "inst{id}, {label}{}",
            if null_state { ", FMUstate*=NULL" } else { "" }
        );
        self.check(F::DeSerializeFmuState, Some(k), st, status, allowed, &what)?;
        if status == ffi::OK {
            if out.is_null() {
                return Err(self.fail(
                    "fmi2DeSerializeFMUstate: OK with NULL".into(),
                    "fmi2DeSerializeFMUstate returned OK but no state".into(),
                ));
            }
            let snap = valid
                .and_then(|j| BLOB_SNAPS.with(|b| b.borrow().get(j).cloned().flatten()))
                .unwrap_or_else(|| self.live[k].model.clone());
            match self.slots.iter().position(|s| s.is_none()) {
                Some(free) => {
                    self.slots[free] = Some(Slot {
                        ptr: out,
                        snap,
                        creator: id,
                    })
                }
                None => {
                    // SAFETY: the state was just made by this instance.
                    let s = watched(|| unsafe { (api.free_fmu_state)(c, &mut out) });
                    self.check(
                        F::FreeFmuState,
                        Some(k),
                        st,
                        s,
                        Allowed::OK,
                        "the deserialized state (no free slot)",
                    )?;
                }
            }
        } else if !out.is_null() {
            return Err(self.fail(
                "fmi2DeSerializeFMUstate: refused but returned a state".into(),
                format!("{what}: refused but wrote a state pointer"),
            ));
        }
        self.probe(k)
    }

    fn unsupported(&mut self, k: usize, which: u8, null_args: bool) -> Check {
        let api = self.fmu.api;
        let st = self.live[k].model.st;
        let c = self.live[k].c;
        let out_vr = self
            .md
            .vars
            .iter()
            .find(|v| v.causality == Causality::Output)
            .map_or(0, |v| v.vr);
        let in_vr = self
            .md
            .vars
            .iter()
            .find(|v| v.causality == Causality::Input)
            .map_or(0, |v| v.vr);
        let (u, kn) = ([out_vr], [in_vr]);
        let dv = [1.0f64];
        let mut du = [0.0f64];
        let order = [1 as c_int];
        let (up, kp) = if null_args {
            (ptr::null(), ptr::null())
        } else {
            (u.as_ptr(), kn.as_ptr())
        };
        let (f, capable, status) = match which % 4 {
            0 => (
                F::GetDirectionalDerivative,
                self.md.directional_derivative,
                // SAFETY: arrays of one element or NULL.
                watched(|| unsafe {
                    (api.get_directional_derivative)(
                        c,
                        up,
                        1,
                        kp,
                        1,
                        if null_args { ptr::null() } else { dv.as_ptr() },
                        if null_args {
                            ptr::null_mut()
                        } else {
                            du.as_mut_ptr()
                        },
                    )
                }),
            ),
            1 => (
                F::SetRealInputDerivatives,
                self.md.interpolate_inputs,
                // SAFETY: as above.
                watched(|| unsafe {
                    (api.set_real_input_derivatives)(
                        c,
                        kp,
                        1,
                        if null_args {
                            ptr::null()
                        } else {
                            order.as_ptr()
                        },
                        if null_args { ptr::null() } else { dv.as_ptr() },
                    )
                }),
            ),
            2 => (
                F::GetRealOutputDerivatives,
                self.md.max_output_derivative_order > 0,
                // SAFETY: as above.
                watched(|| unsafe {
                    (api.get_real_output_derivatives)(
                        c,
                        up,
                        1,
                        if null_args {
                            ptr::null()
                        } else {
                            order.as_ptr()
                        },
                        if null_args {
                            ptr::null_mut()
                        } else {
                            du.as_mut_ptr()
                        },
                    )
                }),
            ),
            _ => (
                F::CancelStep,
                false,
                // SAFETY: live component.
                watched(|| unsafe { (api.cancel_step)(c) }),
            ),
        };
        let allowed = if cell_in(self.live[k].model.me, f, st) == Cell::No || !capable || null_args
        {
            Allowed::ERROR
        } else {
            Allowed::EITHER
        };
        let what = format!(
            "inst{}{}",
            self.live[k].id,
            if null_args {
                ", NULL arrays, n=1"
            } else {
                ", n=1"
            }
        );
        self.check(f, Some(k), st, status, allowed, &what)?;
        self.probe(k)
    }

    /// One Model Exchange function on instance `k` (see [`Action::Me`]); on a CS instance
    /// every one must be refused.
    fn me_call(&mut self, k: usize, which: u8, dn: i8, null: bool, value: f64) -> Check {
        let api = &self.fmu.api;
        let c = self.live[k].c;
        let m = self.live[k].model.clone();
        let st = m.st;
        let id = self.live[k].id;
        let what = format!("inst{id}");
        let size = |want: usize| (want as i64 + i64::from(dn)).max(0) as usize;
        match which {
            0 => {
                let t = m.time + value;
                let allowed = m.expect_set_time(t);
                // SAFETY: live component.
                let status = watched(|| unsafe { (api.set_time)(c, t) });
                self.note(|| format!("fmi2SetTime(inst{}, {t}) -> {status}", id));
                self.check(F::SetTime, Some(k), st, status, allowed, &what)?;
                if status == ffi::OK {
                    self.live[k].model.time = t;
                } else {
                    self.probe(k)?;
                }
            }
            1..=5 => {
                let f = [
                    F::SetContinuousStates,
                    F::GetDerivatives,
                    F::GetEventIndicators,
                    F::GetContinuousStates,
                    F::GetNominalsOfContinuousStates,
                ][which as usize - 1];
                let want = if f == F::GetEventIndicators {
                    self.md.event_indicators
                } else {
                    self.md.states
                };
                let n = size(want);
                let mut buf = vec![value; n];
                let finite = f != F::SetContinuousStates || n == 0 || value.is_finite();
                let allowed = m.expect_vector(self.md, f, n, null, finite);
                let p = if null {
                    ptr::null_mut()
                } else {
                    buf.as_mut_ptr()
                };
                let status = watched(|| match f {
                    // SAFETY: live component; `p` is NULL or holds n values.
                    F::SetContinuousStates => unsafe { (api.set_continuous_states)(c, p, n) },
                    // SAFETY: as above.
                    F::GetDerivatives => unsafe { (api.get_derivatives)(c, p, n) },
                    // SAFETY: as above.
                    F::GetEventIndicators => unsafe { (api.get_event_indicators)(c, p, n) },
                    // SAFETY: as above.
                    F::GetContinuousStates => unsafe { (api.get_continuous_states)(c, p, n) },
                    // SAFETY: as above.
                    _ => unsafe { (api.get_nominals_of_continuous_states)(c, p, n) },
                });
                self.note(|| {
                    format!(
                        "{}(inst{}, n={n}, null={null}, {value}) -> {status}",
                        f.name(),
                        id
                    )
                });
                self.check(f, Some(k), st, status, allowed, &what)?;
                if status == ffi::OK && f != F::SetContinuousStates {
                    if let Some(bad) = buf.iter().find(|x| !x.is_finite()) {
                        return Err(self.fail(
                            format!("{} in {st:?}: non-finite result", f.name()),
                            format!("{}: returned {bad}", f.name()),
                        ));
                    }
                }
                if status != ffi::OK {
                    self.probe(k)?;
                }
            }
            _ => {
                let f = [
                    F::EnterEventMode,
                    F::NewDiscreteStates,
                    F::EnterContinuousTimeMode,
                    F::CompletedIntegratorStep,
                ][which as usize - 6];
                let takes_pointer = matches!(f, F::NewDiscreteStates | F::CompletedIntegratorStep);
                let (allowed, next) = m.expect_mode(f, null && takes_pointer);
                let mut info = ffi::EventInfo::default();
                let (mut enter, mut term): (c_int, c_int) = (0, 0);
                let status = watched(|| match f {
                    // SAFETY: live component.
                    F::EnterEventMode => unsafe { (api.enter_event_mode)(c) },
                    // SAFETY: live component.
                    F::EnterContinuousTimeMode => unsafe { (api.enter_continuous_time_mode)(c) },
                    // SAFETY: live component; the pointer is NULL or valid.
                    F::NewDiscreteStates => unsafe {
                        (api.new_discrete_states)(c, if null { ptr::null_mut() } else { &mut info })
                    },
                    // SAFETY: live component; the pointers are NULL or valid.
                    _ => unsafe {
                        (api.completed_integrator_step)(
                            c,
                            1,
                            if null { ptr::null_mut() } else { &mut enter },
                            &mut term,
                        )
                    },
                });
                self.note(|| format!("{}(inst{}, null={null}) -> {status}", f.name(), id));
                self.check(f, Some(k), st, status, allowed, &what)?;
                if status == ffi::OK {
                    self.live[k].model.st = next;
                } else {
                    self.probe(k)?;
                }
            }
        }
        Ok(())
    }

    fn do_step(&mut self, k: usize, t: TimeArg, h: f64, no_prior: c_int) -> Check {
        let api = self.fmu.api;
        let m = &self.live[k].model;
        let st = m.st;
        let t = match t {
            TimeArg::Current => m.time,
            TimeArg::Off(f) => m.time + f * m.time.abs().max(1.0),
            TimeArg::Raw(x) => x,
        };
        let (allowed, refusal) = m.expect_do_step(t, h);
        let c = self.live[k].c;
        // SAFETY: live component, scalar arguments.
        let status = watched(|| unsafe { (api.do_step)(c, t, h, no_prior) });
        let what = format!(
            "inst{}, t={t:e}, h={h:e}, noSetFMUStatePriorToCurrentPoint={no_prior}",
            self.live[k].id
        );
        self.check(F::DoStep, Some(k), st, status, allowed, &what)?;
        if status == ffi::OK {
            let m = &mut self.live[k].model;
            m.time = t + h;
            if h >= HUGE_STEP {
                m.tainted = true;
            }
            self.outputs_finite(k, &what)?;
        } else if status == ffi::ERROR && !refusal {
            self.live[k].model.st = St::Error;
        }
        if status != ffi::OK {
            self.probe(k)?;
        }
        self.check_time(k)
    }

    /// After a successful step every Real output must be finite.
    fn outputs_finite(&mut self, k: usize, step: &str) -> Check {
        let api = self.fmu.api;
        let outs: Vec<(u32, String)> = self
            .md
            .vars
            .iter()
            .filter(|v| v.ty == Ty::Real && v.causality == Causality::Output)
            .map(|v| (v.vr, v.name.clone()))
            .collect();
        if outs.is_empty() {
            return Ok(());
        }
        let vrs: Vec<u32> = outs.iter().map(|o| o.0).collect();
        let mut got = vec![0f64; vrs.len()];
        let c = self.live[k].c;
        let st = self.live[k].model.st;
        // SAFETY: arrays of vrs.len() elements.
        let status =
            watched(|| unsafe { (api.get_real)(c, vrs.as_ptr(), vrs.len(), got.as_mut_ptr()) });
        self.check(
            F::GetReal,
            Some(k),
            st,
            status,
            Allowed::OK,
            "all Real outputs after a successful step",
        )?;
        if let Some(j) = got.iter().position(|x| !x.is_finite()) {
            let inputs: Vec<String> = self
                .md
                .vars
                .iter()
                .enumerate()
                .filter(|(_, v)| v.causality == Causality::Input)
                .map(|(i, v)| format!("{}={:e}", v.name, self.live[k].model.values[i]))
                .collect();
            return Err(self.fail(
                "fmi2DoStep: OK with non-finite outputs".into(),
                format!(
                    "after fmi2DoStep({step}) returned OK, output '{}' is {} (inputs: {})",
                    outs[j].1,
                    got[j],
                    inputs.join(", ")
                ),
            ));
        }
        Ok(())
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)` must be the oracle's time when answered.
    fn check_time(&mut self, k: usize) -> Check {
        let st = self.live[k].model.st;
        if cell_in(self.live[k].model.me, F::GetRealStatus, st) == Cell::No {
            return Ok(());
        }
        let api = self.fmu.api;
        let c = self.live[k].c;
        let mut t = f64::NAN;
        // SAFETY: valid out pointer.
        let status =
            watched(|| unsafe { (api.get_real_status)(c, ffi::LAST_SUCCESSFUL_TIME, &mut t) });
        let allowed = Allowed::OK.or(Allowed::DISCARD);
        self.check(
            F::GetRealStatus,
            Some(k),
            st,
            status,
            allowed,
            "fmi2LastSuccessfulTime (time probe)",
        )?;
        let want = self.live[k].model.time;
        if status == ffi::OK && t != want {
            return Err(self.fail(
                format!("fmi2GetRealStatus in {st:?}: wrong time"),
                format!("fmi2LastSuccessfulTime is {t:e}, the oracle's time is {want:e}"),
            ));
        }
        Ok(())
    }

    fn status_query(&mut self, k: usize, which: u8, kind: c_int, null_out: bool) -> Check {
        let api = self.fmu.api;
        let st = self.live[k].model.st;
        let c = self.live[k].c;
        let mut s_out: Status = -7;
        let mut r_out = f64::NAN;
        let mut i_out: c_int = -7;
        let mut str_out: Str = ptr::null();
        let (f, status, meaningful) = match which % 5 {
            0 => (
                F::GetStatus,
                // SAFETY: valid or NULL out pointer.
                watched(|| unsafe {
                    (api.get_status)(
                        c,
                        kind,
                        if null_out {
                            ptr::null_mut()
                        } else {
                            &mut s_out
                        },
                    )
                }),
                kind == ffi::DO_STEP_STATUS || kind == ffi::PENDING_STATUS,
            ),
            1 => (
                F::GetRealStatus,
                // SAFETY: as above.
                watched(|| unsafe {
                    (api.get_real_status)(
                        c,
                        kind,
                        if null_out {
                            ptr::null_mut()
                        } else {
                            &mut r_out
                        },
                    )
                }),
                kind == ffi::LAST_SUCCESSFUL_TIME,
            ),
            2 => (
                F::GetIntegerStatus,
                // SAFETY: as above.
                watched(|| unsafe {
                    (api.get_integer_status)(
                        c,
                        kind,
                        if null_out {
                            ptr::null_mut()
                        } else {
                            &mut i_out
                        },
                    )
                }),
                false,
            ),
            3 => (
                F::GetBooleanStatus,
                // SAFETY: as above.
                watched(|| unsafe {
                    (api.get_boolean_status)(
                        c,
                        kind,
                        if null_out {
                            ptr::null_mut()
                        } else {
                            &mut i_out
                        },
                    )
                }),
                kind == ffi::TERMINATED,
            ),
            _ => (
                F::GetStringStatus,
                // SAFETY: as above.
                watched(|| unsafe {
                    (api.get_string_status)(
                        c,
                        kind,
                        if null_out {
                            ptr::null_mut()
                        } else {
                            &mut str_out
                        },
                    )
                }),
                kind == ffi::PENDING_STATUS,
            ),
        };
        let allowed = if cell_in(self.live[k].model.me, f, st) == Cell::No {
            Allowed::ERROR
        } else if meaningful && !null_out {
            Allowed::OK.or(Allowed::DISCARD)
        } else {
            Allowed::DISCARD.or(Allowed::ERROR)
        };
        let what = format!(
            "inst{}, kind {kind}{}",
            self.live[k].id,
            if null_out { ", value=NULL" } else { "" }
        );
        self.check(f, Some(k), st, status, allowed, &what)?;
        if status == ffi::OK {
            let want = self.live[k].model.time;
            let bad = match f {
                F::GetRealStatus => {
                    (r_out != want).then(|| format!("time {r_out:e}, oracle {want:e}"))
                }
                F::GetBooleanStatus => {
                    (i_out != 0 && i_out != 1).then(|| format!("boolean {i_out}"))
                }
                F::GetStatus => (!(0..=5).contains(&s_out)).then(|| format!("status {s_out}")),
                _ => None,
            };
            if let Some(bad) = bad {
                return Err(self.fail(
                    format!("{} in {st:?}: bad value", f.name()),
                    format!("{}: {bad}", f.name()),
                ));
            }
        }
        self.probe(k)
    }

    fn hostile(&mut self, h: Hostile) -> Check {
        if let Hostile::HandleAsPointer { i, slot, which }
        | Hostile::PointerAsHandle { i, slot, which } = h
        {
            return self.own_handle_misuse(h, i, slot, which);
        }
        if self.foreign.is_empty() {
            return Ok(());
        }
        let api = self.fmu.api;
        match h {
            Hostile::HandleAsPointer { .. } | Hostile::PointerAsHandle { .. } => Ok(()),
            Hostile::ForeignComponent(which) => {
                let fc = self.foreign[which as usize % self.foreign.len()].component;
                if which as usize % NULL_COMPONENT_CALLS == 1 {
                    // fmi2FreeInstance of a foreign component: never (it would free it).
                    return Ok(());
                }
                let (f, status) = call_component_fn(&api, fc, which);
                self.check(
                    f,
                    None,
                    St::Instantiated,
                    status,
                    Allowed::ERROR,
                    "another FMU's component",
                )
            }
            Hostile::ForeignStateSet(j) | Hostile::ForeignStateFree(j) => {
                let Some(k) = self.pick(j) else {
                    return Ok(());
                };
                let st = self.live[k].model.st;
                let c = self.live[k].c;
                let foreign = &self.foreign[j as usize % self.foreign.len()];
                let mut fs = foreign.state.get();
                if fs.is_null() {
                    return Ok(());
                }
                let (f, status) = if matches!(h, Hostile::ForeignStateSet(_)) {
                    // SAFETY: a live state of another FMU (the point of the test).
                    (
                        F::SetFmuState,
                        watched(|| unsafe { (api.set_fmu_state)(c, fs) }),
                    )
                } else {
                    // SAFETY: as above; the FMU must refuse it.
                    (
                        F::FreeFmuState,
                        watched(|| unsafe { (api.free_fmu_state)(c, &mut fs) }),
                    )
                };
                if f == F::FreeFmuState && status == ffi::OK {
                    // The FMU under test freed another FMU's state: never use it again.
                    foreign.state.set(ptr::null_mut());
                }
                self.check(
                    f,
                    Some(k),
                    st,
                    status,
                    Allowed::ERROR,
                    "another FMU's FMU state",
                )?;
                self.probe(k)
            }
        }
    }

    /// A live state handle of this FMU passed with one level of indirection too few or too
    /// many: refused with fmi2Error, the state unchanged and still usable; except
    /// fmi2FreeFMUstate with a bare handle of the instance it is called on (fmusim 0.0.39's
    /// call), which frees that state and returns fmi2Warning.
    fn own_handle_misuse(&mut self, h: Hostile, i: u8, slot: u8, which: u8) -> Check {
        let Some(k) = self.pick(i) else {
            return Ok(());
        };
        let slot = slot as usize % self.slots.len();
        let Some((p, creator)) = self.slots[slot].as_ref().map(|s| (s.ptr, s.creator)) else {
            return Ok(());
        };
        let api = self.fmu.api;
        let st = self.live[k].model.st;
        let c = self.live[k].c;
        // fmi2FreeFMUstate(c, handle) where it may be called frees a state of this instance
        // with fmi2Warning (it owns the states it made or last reused); another instance's
        // state is refused (EITHER: ownership moves with reuse, which the model tracks).
        let free_allowed = if cell_in(self.live[k].model.me, F::FreeFmuState, st) == Cell::No
            || !self.md.can_get_set_state
        {
            Allowed::ERROR
        } else if creator == self.live[k].id {
            Allowed::WARNING
        } else {
            Allowed::ERROR.or(Allowed::WARNING)
        };
        let (f, status, what) = match (h, which % 3) {
            (Hostile::HandleAsPointer { .. }, 0) => (
                F::FreeFmuState,
                // SAFETY: the point of the test: a handle where FMUstate* is expected.
                watched(|| unsafe { (api.free_fmu_state)(c, p as *mut FmuState) }),
                "a state handle as FMUstate*",
            ),
            (Hostile::HandleAsPointer { .. }, 1) => (
                F::GetFmuState,
                // SAFETY: as above.
                watched(|| unsafe { (api.get_fmu_state)(c, p as *mut FmuState) }),
                "a state handle as FMUstate*",
            ),
            (Hostile::HandleAsPointer { .. }, _) => {
                let bytes = [0u8; 16];
                (
                    F::DeSerializeFmuState,
                    // SAFETY: as above.
                    watched(|| unsafe {
                        (api.de_serialize_fmu_state)(
                            c,
                            bytes.as_ptr().cast(),
                            bytes.len(),
                            p as *mut FmuState,
                        )
                    }),
                    "a state handle as FMUstate*",
                )
            }
            (_, 0) => {
                let mut handle = p;
                let pp = &mut handle as *mut FmuState as FmuState;
                (
                    F::SetFmuState,
                    // SAFETY: the point of the test: FMUstate* where the handle is expected.
                    watched(|| unsafe { (api.set_fmu_state)(c, pp) }),
                    "a pointer to a state handle as FMUstate",
                )
            }
            (_, 1) => {
                let mut handle = p;
                let pp = &mut handle as *mut FmuState as FmuState;
                let mut size = 0usize;
                (
                    F::SerializedFmuStateSize,
                    // SAFETY: as above.
                    watched(|| unsafe { (api.serialized_fmu_state_size)(c, pp, &mut size) }),
                    "a pointer to a state handle as FMUstate",
                )
            }
            _ => {
                let mut handle = p;
                let pp = &mut handle as *mut FmuState as FmuState;
                let mut out = [0u8; 64];
                (
                    F::SerializeFmuState,
                    // SAFETY: as above.
                    watched(|| unsafe {
                        (api.serialize_fmu_state)(c, pp, out.as_mut_ptr().cast(), out.len())
                    }),
                    "a pointer to a state handle as FMUstate",
                )
            }
        };
        let allowed = if f == F::FreeFmuState {
            free_allowed
        } else {
            Allowed::ERROR
        };
        self.check(f, Some(k), st, status, allowed, what)?;
        if f == F::FreeFmuState && status == ffi::WARNING {
            // Freed: the handle is gone.
            self.slots[slot] = None;
        }
        self.probe(k)
    }

    /// Frees every state and instance left (cleanup is checked for crashes and status).
    fn cleanup(&mut self) -> Check {
        let api = self.fmu.api;
        let mut temp: Option<Component> = None;
        for j in 0..self.slots.len() {
            let Some(s) = self.slots[j].take() else {
                continue;
            };
            let holder = self
                .live
                .iter()
                .filter(|l| l.model.st != St::Fatal)
                .max_by_key(|l| l.id == s.creator)
                .map(|l| l.c);
            let c = match holder.or(temp) {
                Some(c) => c,
                None => {
                    let inst = self.fmu.instantiate("cleanup", 0xC1EA);
                    let Some(inst) = inst else {
                        return Err(self.fail(
                            "cleanup: cannot instantiate".into(),
                            "cleanup instance failed".into(),
                        ));
                    };
                    let c = inst.c;
                    std::mem::forget(inst);
                    temp = Some(c);
                    c
                }
            };
            let mut p = s.ptr;
            // SAFETY: a live state of this FMU.
            let status = watched(|| unsafe { (api.free_fmu_state)(c, &mut p) });
            self.out.calls += 1;
            if status != ffi::OK {
                return Err(self.fail(
                    "cleanup: fmi2FreeFMUstate refused".into(),
                    format!(
                        "fmi2FreeFMUstate at cleanup returned {}",
                        ffi::status_name(status)
                    ),
                ));
            }
        }
        for l in self.live.drain(..) {
            // SAFETY: live component, not used afterwards.
            watched(|| unsafe { (api.free_instance)(l.c) });
            self.out.calls += 1;
        }
        if let Some(c) = temp {
            // SAFETY: as above.
            watched(|| unsafe { (api.free_instance)(c) });
        }
        BLOB_SNAPS.with(|b| b.borrow_mut().clear());
        logger::clear();
        Ok(())
    }
}

/// Harness self-test: with `FMI_FUZZ_SELFTEST=crash:SEED:ACTION` (or `hang:...`) the run
/// aborts (or stalls inside a watched call) when it reaches that action of that sequence, so
/// the tests can check that crashes and hangs are caught, attributed and shrunk.
fn selftest(seed: u64, action: usize) {
    static HOOK: OnceLock<Option<(bool, u64, usize)>> = OnceLock::new();
    let hook = HOOK.get_or_init(|| {
        let v = std::env::var("FMI_FUZZ_SELFTEST").ok()?;
        let mut p = v.split(':');
        let crash = p.next()? == "crash";
        Some((crash, p.next()?.parse().ok()?, p.next()?.parse().ok()?))
    });
    if let Some((crash, s, a)) = *hook {
        if s == seed && a == action {
            if crash {
                std::process::abort();
            }
            watched(|| loop {
                std::thread::sleep(std::time::Duration::from_millis(100));
            });
        }
    }
}

thread_local! {
    /// Oracle snapshots of the blobs of the running sequence (by blob index).
    static BLOB_SNAPS: std::cell::RefCell<Vec<Option<InstModel>>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// Calls component function number `which` with component `c` and harmless other arguments
/// (NULL arrays with n = 0, valid scalars).
fn call_component_fn(api: &crate::fmu::Api, c: Component, which: u8) -> (F, Status) {
    let mut st: FmuState = ptr::null_mut();
    let mut size = 0usize;
    let mut r = 0f64;
    let mut i: c_int = 0;
    let mut s: Status = 0;
    let mut text: Str = ptr::null();
    // SAFETY: every array argument is NULL with n = 0 or a valid scalar pointer.
    watched(|| unsafe {
        match which as usize % NULL_COMPONENT_CALLS {
            0 => (
                F::SetDebugLogging,
                (api.set_debug_logging)(c, 1, 0, ptr::null()),
            ),
            1 => {
                (api.free_instance)(c);
                (F::FreeInstance, ffi::OK)
            }
            2 => (
                F::SetupExperiment,
                (api.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0),
            ),
            3 => (
                F::EnterInitializationMode,
                (api.enter_initialization_mode)(c),
            ),
            4 => (F::ExitInitializationMode, (api.exit_initialization_mode)(c)),
            5 => (F::Terminate, (api.terminate)(c)),
            6 => (F::Reset, (api.reset)(c)),
            7 => (
                F::GetReal,
                (api.get_real)(c, ptr::null(), 0, ptr::null_mut()),
            ),
            8 => (
                F::GetInteger,
                (api.get_integer)(c, ptr::null(), 0, ptr::null_mut()),
            ),
            9 => (
                F::GetBoolean,
                (api.get_boolean)(c, ptr::null(), 0, ptr::null_mut()),
            ),
            10 => (
                F::GetString,
                (api.get_string)(c, ptr::null(), 0, ptr::null_mut()),
            ),
            11 => (F::SetReal, (api.set_real)(c, ptr::null(), 0, ptr::null())),
            12 => (
                F::SetInteger,
                (api.set_integer)(c, ptr::null(), 0, ptr::null()),
            ),
            13 => (
                F::SetBoolean,
                (api.set_boolean)(c, ptr::null(), 0, ptr::null()),
            ),
            14 => (
                F::SetString,
                (api.set_string)(c, ptr::null(), 0, ptr::null()),
            ),
            15 => (F::GetFmuState, (api.get_fmu_state)(c, &mut st)),
            16 => (F::SetFmuState, (api.set_fmu_state)(c, ptr::null_mut())),
            17 => (F::FreeFmuState, (api.free_fmu_state)(c, &mut st)),
            18 => (
                F::SerializedFmuStateSize,
                (api.serialized_fmu_state_size)(c, ptr::null_mut(), &mut size),
            ),
            19 => (
                F::DeSerializeFmuState,
                (api.de_serialize_fmu_state)(c, ptr::null(), 0, &mut st),
            ),
            20 => (F::DoStep, (api.do_step)(c, 0.0, 1e-3, 1)),
            21 => (F::CancelStep, (api.cancel_step)(c)),
            22 => (
                F::GetStatus,
                (api.get_status)(c, ffi::DO_STEP_STATUS, &mut s),
            ),
            23 => (
                F::GetRealStatus,
                (api.get_real_status)(c, ffi::LAST_SUCCESSFUL_TIME, &mut r),
            ),
            24 => (
                F::GetBooleanStatus,
                (api.get_boolean_status)(c, ffi::TERMINATED, &mut i),
            ),
            _ => (
                F::GetStringStatus,
                (api.get_string_status)(c, ffi::PENDING_STATUS, &mut text),
            ),
        }
    })
}

/// Human-readable dump of a sequence's actions (for reports).
pub fn describe_actions(actions: &[Action], keep: Option<&[bool]>) -> String {
    let mut s = String::new();
    for (k, a) in actions.iter().enumerate() {
        if keep.is_some_and(|m| !m.get(k).copied().unwrap_or(true)) {
            continue;
        }
        let _ = writeln!(s, "  #{k:<3} {a:?}");
    }
    s
}
