//! The oracle: an independent model of the FMI 2.0 Co-Simulation and Model Exchange calling
//! sequences.
//!
//! Model Exchange: [`ME_TABLE`] (FMI 2.0.5 section 3.2.3) over [`ME_STATES`]; an
//! [`InstModel`] records its interface (`me`) and [`InstModel::cell`] picks the table.
//!
//! [`TABLE`] is the standard's table "calling sequence of Co-Simulation C functions"
//! (FMI 2.0.4, section 4.2.4), transcribed row by row: for each function and each of the
//! standard's states, `x` (allowed), `.` (not allowed) or the number of the footnote that
//! restricts it. The footnotes are encoded in [`set_allowed_by_footnote`] and
//! [`get_allowed_by_footnote`]. On top of the table, [`InstModel`] tracks what an instance holds
//! (state, time, stop time, the value of every settable variable) and the project's documented
//! refusal policy:
//!
//! - a refused call (argument or sequence error) returns `fmi2Error` with a logged message and
//!   changes nothing;
//! - a failing model step returns `fmi2Error` and moves to the standard's `error` state;
//! - a caught panic returns `fmi2Fatal`; only `fmi2FreeInstance` is allowed afterwards (the
//!   oracle never allows `fmi2Fatal`: a panic in a model is a bug);
//! - values must be finite and within the `min`/`max` of modelDescription.xml.
//!
//! Where the standard leaves a choice to the FMU (e.g. an unknown log category, a
//! serialization buffer larger than needed, reading a parameter in initialization mode) the
//! oracle allows both `fmi2OK` and `fmi2Error` and follows what the FMU answered.

use crate::ffi::{self, F};
use crate::md::{Causality, Initial, ModelDescription, Ty, Var, Variability};

/// The states of the standard's Co-Simulation state machine. `StepInProgress`,
/// `StepFailed` and `StepCanceled` are unreachable for FMUs whose `fmi2DoStep` never returns
/// `fmi2Pending` or `fmi2Discard`, but kept so the table reads like the standard's.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[allow(missing_docs)]
pub enum St {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
    /// Model Exchange: event mode.
    EventMode,
    /// Model Exchange: continuous-time mode.
    ContinuousTimeMode,
}

impl St {
    /// All states, in table column order.
    pub const ALL: [St; 9] = [
        St::Instantiated,
        St::InitializationMode,
        St::StepComplete,
        St::StepInProgress,
        St::StepFailed,
        St::StepCanceled,
        St::Terminated,
        St::Error,
        St::Fatal,
    ];
}

/// The standard's table: columns instantiated, initializationMode, stepComplete,
/// stepInProgress, stepFailed, stepCanceled, terminated, error, fatal.
pub const TABLE: [(F, &str); 33] = [
    (F::GetTypesPlatform, "xxxxxxxxx"),
    (F::GetVersion, "xxxxxxxxx"),
    (F::SetDebugLogging, "xxxxxxxx."),
    (F::FreeInstance, "xxx.xxxx."),
    (F::SetupExperiment, "x........"),
    (F::EnterInitializationMode, "x........"),
    (F::ExitInitializationMode, ".x......."),
    (F::Terminate, "..x.xx..."),
    (F::Reset, "xxx.xxxx."),
    (F::GetReal, ".2x877x7."),
    (F::GetInteger, ".2x877x7."),
    (F::GetBoolean, ".2x877x7."),
    (F::GetString, ".2x877x7."),
    (F::SetReal, "136......"),
    (F::SetInteger, "136......"),
    (F::SetBoolean, "136......"),
    (F::SetString, "136......"),
    (F::GetFmuState, "xxx.xxxx."),
    (F::SetFmuState, "xxx.xxxx."),
    (F::FreeFmuState, "xxx.xxxx."),
    (F::SerializedFmuStateSize, "xxx.xxxx."),
    (F::SerializeFmuState, "xxx.xxxx."),
    (F::DeSerializeFmuState, "xxx.xxxx."),
    (F::GetDirectionalDerivative, ".xx.xxxx."),
    (F::SetRealInputDerivatives, "xxx......"),
    (F::GetRealOutputDerivatives, "..x.xxxx."),
    (F::DoStep, "..x......"),
    (F::CancelStep, "...x....."),
    (F::GetStatus, "..xxx.x.."),
    (F::GetRealStatus, "..xxx.x.."),
    (F::GetIntegerStatus, "..xxx.x.."),
    (F::GetBooleanStatus, "..xxx.x.."),
    (F::GetStringStatus, "..xxx.x.."),
];

