//! The FMI 2.0 C API (Co-Simulation and Model Exchange), beside [`crate::fmi3`] over the same
//! core: its C types ([`ffi`], fmi2TypesPlatform.h and fmi2FunctionTypes.h) and its functions
//! ([`export`], fmi2Functions.h), each a thin wrapper that passes FMI 2.0's names to
//! [`crate::calls`] and [`crate::instance`].

pub mod export;
pub mod ffi;
