//! `SeatedBody5DOF.fmu` through rust-fmi: import, instantiate as Co-Simulation, step, read
//! outputs; the binary refuses a wrong GUID and the ModelExchange type.

use std::ffi::CString;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::fmi2::{binding, CallbackFunctions};
use fmi::schema::fmi2::{Causality, Fmi2ModelDescription};
use fmi::traits::{FmiImport, FmiInstance};

const ID: &str = "SeatedBody5DOF";

fn import() -> Fmi2Import {
    let path = seatvib_fmi_import_tests::fmu_path(ID).unwrap_or_else(|e| panic!("{e}"));
    fmi::import::from_path::<Fmi2Import>(&path)
        .unwrap_or_else(|e| panic!("cannot import {}: {e}", path.display()))
}

fn vr(md: &Fmi2ModelDescription, name: &str) -> u32 {
    md.model_variable_by_name(name)
        .unwrap_or_else(|e| panic!("{name}: {e}"))
        .value_reference
}

#[test]
fn description_as_the_importer_reads_it() {
    let import = import();
    let md = import.model_description();
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.model_name, ID);
    let me = md.model_exchange.as_ref().expect("ModelExchange element");
    assert_eq!(me.model_identifier, ID, "one binary for both interfaces");
    let cs = md.co_simulation.as_ref().expect("CoSimulation element");
    assert_eq!(cs.model_identifier, ID);
    assert_eq!(cs.can_handle_variable_communication_step_size, Some(true));
    // Every output is listed in ModelStructure/Outputs, by 1-based index.
    let outputs: Vec<u32> = md
        .model_variables
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| i as u32 + 1)
        .collect();
    let listed: Vec<u32> = md
        .model_structure
        .outputs
        .unknowns
        .iter()
        .map(|u| u.index)
        .collect();
    assert_eq!(listed, outputs);
}

#[test]
fn archive_is_not_stale() {
    let import = import();
    let path = import.archive_path().join("modelDescription.xml");
    let archived = std::fs::read_to_string(&path).expect("modelDescription.xml in the archive");
    let key = "generationDateAndTime=\"";
    let at = archived.find(key).expect("generationDateAndTime") + key.len();
    let date = &archived[at..at + 20];
    let desc = plant_fmu::description();
    let current = seatvib_model_description::render(&desc, date).expect("current table renders");
    assert!(
        archived == current,
        "build/fmus/{ID}.fmu was packaged from an older variable table: rerun scripts/build_fmus.sh"
    );
}

#[test]
fn steps_and_follows_a_constant_seat_displacement() {
    let import = import();
    let md = import.model_description();
    let output_vrs: Vec<u32> = md
        .model_variables
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.value_reference)
        .collect();
    assert!(!output_vrs.is_empty());
    let seat_z = vr(md, "seat_z");
    let z1 = vr(md, "z1");

    let mut inst = import
        .instantiate_cs("plant", false, false)
        .expect("fmi2Instantiate (CoSimulation)");
    assert_eq!(Common::get_version(&inst), "2.0");
    assert_eq!(inst.get_types_platform(), "default");
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None)
        .expect("setup experiment and enter initialization mode");
    inst.set_real(&[seat_z], &[0.01]).expect("set seat_z");
    FmiInstance::exit_initialization_mode(&mut inst).expect("exit initialization mode");

    let h = 1e-3;
    let mut outputs = vec![0.0; output_vrs.len()];
    let mut z = [0.0];
    for k in 0..3000 {
        let t = k as f64 * h;
        inst.do_step(t, h, true)
            .unwrap_or_else(|e| panic!("fmi2DoStep at t = {t}: {e:?}"));
        if k == 999 {
            inst.get_real(&output_vrs, &mut outputs)
                .expect("get outputs");
            assert!(
                outputs.iter().all(|x| x.is_finite()),
                "non-finite output after 1 s: {outputs:?}"
            );
        }
    }
    inst.get_real(&[z1], &mut z).expect("get z1");
    // Statically the body follows the seat: z1 = seat_z once the transient has decayed.
    assert!(
        (z[0] - 0.01).abs() < 1e-6,
        "z1 = {} after 3 s with seat_z = 0.01",
        z[0]
    );
    inst.get_real(&output_vrs, &mut outputs)
        .expect("get outputs");
    assert!(outputs.iter().all(|x| x.is_finite()));
    FmiInstance::terminate(&mut inst).expect("terminate");
}

/// Calls `fmi2Instantiate` directly (the importer always passes the XML's GUID) and frees what
/// it returns; `true` when the FMU accepted.
fn raw_instantiate(import: &Fmi2Import, guid: &str, fmu_type: binding::fmi2Type) -> bool {
    let lib = import.binding(ID).expect("load the shared library");
    let callbacks = CallbackFunctions::default();
    let name = CString::new("raw").unwrap();
    let guid = CString::new(guid).unwrap();
    let resources = CString::new(import.canonical_resource_path_string()).unwrap();
    // SAFETY: all pointers are valid NUL-terminated strings / a callback struct that outlive
    // the call; the returned component is freed before the library is dropped.
    unsafe {
        let c = lib.fmi2Instantiate(
            name.as_ptr(),
            fmu_type,
            guid.as_ptr(),
            resources.as_ptr(),
            &callbacks as *const CallbackFunctions as _,
            0,
            0,
        );
        if c.is_null() {
            false
        } else {
            lib.fmi2FreeInstance(c);
            true
        }
    }
}

#[test]
fn refuses_wrong_guid_and_accepts_model_exchange() {
    let import = import();
    let guid = import.model_description().guid.clone();
    assert!(
        raw_instantiate(&import, &guid, binding::fmi2Type_fmi2CoSimulation),
        "the XML's GUID must be accepted"
    );
    assert!(
        !raw_instantiate(
            &import,
            "{00000000-0000-0000-0000-000000000000}",
            binding::fmi2Type_fmi2CoSimulation
        ),
        "a wrong GUID must be refused"
    );
    assert!(
        !raw_instantiate(&import, "", binding::fmi2Type_fmi2CoSimulation),
        "an empty GUID must be refused"
    );
    assert!(
        raw_instantiate(&import, &guid, binding::fmi2Type_fmi2ModelExchange),
        "the plant declares <ModelExchange>: it must accept fmi2ModelExchange"
    );
}