/// The Model Exchange states, in the column order of [`ME_TABLE`].
pub const ME_STATES: [St; 7] = [
    St::Instantiated,
    St::InitializationMode,
    St::EventMode,
    St::ContinuousTimeMode,
    St::Terminated,
    St::Error,
    St::Fatal,
];

/// The standard's table "calling sequence of Model Exchange C functions" (FMI 2.0.5,
/// section 3.2.3), transcribed row by row: columns instantiated, initializationMode,
/// eventMode, continuousTimeMode, terminated, error, fatal. Footnotes: 1 and 3 as in
/// [`TABLE`]; 2 outputs, states and derivatives readable in initialization mode; 4 (event
/// mode) inputs and tunable parameters; 5 (continuous-time mode) continuous inputs only;
/// 7 allowed in error, values for debugging only.
pub const ME_TABLE: [(F, &str); 34] = [
    (F::GetTypesPlatform, "xxxxxxx"),
    (F::GetVersion, "xxxxxxx"),
    (F::SetDebugLogging, "xxxxxx."),
    (F::FreeInstance, "xxxxxx."),
    (F::SetupExperiment, "x......"),
    (F::EnterInitializationMode, "x......"),
    (F::ExitInitializationMode, ".x....."),
    (F::Terminate, "..xx..."),
    (F::Reset, "xxxxxx."),
    (F::GetReal, ".2xxx7."),
    (F::GetInteger, ".2xxx7."),
    (F::GetBoolean, ".2xxx7."),
    (F::GetString, ".2xxx7."),
    (F::SetReal, "1345..."),
    (F::SetInteger, "134...."),
    (F::SetBoolean, "134...."),
    (F::SetString, "134...."),
    (F::GetFmuState, "xxxxx7."),
    (F::SetFmuState, "xxxxxx."),
    (F::FreeFmuState, "xxxxxx."),
    (F::SerializedFmuStateSize, "xxxxxx."),
    (F::SerializeFmuState, "xxxxx7."),
    (F::DeSerializeFmuState, "xxxxxx."),
    (F::GetDirectionalDerivative, ".xxxx7."),
    (F::EnterEventMode, "..xx..."),
    (F::NewDiscreteStates, "..x...."),
    (F::EnterContinuousTimeMode, "..x...."),
    (F::CompletedIntegratorStep, "...x..."),
    (F::SetTime, "..xx..."),
    (F::SetContinuousStates, "...x..."),
    (F::GetEventIndicators, ".xxxx7."),
    (F::GetContinuousStates, ".xxxx7."),
    (F::GetDerivatives, "..xxx7."),
    (F::GetNominalsOfContinuousStates, "x.xxx7."),
];

/// The [`ME_TABLE`] cell of `f` in state `st`; Co-Simulation-only functions (not in the
/// table) and Co-Simulation states are never allowed.
pub fn me_cell(f: F, st: St) -> Cell {
    let Some(col) = ME_STATES.iter().position(|s| *s == st) else {
        return Cell::No;
    };
    let Some((_, row)) = ME_TABLE.iter().find(|(g, _)| *g == f) else {
        return Cell::No;
    };
    match row.as_bytes()[col] {
        b'x' => Cell::Yes,
        b'.' => Cell::No,
        d => Cell::Note(d - b'0'),
    }
}

