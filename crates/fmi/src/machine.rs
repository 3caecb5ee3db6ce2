//! The FMI 2.0 and FMI 3.0 state machines of both interfaces, as data: one table from
//! (interface, function) to the states the function may be called in, and one transition
//! function.
//!
//! FMI 3.0 (sections 3.2 and 4.2 of the 3.0 standard) uses the same states for what this layer
//! supports: Instantiated, Initialization Mode, Event Mode and Continuous-Time Mode (ME), Step
//! Mode (CS, the [`State::StepComplete`] bit), Terminated. Its extra states (Configuration,
//! Reconfiguration, Clock Activation, Intermediate Update Mode, CS Event Mode) are never
//! entered: the functions that lead there are [`Function::Unsupported`] and refused with the
//! reason. An FMI 3.0 function maps onto the row of its FMI 2.0 counterpart
//! (`fmi3EnterInitializationMode` = `fmi2SetupExperiment` + `fmi2EnterInitializationMode`,
//! `fmi3UpdateDiscreteStates` = `fmi2NewDiscreteStates`, `fmi3GetContinuousStateDerivatives`
//! = `fmi2GetDerivatives`, `fmi3GetAdjointDerivative` = `fmi2GetDirectionalDerivative`);
//! the two FMI 3.0-only rows are [`Function::GetNumberOf`] and [`Function::Unsupported`].
//!
//! The interface (Model Exchange or Co-Simulation) is recorded on the instance at
//! `fmi2Instantiate`. Like the Reference-FMUs (`src/fmi2Functions.c`, the `MASK_fmi2*`
//! defines), a state is one bit, so "may `f` be called now" is one AND. States are `u32` bits,
//! with room for FMI 3.0's twelve states; the serialized FMU state stores a state by its
//! stable [`State::code`], never by its bit.

/// The interface an instance was instantiated for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    /// `fmi2ModelExchange`: the master integrates the continuous states.
    ModelExchange,
    /// `fmi2CoSimulation`: the FMU integrates over communication steps.
    CoSimulation,
}

impl Interface {
    /// The name in modelDescription.xml and in messages.
    pub fn name(self) -> &'static str {
        match self {
            Interface::ModelExchange => "ModelExchange",
            Interface::CoSimulation => "CoSimulation",
        }
    }

    /// Stable code in serialized FMU states.
    pub fn code(self) -> u32 {
        match self {
            Interface::ModelExchange => 0,
            Interface::CoSimulation => 1,
        }
    }

    /// Decodes [`Interface::code`].
    pub fn from_code(code: u32) -> Option<Interface> {
        [Interface::ModelExchange, Interface::CoSimulation]
            .into_iter()
            .find(|i| i.code() == code)
    }
}

/// The states of both FMI 2.0 state machines (one bit each).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u32)]
pub enum State {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated = 1 << 0,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode = 1 << 1,
    /// ME: event mode (after initialisation and `fmi2EnterEventMode`).
    EventMode = 1 << 2,
    /// ME: continuous-time mode (after `fmi2EnterContinuousTimeMode`).
    ContinuousTimeMode = 1 << 3,
    /// CS: ready for `fmi2DoStep`.
    StepComplete = 1 << 4,
    /// After `fmi2Terminate`.
    Terminated = 1 << 5,
    /// A step or evaluation failed; only getters, state restore, reset and free are allowed.
    Error = 1 << 6,
    /// A panic was caught; only `fmi2FreeInstance` is allowed.
    Fatal = 1 << 7,
}

impl State {
    const ALL: [State; 8] = [
        State::Instantiated,
        State::InitializationMode,
        State::EventMode,
        State::ContinuousTimeMode,
        State::StepComplete,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];

