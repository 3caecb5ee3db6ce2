//! Shared by the layer's integration tests: model facts and the FMI 2.0 callbacks around a
//! test logger.

// Each test binary that includes this module uses only part of it.
#![allow(dead_code)]

use std::ffi::{c_char, c_void};
use std::ptr;

use seatvib_fmi::ffi::{fmi2CallbackFunctions, fmi2CallbackLogger};
use seatvib_fmi::{DefaultExperiment, ModelInfo};

/// A logger as the tests write it: the fixed arguments of `fmi2CallbackLogger` and the one
/// `%s` argument the layer always passes.
pub type TestLogger = unsafe extern "C" fn(
    *mut c_void,
    *const c_char,
    i32,
    *const c_char,
    *const c_char,
    *const c_char,
);

/// The FMI 2.0 callbacks with `logger` (and nothing else).
pub fn callbacks_with(logger: TestLogger) -> fmi2CallbackFunctions {
    // SAFETY: on x86-64 and aarch64 Linux a non-variadic function with these fixed arguments
    // is called correctly through the variadic pointer type (stable Rust cannot define a
    // C-variadic function), and the layer always passes exactly one argument after "%s".
    let logger: fmi2CallbackLogger = Some(unsafe {
        std::mem::transmute::<
            TestLogger,
            unsafe extern "C" fn(
                *mut c_void,
                *const c_char,
                i32,
                *const c_char,
                *const c_char,
                ...
            ),
        >(logger)
    });
    fmi2CallbackFunctions {
        logger,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: ptr::null_mut(),
    }
}

/// The facts of a toy model (a test model overrides the identifier and description).
pub const INFO: ModelInfo = ModelInfo {
    model_identifier: "Toy",
    description: "toy integrator",
    version: "1",
    author: "",
    license: "",
    copyright: "",
    default_experiment: DefaultExperiment {
        start_time: 0.0,
        stop_time: 1.0,
        step_size: 0.1,
    },
    enum_types: &[],
};
