//! The Integer and Boolean getters and setters of both APIs allocate nothing: fmi2SetInteger,
//! fmi2GetInteger, fmi2SetBoolean, fmi2GetBoolean and fmi3SetInt32, fmi3GetInt32,
//! fmi3SetBoolean, fmi3GetBoolean on the plant (linked as an rlib) with its Integer parameter
//! `seat_input` and Boolean parameter `seat_load_includes_static`, in initialization mode
//! (where these fixed parameters are settable), the values alternating so every set really
//! stores. Counted by a global allocator of this test binary.

mod common;

use common::{allocations, instantiate2, instantiate3_co_simulation, CountingAllocator};
use plant_fmu::{fmi2_exports as fmu2, fmi3_exports as fmu3};
use seatvib_fmi::ffi::{FMI2_CO_SIMULATION, FMI2_OK};
use seatvib_fmi::fmi3::ffi::FMI3_OK;
use seatvib_fmi::VarType;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

/// The value references of the plant's parameters `seat_input` (Integer) and
/// `seat_load_includes_static` (Boolean), checked by name and type.
fn integer_and_boolean() -> (u32, u32) {
    let vars = plant_fmu::description().variables;
    let find = |name: &str, t: VarType| {
        let vr = vars.iter().position(|v| v.name == name).expect(name);
        assert_eq!(vars[vr].var_type, t, "{name}");
        vr as u32
    };
    (
        find("seat_input", VarType::Integer),
        find("seat_load_includes_static", VarType::Boolean),
    )
}

const ROUNDS: i32 = 1000;

#[test]
fn fmi2_integer_and_boolean_access_allocates_nothing() {
    let (integer, boolean) = integer_and_boolean();
    let c = instantiate2(
        fmu2::fmi2Instantiate,
        "alloc_int",
        &plant_fmu::description().guid,
        FMI2_CO_SIMULATION,
    );
    assert!(!c.is_null());
    // SAFETY: a live instance; every array has one element.
    unsafe {
        assert_eq!(fmu2::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), FMI2_OK);
        assert_eq!(fmu2::fmi2EnterInitializationMode(c), FMI2_OK);
        let (mut i, mut b) = (0, 0);
        let before = allocations();
        for k in 0..ROUNDS {
            let (set_i, set_b) = (1 + k % 2, k % 2);
            assert_eq!(fmu2::fmi2SetInteger(c, &integer, 1, &set_i), FMI2_OK);
            assert_eq!(fmu2::fmi2SetBoolean(c, &boolean, 1, &set_b), FMI2_OK);
            assert_eq!(fmu2::fmi2GetInteger(c, &integer, 1, &mut i), FMI2_OK);
            assert_eq!(fmu2::fmi2GetBoolean(c, &boolean, 1, &mut b), FMI2_OK);
            assert_eq!((i, b), (set_i, set_b));
        }
        assert_eq!(
            allocations() - before,
            0,
            "fmi2 Integer/Boolean get/set allocated"
        );
        assert_eq!(fmu2::fmi2ExitInitializationMode(c), FMI2_OK);
        fmu2::fmi2FreeInstance(c);
    }
}

#[test]
fn fmi3_int32_and_boolean_access_allocates_nothing() {
    let (integer, boolean) = integer_and_boolean();
    let c = instantiate3_co_simulation(
        fmu3::fmi3InstantiateCoSimulation,
        "alloc_int3",
        &plant_fmu::description().guid,
    );
    assert!(!c.is_null());
    // SAFETY: a live instance; every array has one element.
    unsafe {
        assert_eq!(
            fmu3::fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0),
            FMI3_OK
        );
        let (mut i, mut b) = (0i32, 0u8);
        let before = allocations();
        for k in 0..ROUNDS {
            let (set_i, set_b) = (1 + k % 2, (k % 2) as u8);
            assert_eq!(fmu3::fmi3SetInt32(c, &integer, 1, &set_i, 1), FMI3_OK);
            assert_eq!(fmu3::fmi3SetBoolean(c, &boolean, 1, &set_b, 1), FMI3_OK);
            assert_eq!(fmu3::fmi3GetInt32(c, &integer, 1, &mut i, 1), FMI3_OK);
            assert_eq!(fmu3::fmi3GetBoolean(c, &boolean, 1, &mut b, 1), FMI3_OK);
            assert_eq!((i, b), (set_i, set_b));
        }
        assert_eq!(
            allocations() - before,
            0,
            "fmi3 Int32/Boolean get/set allocated"
        );
        assert_eq!(fmu3::fmi3ExitInitializationMode(c), FMI3_OK);
        fmu3::fmi3FreeInstance(c);
    }
}