/// The cell of `f` in `st` for an instance of the given interface.
pub fn cell_in(me: bool, f: F, st: St) -> Cell {
    if me {
        me_cell(f, st)
    } else {
        cell(f, st)
    }
}

/// One cell of [`TABLE`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cell {
    /// Not allowed.
    No,
    /// Allowed.
    Yes,
    /// Allowed under footnote n.
    Note(u8),
}

/// The table cell of `f` in state `st` (`fmi2Instantiate` is only allowed at start).
pub fn cell(f: F, st: St) -> Cell {
    let Some((_, row)) = TABLE.iter().find(|(g, _)| *g == f) else {
        return Cell::No;
    };
    let Some(&c) = row.as_bytes().get(st as usize) else {
        return Cell::No;
    };
    match c {
        b'x' => Cell::Yes,
        b'.' => Cell::No,
        d => Cell::Note(d - b'0'),
    }
}

/// Footnotes 1, 3 and 6 of the table: may variable `v` be set in state `st`?
///
/// 1 (instantiated): variability != constant and initial exact or approx; inputs too (they
///   carry a start value and no `initial`; masters set them before initialisation, as FMI
///   2.0.2+ clarifies).
/// 3 (initializationMode): variability != constant and initial exact, or causality input.
/// 6 (stepComplete): causality input, or parameter with variability tunable.
pub fn set_allowed_by_footnote(v: &Var, st: St) -> bool {
    set_allowed_in(false, v, st)
}

/// [`set_allowed_by_footnote`] for either interface. Model Exchange adds footnote 4 (event
/// mode: inputs and tunable parameters) and 5 (continuous-time mode: continuous Real inputs).
pub fn set_allowed_in(me: bool, v: &Var, st: St) -> bool {
    let f = match v.ty.access() {
        Ty::Real => F::SetReal,
        _ => F::SetInteger,
    };
    match cell_in(me, f, st) {
        Cell::Note(4) => {
            v.causality == Causality::Input
                || (v.causality == Causality::Parameter && v.variability == Variability::Tunable)
        }
        Cell::Note(5) => {
            v.causality == Causality::Input && v.variability == Variability::Continuous
        }
        Cell::Note(1) => {
            v.causality == Causality::Input
                || (v.variability != Variability::Constant
                    && matches!(v.initial, Some(Initial::Exact) | Some(Initial::Approx)))
        }
        Cell::Note(3) => {
            v.causality == Causality::Input
                || (v.variability != Variability::Constant && v.initial == Some(Initial::Exact))
        }
        Cell::Note(6) => {
            v.causality == Causality::Input
                || (v.causality == Causality::Parameter && v.variability == Variability::Tunable)
        }
        Cell::Yes => true,
        _ => false,
    }
}

/// How a get of variable `v` in state `st` must be answered: `Some(true)` must be OK,
/// `Some(false)` must be refused, `None` the FMU may choose.
///
/// 2 (initializationMode): outputs (and states/derivatives, none in CS) must be readable; the
///   standard's table does not list other variables, so an FMU may answer or refuse them.
/// 7/8 (failed/canceled/error): allowed, values for debugging only.
pub fn get_allowed_by_footnote(v: &Var, st: St) -> Option<bool> {
    get_allowed_in(false, v, st)
}

/// [`get_allowed_by_footnote`] for either interface.
pub fn get_allowed_in(me: bool, v: &Var, st: St) -> Option<bool> {
    match cell_in(me, F::GetReal, st) {
        Cell::Yes | Cell::Note(7) | Cell::Note(8) => Some(true),
        Cell::Note(2) => (v.causality == Causality::Output).then_some(true),
        _ => Some(false),
    }
}

/// A set of statuses the oracle allows for one call.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Allowed(pub u8);

