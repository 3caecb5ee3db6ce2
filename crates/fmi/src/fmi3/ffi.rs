//! The FMI 3.0 C types (fmi3PlatformTypes.h, fmi3FunctionTypes.h of FMI 3.0.x), declared by hand.
//!
//! `fmi3Boolean` is C `bool`; it is declared as `u8` here so that a master passing any other
//! byte value than 0 or 1 cannot make Rust read an invalid `bool` (non-zero is true).

#![allow(non_camel_case_types)]

use std::os::raw::{c_char, c_void};

/// `fmi3Instance`: the instance pointer handed to the master.
pub type fmi3Instance = *mut c_void;
/// `fmi3InstanceEnvironment`: the master's pointer, passed back to the logger unchanged.
pub type fmi3InstanceEnvironment = *mut c_void;
/// `fmi3FMUState`: a saved FMU state.
pub type fmi3FMUState = *mut c_void;
/// `fmi3ValueReference`.
pub type fmi3ValueReference = u32;
/// `fmi3Float32`.
pub type fmi3Float32 = f32;
/// `fmi3Float64`.
pub type fmi3Float64 = f64;
/// `fmi3Int8`.
pub type fmi3Int8 = i8;
/// `fmi3UInt8`.
pub type fmi3UInt8 = u8;
/// `fmi3Int16`.
pub type fmi3Int16 = i16;
/// `fmi3UInt16`.
pub type fmi3UInt16 = u16;
/// `fmi3Int32`.
pub type fmi3Int32 = i32;
/// `fmi3UInt32`.
pub type fmi3UInt32 = u32;
/// `fmi3Int64`.
pub type fmi3Int64 = i64;
/// `fmi3UInt64`.
pub type fmi3UInt64 = u64;
/// `fmi3Boolean` (C `bool`, read as a byte: non-zero is true).
pub type fmi3Boolean = u8;
/// `fmi3Char`.
pub type fmi3Char = c_char;
/// `fmi3String`.
pub type fmi3String = *const c_char;
/// `fmi3Byte`.
pub type fmi3Byte = u8;
/// `fmi3Binary`.
pub type fmi3Binary = *const u8;
/// `fmi3Clock` (C `bool`, as [`fmi3Boolean`]).
pub type fmi3Clock = u8;
/// `fmi3Status` (an `int` enum; the same values as `fmi2Status`).
pub type fmi3Status = std::os::raw::c_int;
/// `fmi3DependencyKind` (an `int` enum).
pub type fmi3DependencyKind = std::os::raw::c_int;
/// `fmi3IntervalQualifier` (an `int` enum).
pub type fmi3IntervalQualifier = std::os::raw::c_int;

/// `fmi3OK`.
pub const FMI3_OK: fmi3Status = 0;
/// `fmi3Warning`.
pub const FMI3_WARNING: fmi3Status = 1;
/// `fmi3Discard`.
pub const FMI3_DISCARD: fmi3Status = 2;
/// `fmi3Error`.
pub const FMI3_ERROR: fmi3Status = 3;
/// `fmi3Fatal`.
pub const FMI3_FATAL: fmi3Status = 4;

/// `fmi3True`.
pub const FMI3_TRUE: fmi3Boolean = 1;
/// `fmi3False`.
pub const FMI3_FALSE: fmi3Boolean = 0;

/// `fmi3LogMessageCallback`.
pub type fmi3LogMessageCallback =
    Option<unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String)>;

/// `fmi3IntermediateUpdateCallback` (never called: no intermediate update, no early return).
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        fmi3InstanceEnvironment,
        fmi3Float64,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        *mut fmi3Boolean,
        *mut fmi3Float64,
    ),
>;

/// `fmi3ClockUpdateCallback` (scheduled execution: not supported).
pub type fmi3ClockUpdateCallback = Option<unsafe extern "C" fn(fmi3InstanceEnvironment)>;
/// `fmi3LockPreemptionCallback` (scheduled execution: not supported).
pub type fmi3LockPreemptionCallback = Option<unsafe extern "C" fn()>;
/// `fmi3UnlockPreemptionCallback` (scheduled execution: not supported).
pub type fmi3UnlockPreemptionCallback = Option<unsafe extern "C" fn()>;