    /// The standard's name of the state.
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "Instantiated",
            State::InitializationMode => "InitializationMode",
            State::EventMode => "EventMode",
            State::ContinuousTimeMode => "ContinuousTimeMode",
            State::StepComplete => "StepComplete",
            State::Terminated => "Terminated",
            State::Error => "Error",
            State::Fatal => "Fatal",
        }
    }

    /// The bit of the state in the masks of [`allowed`].
    #[inline]
    pub fn bit(self) -> u32 {
        self as u32
    }

    /// Stable code in serialized FMU states (the bit's index).
    pub fn code(self) -> u32 {
        self.bit().trailing_zeros()
    }

    /// Decodes [`State::code`]; `Fatal` is never saved, so it does not decode.
    pub fn from_code(code: u32) -> Option<State> {
        State::ALL
            .into_iter()
            .filter(|s| *s != State::Fatal)
            .find(|s| s.code() == code)
    }

    /// True if the state belongs to `interface`'s state machine.
    pub fn belongs_to(self, interface: Interface) -> bool {
        match self {
            State::EventMode | State::ContinuousTimeMode => interface == Interface::ModelExchange,
            State::StepComplete => interface == Interface::CoSimulation,
            _ => true,
        }
    }
}

/// The functions of both interfaces (getter and setter families share one row each).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Function {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    /// `fmi2Get{Real,Integer,Boolean,String}`.
    Get,
    /// `fmi2SetReal`.
    Set,
    /// `fmi2Set{Integer,Boolean,String}`: as [`Function::Set`], but in Model Exchange never
    /// in continuous-time mode (FMI 2.0 section 3.2.3: only continuous Real inputs change
    /// there).
    SetDiscrete,
    /// `fmi2GetFMUstate` ... `fmi2DeSerializeFMUstate`.
    FmuState,
    GetDirectionalDerivative,
    /// CS: `fmi2SetRealInputDerivatives`.
    SetRealInputDerivatives,
    /// CS: `fmi2GetRealOutputDerivatives`.
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    /// `fmi2Get{,Real,Integer,Boolean,String}Status`.
    GetStatus,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
    /// FMI 3.0 ME: `fmi3GetNumberOfContinuousStates`, `fmi3GetNumberOfEventIndicators`.
    GetNumberOf,
    /// FMI 3.0: a function of the API this FMU declares unsupported (clocks, configuration
    /// mode, per-element dependencies, event mode and early return in CS, output
    /// derivatives): allowed in every live state, so the caller always gets the reason.
    Unsupported,
}

const INST: u32 = State::Instantiated as u32;
const INIT: u32 = State::InitializationMode as u32;
const EVENT: u32 = State::EventMode as u32;
const CONT: u32 = State::ContinuousTimeMode as u32;
const STEP: u32 = State::StepComplete as u32;
const TERM: u32 = State::Terminated as u32;
const ERR: u32 = State::Error as u32;

/// Every state but `Fatal`.
const LIVE: u32 = INST | INIT | EVENT | CONT | STEP | TERM | ERR;

/// The states in which `function` may be called on an instance of `interface` (FMI 2.0.5,
/// sections 3.2.3 and 4.2.4; the Reference-FMUs' masks). 0: not a function of the interface.
pub const fn allowed(interface: Interface, function: Function) -> u32 {
    use Function as F;
    let me = matches!(interface, Interface::ModelExchange);
    match function {
        F::SetDebugLogging | F::Reset | F::FmuState | F::Unsupported => LIVE,
        F::SetupExperiment | F::EnterInitializationMode => INST,
        F::ExitInitializationMode => INIT,
        F::Terminate => {
            if me {
                EVENT | CONT
            } else {
                STEP
            }
        }
        F::Get => INIT | EVENT | CONT | STEP | TERM | ERR,
        F::Set => INST | INIT | EVENT | CONT | STEP,
        F::SetDiscrete => INST | INIT | EVENT | STEP,
        F::GetDirectionalDerivative => INIT | EVENT | CONT | STEP | TERM | ERR,
        // The functions below belong to one interface only.
        F::SetRealInputDerivatives | F::GetRealOutputDerivatives | F::CancelStep => {
            if me {
                0
            } else {
                LIVE
            }
        }
        F::DoStep => {
            if me {
                0
            } else {
                STEP
            }
        }
        F::GetStatus => {
            if me {
                0
            } else {
                STEP | TERM
            }
        }
        F::EnterEventMode => {
            if me {
                EVENT | CONT
            } else {
                0
            }
        }
        F::NewDiscreteStates | F::EnterContinuousTimeMode => {
            if me {
                EVENT
            } else {
                0
            }
        }
        F::CompletedIntegratorStep | F::SetContinuousStates => {
            if me {
                CONT
            } else {
                0
            }
        }
        F::SetTime => {
            if me {
                EVENT | CONT
            } else {
                0
            }
        }
        F::GetDerivatives => {
            if me {
                EVENT | CONT | TERM | ERR
            } else {
                0
            }
        }
        F::GetEventIndicators | F::GetContinuousStates => {
            if me {
                INIT | EVENT | CONT | TERM | ERR
            } else {
                0
            }
        }
        F::GetNominalsOfContinuousStates => {
            if me {
                INST | EVENT | CONT | TERM | ERR
            } else {
                0
            }
        }
        F::GetNumberOf => {
            if me {
                INST | INIT | EVENT | CONT | TERM | ERR
            } else {
                0
            }
        }
    }
}

