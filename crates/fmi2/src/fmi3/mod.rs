//! The FMI 3.0 C API (fmi3Functions.h of FMI 3.0.x) beside the FMI 2.0 one, on the same
//! layer: the same [`crate::instance::Instance`] (value array, checks, state machine of
//! [`crate::machine`], FMU state and its serialization), only the C signatures differ.
//!
//! What an FMI 3.0 instance supports: Co-Simulation without event mode and without early
//! return (`hasEventMode="false"`, `canReturnEarlyAfterIntermediateUpdate="false"`; an
//! `fmi3InstantiateCoSimulation` with `eventModeUsed` is refused), Model Exchange with the
//! model's event indicators, `fmi3GetDirectionalDerivative` and `fmi3GetAdjointDerivative`
//! from the model's exact partials, FMU state get/set/serialize. Not supported, refused with
//! the reason: scheduled execution, clocks, configuration mode, intermediate update,
//! `fmi3GetOutputDerivatives`, per-element dependencies, and the variable types the models do
//! not use (Float32, the 8/16-bit and unsigned integers, String, Binary).
//!
//! Value references: an FMI 3.0 value reference of a table variable is its FMI 2.0 one (the
//! index into the value array; the FMI 2.0 value references and GUID do not change). FMI 3.0
//! adds variables beyond the table, with value references after it ([`Fmi3Extras`]): the
//! independent variable `time` (FMI 3.0 requires exactly one) and, for a model with event
//! indicators, the array `event_indicators` (FMI 3.0 declares event indicators as variables).
//! The getters map a value reference to its values: one for a table variable, the array's
//! length for `event_indicators`.

pub mod export;
pub mod ffi;

/// The FMI 3.0 variables that are not in the model's table, by value reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Fmi3Extras {
    /// Value reference of `time` (causality independent).
    pub time: u32,
    /// Value reference and length of the Float64 array `event_indicators`, if the model has
    /// event indicators.
    pub event_indicators: Option<(u32, usize)>,
}

/// Name of the independent variable.
pub const TIME_NAME: &str = "time";
/// Name of the event indicator array.
pub const EVENT_INDICATORS_NAME: &str = "event_indicators";

impl Fmi3Extras {
    /// The extras of a model with `n_variables` table variables and `n_event_indicators`
    /// event indicators: `time` right after the table, then `event_indicators`.
    pub fn new(n_variables: usize, n_event_indicators: usize) -> Self {
        let time = n_variables as u32;
        Fmi3Extras {
            time,
            event_indicators: (n_event_indicators > 0).then_some((time + 1, n_event_indicators)),
        }
    }

    /// The extras of a description (what its FMI 3.0 modelDescription.xml declares).
    pub fn of(desc: &crate::Description) -> Self {
        Self::new(desc.variables.len(), desc.capabilities.event_indicators)
    }
}

/// FMI 2.0 names in the shared layer's messages and their FMI 3.0 names, most specific first
/// (what is left is renamed `fmi2` -> `fmi3`, `FMUstate` -> `FMUState`).
const RENAMES: &[(&str, &str)] = &[
    ("fmi2GetDerivatives", "fmi3GetContinuousStateDerivatives"),
    ("fmi2SetupExperiment", "fmi3EnterInitializationMode"),
    ("fmi2DeSerializeFMUstate", "fmi3DeserializeFMUState"),
    ("fmi2NewDiscreteStates", "fmi3UpdateDiscreteStates"),
    ("fmi2GetReal", "fmi3GetFloat64"),
    ("fmi2SetReal", "fmi3SetFloat64"),
    ("fmi2Error", "fmi3Error"),
    ("StepComplete", "StepMode"),
    (
        "fmuType in fmi2Instantiate",
        "fmi3InstantiateCoSimulation or \
fmi3InstantiateModelExchange",
    ),
];

/// Rewrites a message of the shared layer (written with FMI 2.0 function names) to the FMI
/// 3.0 names. Only called when a message is emitted, never on a successful hot path.
pub fn fmi3_names(message: &str) -> String {
    let mut out = message.to_owned();
    for (old, new) in RENAMES {
        if out.contains(old) {
            out = out.replace(old, new);
        }
    }
    out.replace("fmi2", "fmi3").replace("FMUstate", "FMUState")
}

#[cfg(test)]
mod tests {
    use super::fmi3_names;

    #[test]
    fn messages_use_fmi3_names() {
        assert_eq!(
            fmi3_names("fmi2GetDerivatives: nx is 3"),
            "fmi3GetContinuousStateDerivatives: nx is 3"
        );
        assert_eq!(
            fmi3_names("fmi2SetFMUstate: not allowed in state StepComplete"),
            "fmi3SetFMUState: not allowed in state StepMode"
        );
        assert_eq!(
            fmi3_names("fmi2DoStep: stopTime of fmi2SetupExperiment"),
            "fmi3DoStep: stopTime of fmi3EnterInitializationMode"
        );
        assert_eq!(fmi3_names("50% done"), "50% done");
    }
}