impl Allowed {
    /// Only `fmi2OK`.
    pub const OK: Allowed = Allowed(1 << ffi::OK);
    /// Only `fmi2Error`.
    pub const ERROR: Allowed = Allowed(1 << ffi::ERROR);
    /// `fmi2OK` or `fmi2Error`.
    pub const EITHER: Allowed = Allowed(1 << ffi::OK | 1 << ffi::ERROR);
    /// Only `fmi2Discard`.
    pub const DISCARD: Allowed = Allowed(1 << ffi::DISCARD);
    /// Only `fmi2Warning`.
    pub const WARNING: Allowed = Allowed(1 << ffi::WARNING);

    /// Whether `status` is in the set.
    pub fn contains(self, status: ffi::Status) -> bool {
        (0..8).contains(&status) && self.0 & (1 << status) != 0
    }

    /// Union.
    pub fn or(self, other: Allowed) -> Allowed {
        Allowed(self.0 | other.0)
    }

    /// `{OK, Error}`-style text.
    pub fn describe(self) -> String {
        let names: Vec<String> = (0..6)
            .filter(|s| self.0 & (1 << s) != 0)
            .map(ffi::status_name)
            .collect();
        format!("{{{}}}", names.join(", "))
    }
}

/// Values at or beyond this magnitude may legitimately make a linear model's state overflow.
pub const HUGE: f64 = 1e30;

/// Step sizes beyond this may legitimately make a model step fail (exp(A h) of a huge h).
pub const HUGE_STEP: f64 = 1e3;

/// The oracle's view of one instance.
#[derive(Clone, Debug)]
pub struct InstModel {
    /// Instantiated as `fmi2ModelExchange` (else `fmi2CoSimulation`).
    pub me: bool,
    /// The state.
    pub st: St,
    /// The communication time.
    pub time: f64,
    /// `stopTime` of `fmi2SetupExperiment`, if defined.
    pub stop: Option<f64>,
    /// Current value of every variable, by index into `md.vars` (only settable variables are
    /// tracked exactly; others hold their start value or NaN).
    pub values: Vec<f64>,
    /// A parameter differs from its start value: building the model may fail.
    pub params_changed: bool,
    /// A huge input, parameter or step was accepted: a model step may fail.
    pub tainted: bool,
}

impl InstModel {
    /// The model after `fmi2Instantiate` or `fmi2Reset`.
    pub fn new(md: &ModelDescription) -> Self {
        Self::new_in(md, false)
    }

    /// The model after `fmi2Instantiate` or `fmi2Reset` of the given interface.
    pub fn new_in(md: &ModelDescription, me: bool) -> Self {
        InstModel {
            me,
            st: St::Instantiated,
            time: 0.0,
            stop: None,
            values: md
                .vars
                .iter()
                .map(|v| v.start.unwrap_or(f64::NAN))
                .collect(),
            params_changed: false,
            tainted: false,
        }
    }

    /// Whether a value is acceptable for `v` (finite, within min/max, enumeration items,
    /// integral for Integer types).
    pub fn value_ok(v: &Var, value: f64) -> bool {
        value.is_finite()
            && v.min.is_none_or(|m| value >= m)
            && v.max.is_none_or(|m| value <= m)
            && (v.ty.access() != Ty::Integer || value.fract() == 0.0)
    }

    /// Expected statuses of `fmi2Set<ty>(vrs, values)` (`None`: NULL array with n > 0).
    pub fn expect_set(
        &self,
        md: &ModelDescription,
        ty: Ty,
        vrs: Option<&[u32]>,
        values: Option<&[f64]>,
        n: usize,
    ) -> Allowed {
        let f = if ty == Ty::Real {
            F::SetReal
        } else {
            F::SetInteger
        };
        if self.cell(f) == Cell::No {
            return Allowed::ERROR;
        }
        if n == 0 {
            return Allowed::OK;
        }
        let (Some(vrs), Some(values)) = (vrs, values) else {
            return Allowed::ERROR;
        };
        for (&vr, &value) in vrs.iter().zip(values) {
            let Some(v) = md.var(vr, ty) else {
                return Allowed::ERROR;
            };
            if ty == Ty::String || !set_allowed_in(self.me, v, self.st) {
                return Allowed::ERROR;
            }
            if !Self::value_ok(v, value) {
                return Allowed::ERROR;
            }
        }
        Allowed::OK
    }

