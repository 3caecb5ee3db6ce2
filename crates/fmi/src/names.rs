//! The names a message uses, per standard: every message is written with the names of the
//! standard the caller called (its functions, argument names and states, as in
//! fmi2Functions.h / fmi3Functions.h), chosen where the message is made.

use crate::machine::State;

/// The C API an instance was made through (fixed for its life).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Api {
    /// FMI 2.0 (`fmi2Instantiate`).
    Fmi2,
    /// FMI 3.0 (`fmi3InstantiateCoSimulation`, `fmi3InstantiateModelExchange`).
    Fmi3,
}

/// Function, argument and state names of one standard that the shared layer puts in its
/// messages.
#[derive(Debug)]
pub struct Names {
    /// Where the interface (CS or ME) was chosen.
    pub instantiate_type: &'static str,
    /// The only function allowed after a fatal error.
    pub free_instance: &'static str,
    /// Enters event mode (ME).
    pub enter_event_mode: &'static str,
    /// Ends initialization (where fixed parameters stop being settable).
    pub exit_initialization_mode: &'static str,
    /// Back to the start values.
    pub reset: &'static str,
    /// The function that sets `startTime` and `stopTime`.
    pub setup_experiment: &'static str,
    /// `...SetDebugLogging`.
    pub set_debug_logging: &'static str,
    /// `...DoStep`.
    pub do_step: &'static str,
    /// `...SetFMUstate` / `...SetFMUState`.
    pub set_fmu_state: &'static str,
    /// `...SerializedFMUstateSize` / `...SerializedFMUStateSize`.
    pub serialized_size: &'static str,
    /// `...SetTime` (ME).
    pub set_time: &'static str,
    /// `...SetContinuousStates` (ME).
    pub set_continuous_states: &'static str,
    /// `...GetContinuousStates` (ME).
    pub get_continuous_states: &'static str,
    /// The state-derivative getter (ME).
    pub get_derivatives: &'static str,
    /// `...GetNominalsOfContinuousStates` (ME).
    pub get_nominals: &'static str,
    /// `...GetEventIndicators` (ME).
    pub get_event_indicators: &'static str,
    /// The FMU-state argument (`FMUstate` / `FMUState`).
    pub fmu_state: &'static str,
    /// The FMU-state C type.
    pub fmu_state_type: &'static str,
    /// The value-reference array argument of the typed getters and setters.
    pub value_references: &'static str,
    /// The value array argument of the typed getters and setters.
    pub values: &'static str,
    /// The length argument of the continuous-state arrays.
    pub n_states: &'static str,
    /// The length argument of the event-indicator array.
    pub n_event_indicators: &'static str,
    /// The name of [`State::StepComplete`] (FMI 3.0: Step Mode).
    pub step_state: &'static str,
}

/// FMI 2.0.
pub const FMI2: Names = Names {
    instantiate_type: "fmuType in fmi2Instantiate",
    free_instance: "fmi2FreeInstance",
    enter_event_mode: "fmi2EnterEventMode",
    exit_initialization_mode: "fmi2ExitInitializationMode",
    reset: "fmi2Reset",
    setup_experiment: "fmi2SetupExperiment",
    set_debug_logging: "fmi2SetDebugLogging",
    do_step: "fmi2DoStep",
    set_fmu_state: "fmi2SetFMUstate",
    serialized_size: "fmi2SerializedFMUstateSize",
    set_time: "fmi2SetTime",
    set_continuous_states: "fmi2SetContinuousStates",
    get_continuous_states: "fmi2GetContinuousStates",
    get_derivatives: "fmi2GetDerivatives",
    get_nominals: "fmi2GetNominalsOfContinuousStates",
    get_event_indicators: "fmi2GetEventIndicators",
    fmu_state: "FMUstate",
    fmu_state_type: "fmi2FMUstate",
    value_references: "vr",
    values: "value",
    n_states: "nx",
    n_event_indicators: "ni",
    step_state: "StepComplete",
};