/// The state after a successful (`fmi2OK` or `fmi2Warning`) call of `function` in `state`.
/// Refused calls change nothing; a failing model evaluation moves to `Error` and a caught
/// panic to `Fatal` (set by the caller, not here). `fmi2SetFMUstate` sets the saved state
/// itself, so it is the identity here.
pub const fn next(interface: Interface, state: State, function: Function) -> State {
    use Function as F;
    match function {
        F::EnterInitializationMode => State::InitializationMode,
        F::ExitInitializationMode => match interface {
            Interface::ModelExchange => State::EventMode,
            Interface::CoSimulation => State::StepComplete,
        },
        F::Terminate => State::Terminated,
        F::Reset => State::Instantiated,
        F::EnterEventMode => State::EventMode,
        F::EnterContinuousTimeMode => State::ContinuousTimeMode,
        _ => state,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn state_codes_round_trip_and_fit_fmi3() {
        for s in State::ALL {
            if s != State::Fatal {
                assert_eq!(State::from_code(s.code()), Some(s));
            }
        }
        assert_eq!(State::from_code(State::Fatal.code()), None);
        assert_eq!(State::from_code(0x7f), None);
    }

    #[test]
    fn interface_only_functions_are_not_allowed_in_the_other() {
        for f in [Function::DoStep, Function::CancelStep, Function::GetStatus] {
            assert_eq!(allowed(Interface::ModelExchange, f), 0);
        }
        for f in [
            Function::SetTime,
            Function::GetDerivatives,
            Function::SetContinuousStates,
            Function::NewDiscreteStates,
        ] {
            assert_eq!(allowed(Interface::CoSimulation, f), 0);
        }
    }

    #[test]
    fn fmi3_rows() {
        for interface in [Interface::ModelExchange, Interface::CoSimulation] {
            // The reason of a refusal is always reachable, but not after a panic.
            let mask = allowed(interface, Function::Unsupported);
            assert_eq!(mask & State::Fatal.bit(), 0);
            for s in State::ALL.into_iter().filter(|s| *s != State::Fatal) {
                assert_ne!(mask & s.bit(), 0, "{s:?}");
            }
        }
        assert_eq!(allowed(Interface::CoSimulation, Function::GetNumberOf), 0);
        assert_ne!(
            allowed(Interface::ModelExchange, Function::GetNumberOf) & State::Instantiated.bit(),
            0
        );
    }

    #[test]
    fn exit_initialization_goes_to_the_interface_s_first_state() {
        let me = next(
            Interface::ModelExchange,
            State::InitializationMode,
            Function::ExitInitializationMode,
        );
        let cs = next(
            Interface::CoSimulation,
            State::InitializationMode,
            Function::ExitInitializationMode,
        );
        assert_eq!((me, cs), (State::EventMode, State::StepComplete));
    }
}