    /// Applies an accepted set.
    pub fn apply_set(&mut self, md: &ModelDescription, ty: Ty, vrs: &[u32], values: &[f64]) {
        for (&vr, &value) in vrs.iter().zip(values) {
            if let Some(i) = md
                .vars
                .iter()
                .position(|v| v.vr == vr && v.ty.access() == ty)
            {
                let v = &md.vars[i];
                if v.causality == Causality::Parameter && Some(value) != v.start {
                    self.params_changed = true;
                }
                if value.abs() >= HUGE {
                    self.tainted = true;
                }
                self.values[i] = value;
            }
        }
    }

    /// Expected statuses of `fmi2Get<ty>(vrs)`.
    pub fn expect_get(
        &self,
        md: &ModelDescription,
        ty: Ty,
        vrs: Option<&[u32]>,
        out_null: bool,
        n: usize,
    ) -> Allowed {
        if self.cell(F::GetReal) == Cell::No {
            return Allowed::ERROR;
        }
        if n == 0 {
            return Allowed::OK;
        }
        let Some(vrs) = vrs else {
            return Allowed::ERROR;
        };
        if out_null {
            return Allowed::ERROR;
        }
        let mut allowed = Allowed::OK;
        for &vr in vrs {
            let Some(v) = md.var(vr, ty) else {
                return Allowed::ERROR;
            };
            if ty == Ty::String {
                return Allowed::ERROR;
            }
            match get_allowed_in(self.me, v, self.st) {
                Some(true) => {}
                Some(false) => return Allowed::ERROR,
                None => allowed = Allowed::EITHER,
            }
            // Reading a calculated variable in initialization mode builds the model from the
            // parameters set so far, which may be refused.
            if self.st == St::InitializationMode
                && v.initial == Some(Initial::Calculated)
                && self.params_changed
            {
                allowed = Allowed::EITHER;
            }
        }
        allowed
    }

    /// Expected statuses of `fmi2DoStep(t, h)`. The bool says whether an `fmi2Error` is a
    /// refusal (state unchanged) rather than a failed step.
    pub fn expect_do_step(&self, t: f64, h: f64) -> (Allowed, bool) {
        if self.st != St::StepComplete {
            return (Allowed::ERROR, true);
        }
        let tolerance = 1e-9 * self.time.abs().max(1.0);
        if !h.is_finite() || h <= 0.0 || !t.is_finite() || (t - self.time).abs() > tolerance {
            return (Allowed::ERROR, true);
        }
        let end = t + h;
        if !end.is_finite() {
            return (Allowed::ERROR, true);
        }
        if let Some(stop) = self.stop {
            if end > stop + 1e-9 * stop.abs().max(1.0) {
                return (Allowed::ERROR, true);
            }
        }
        if self.tainted || h >= HUGE_STEP {
            (Allowed::EITHER, false)
        } else {
            (Allowed::OK, false)
        }
    }

    /// The table cell of `f` in the current state, for this instance's interface.
    pub fn cell(&self, f: F) -> Cell {
        cell_in(self.me, f, self.st)
    }