/// FMI 3.0.
pub const FMI3: Names = Names {
    instantiate_type: "fmi3InstantiateCoSimulation or fmi3InstantiateModelExchange",
    free_instance: "fmi3FreeInstance",
    enter_event_mode: "fmi3EnterEventMode",
    exit_initialization_mode: "fmi3ExitInitializationMode",
    reset: "fmi3Reset",
    setup_experiment: "fmi3EnterInitializationMode",
    set_debug_logging: "fmi3SetDebugLogging",
    do_step: "fmi3DoStep",
    set_fmu_state: "fmi3SetFMUState",
    serialized_size: "fmi3SerializedFMUStateSize",
    set_time: "fmi3SetTime",
    set_continuous_states: "fmi3SetContinuousStates",
    get_continuous_states: "fmi3GetContinuousStates",
    get_derivatives: "fmi3GetContinuousStateDerivatives",
    get_nominals: "fmi3GetNominalsOfContinuousStates",
    get_event_indicators: "fmi3GetEventIndicators",
    fmu_state: "FMUState",
    fmu_state_type: "fmi3FMUState",
    value_references: "valueReferences",
    values: "values",
    n_states: "nContinuousStates",
    n_event_indicators: "nEventIndicators",
    step_state: "StepMode",
};

impl Api {
    /// This standard's names.
    pub fn names(self) -> &'static Names {
        match self {
            Api::Fmi2 => &FMI2,
            Api::Fmi3 => &FMI3,
        }
    }
}

impl Names {
    /// The name of `state` in this standard.
    pub fn state(&self, state: State) -> &'static str {
        match state {
            State::StepComplete => self.step_state,
            other => other.name(),
        }
    }
}

/// The names of one directional or adjoint derivative function and its arguments.
#[derive(Debug)]
pub struct DerivativeCall {
    /// The function called.
    pub function: &'static str,
    /// The model-description attribute that declares it.
    pub capability: &'static str,
    /// `sensitivity = J^T seed` (adjoint) instead of `J seed`.
    pub adjoint: bool,
    /// The unknowns' value references.
    pub unknowns: &'static str,
    /// Their count.
    pub n_unknowns: &'static str,
    /// The knowns' value references.
    pub knowns: &'static str,
    /// Their count.
    pub n_knowns: &'static str,
    /// The seed vector.
    pub seed: &'static str,
    /// Its length.
    pub n_seed: &'static str,
    /// The result vector.
    pub sensitivity: &'static str,
    /// Its length.
    pub n_sensitivity: &'static str,
}

/// `fmi2GetDirectionalDerivative(c, vUnknown_ref, nUnknown, vKnown_ref, nKnown, dvKnown,
/// dvUnknown)`.
pub const FMI2_DIRECTIONAL: DerivativeCall = DerivativeCall {
    function: "fmi2GetDirectionalDerivative",
    capability: "providesDirectionalDerivative",
    adjoint: false,
    unknowns: "vUnknown_ref",
    n_unknowns: "nUnknown",
    knowns: "vKnown_ref",
    n_knowns: "nKnown",
    seed: "dvKnown",
    n_seed: "nKnown",
    sensitivity: "dvUnknown",
    n_sensitivity: "nUnknown",
};

/// `fmi3GetDirectionalDerivative(instance, unknowns, nUnknowns, knowns, nKnowns, seed, nSeed,
/// sensitivity, nSensitivity)`.
pub const FMI3_DIRECTIONAL: DerivativeCall = DerivativeCall {
    function: "fmi3GetDirectionalDerivative",
    capability: "providesDirectionalDerivatives",
    adjoint: false,
    unknowns: "unknowns",
    n_unknowns: "nUnknowns",
    knowns: "knowns",
    n_knowns: "nKnowns",
    seed: "seed",
    n_seed: "nSeed",
    sensitivity: "sensitivity",
    n_sensitivity: "nSensitivity",
};

/// `fmi3GetAdjointDerivative` (the same arguments as [`FMI3_DIRECTIONAL`]).
pub const FMI3_ADJOINT: DerivativeCall = DerivativeCall {
    function: "fmi3GetAdjointDerivative",
    capability: "providesAdjointDerivatives",
    adjoint: true,
    ..FMI3_DIRECTIONAL
};
