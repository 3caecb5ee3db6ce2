//! The FMI 2.0 and FMI 3.0 export layer of seatvib (Co-Simulation and Model Exchange).
//!
//! Laid out as the Reference-FMUs are (`fmi2Functions.c` and `fmi3Functions.c` over shared
//! code): a core (the [`Model`] trait, the variable table of [`vars`], the instance and its
//! checks in [`instance`], the state machine of [`machine`], FMU-state serialization in
//! [`serial`], the shared C-side prologues and FMU-state handling in [`calls`], the names of
//! each standard in [`names`]) with the two C APIs as sibling modules over it: [`fmi2`] and
//! [`fmi3`]. Every message names the function the caller called, with that standard's
//! argument names, chosen where the message is made.
//!
//! This is the only crate in the workspace with `extern "C"`, raw pointers and the FMI state
//! machine. An FMU crate implements the small [`Model`] trait (its variable table and its model
//! functions) and calls [`export_fmu!`] once; the macro exports the 44 FMI 2.0 functions
//! (25 common + 9 co-simulation + 10 model exchange), each a thin wrapper over the generic
//! implementation here. Model Exchange: continuous states and derivatives, and event
//! indicators with a discrete state that changes only in event mode
//! ([`Capabilities::event_indicators`], [`Model::event_indicators`],
//! [`Model::update_discrete_states`]).
//!
//! What the layer guarantees for every model: panics never cross the C boundary; every call is
//! checked against the state machine and its arguments (NULL, NaN, unknown value references,
//! wrong communication point) and refused with a logged reason; the GUID and `fmuType` are
//! checked at instantiation; FMU state can be copied and serialised in a versioned, checked
//! byte layout; instances share only immutable data (one variable table per model type, built
//! on first use), so any number of them can run on any threads.
//!
//! Not here: model math (see `seatvib-model`) and XML rendering (see
//! `seatvib-model-description`).

pub mod model;
pub mod units;
pub mod vars;

pub use model::{
    describe, describe_with_vars, Capabilities, DefaultExperiment, Description, Known, Model,
    ModelInfo, Unknown,
};
pub use vars::{Causality, EnumType, Initial, TableBuilder, VarType, Variability, Variable};

pub mod calls;
pub mod fmi2;
pub mod fmi3;
pub mod instance;
pub mod machine;
pub mod names;
pub mod serial;

/// The FMI 2.0 functions ([`fmi2::export`]), at their former path.
pub use fmi2::export;
/// The FMI 2.0 C types ([`fmi2::ffi`]), at their former path.
pub use fmi2::ffi;

pub use instance::{Status, LOG_CATEGORIES};