    /// Expected statuses of an ME vector call (`fmi2SetContinuousStates`, `fmi2Get
    /// Derivatives`, `fmi2GetEventIndicators`, `fmi2GetContinuousStates`,
    /// `fmi2GetNominalsOfContinuousStates`) with `n` elements, `null` for a NULL array and
    /// `finite` whether every value passed in is finite. The expected size is nx, or nz for
    /// the event indicators; a wrong size, a NULL array or a non-finite state is refused.
    pub fn expect_vector(
        &self,
        md: &ModelDescription,
        f: F,
        n: usize,
        null: bool,
        finite: bool,
    ) -> Allowed {
        if self.cell(f) == Cell::No {
            return Allowed::ERROR;
        }
        let want = if f == F::GetEventIndicators {
            md.event_indicators
        } else {
            md.states
        };
        if n != want || (null && n > 0) || !finite {
            return Allowed::ERROR;
        }
        // Reading the states in initialization mode builds the model from the parameters set
        // so far, which may be refused.
        if (self.tainted && f != F::SetContinuousStates)
            || (self.st == St::InitializationMode && self.params_changed)
        {
            return Allowed::EITHER;
        }
        Allowed::OK
    }

    /// Expected statuses of `fmi2SetTime(t)`. FMI 2.0 (section 3.2.1) only says the time
    /// instant is set; it does not forbid a time before the previous one (an integrator
    /// repeating a rejected step sets it back), so any finite time in event or
    /// continuous-time mode is accepted, a non-finite one refused.
    pub fn expect_set_time(&self, t: f64) -> Allowed {
        if self.cell(F::SetTime) == Cell::No || !t.is_finite() {
            Allowed::ERROR
        } else {
            Allowed::OK
        }
    }

    /// Expected statuses of the mode changes `fmi2EnterEventMode`, `fmi2NewDiscreteStates`,
    /// `fmi2EnterContinuousTimeMode` and `fmi2CompletedIntegratorStep` (`null`: a NULL
    /// output pointer), and the state after an `fmi2OK`.
    pub fn expect_mode(&self, f: F, null: bool) -> (Allowed, St) {
        if self.cell(f) == Cell::No || null {
            return (Allowed::ERROR, self.st);
        }
        let next = match f {
            F::EnterEventMode | F::NewDiscreteStates => St::EventMode,
            F::EnterContinuousTimeMode | F::CompletedIntegratorStep => St::ContinuousTimeMode,
            _ => self.st,
        };
        let allowed = if self.tainted {
            Allowed::EITHER
        } else {
            Allowed::OK
        };
        (allowed, next)
    }

    /// Whether a settable variable's value is tracked exactly (for the "nothing changed"
    /// probes): parameters and inputs.
    pub fn tracked(v: &Var) -> bool {
        matches!(v.causality, Causality::Parameter | Causality::Input)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_shape() {
        for (f, row) in TABLE {
            assert_eq!(row.len(), 9, "{f:?}");
        }
        assert_eq!(cell(F::DoStep, St::StepComplete), Cell::Yes);
        assert_eq!(cell(F::DoStep, St::Error), Cell::No);
        assert_eq!(cell(F::Terminate, St::Error), Cell::No);
        assert_eq!(cell(F::Reset, St::Error), Cell::Yes);
        assert_eq!(cell(F::GetReal, St::InitializationMode), Cell::Note(2));
        assert_eq!(cell(F::Instantiate, St::Instantiated), Cell::No);
        assert!(Allowed::EITHER.contains(ffi::OK) && !Allowed::OK.contains(ffi::ERROR));
        for (f, row) in ME_TABLE {
            assert_eq!(row.len(), ME_STATES.len(), "{f:?}");
        }
        assert_eq!(me_cell(F::DoStep, St::EventMode), Cell::No);
        assert_eq!(me_cell(F::SetReal, St::ContinuousTimeMode), Cell::Note(5));
        assert_eq!(me_cell(F::SetInteger, St::ContinuousTimeMode), Cell::No);
        assert_eq!(
            me_cell(F::NewDiscreteStates, St::ContinuousTimeMode),
            Cell::No
        );
        assert_eq!(
            me_cell(F::CompletedIntegratorStep, St::ContinuousTimeMode),
            Cell::Yes
        );
        assert_eq!(me_cell(F::GetReal, St::StepComplete), Cell::No);
        assert_eq!(cell(F::SetTime, St::StepComplete), Cell::No);
    }
}
