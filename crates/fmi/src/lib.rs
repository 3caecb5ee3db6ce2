//! The FMI 2.0 and FMI 3.0 export layer of seatvib (Co-Simulation and Model Exchange).
//!
//! FMI 3.0 ([`fmi3`]) is a second C API over the same instances, checks and state machine.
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

pub mod export;
pub mod ffi;
pub mod fmi3;
pub mod instance;
pub mod machine;
pub mod serial;

pub use instance::{Status, LOG_CATEGORIES};
