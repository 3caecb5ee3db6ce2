//! The four FMI 3.0 archives (`build/fmus/fmi3`) through rust-fmi's FMI 3.0 importer: import,
//! instantiate as Co-Simulation and as Model Exchange, initialise, step, read outputs; the
//! Co-Simulation steps equal the FMI 2.0 archive's through the same importer.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common as _};
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet, ModelExchange};
use fmi::traits::FmiImport;
use fmi::EventFlags;

const IDS: [&str; 4] = [
    "SeatedBody5DOF",
    "PolePlacementController",
    "QuarterCarSeat",
    "HalfCarSeat",
];

/// The current variable table of one of [`IDS`] (its FMU crate's).
fn lookup(id: &str) -> seatvib_fmi::Description {
    match id {
        "SeatedBody5DOF" => plant_fmu::description(),
        "PolePlacementController" => controller_fmu::description(),
        "QuarterCarSeat" => quarter_car_fmu::description(),
        "HalfCarSeat" => half_car_fmu::description(),
        other => panic!("{other}: not one of the FMUs of this test"),
    }
}

fn import3(id: &str) -> Fmi3Import {
    let path = seatvib_fmi_import_tests::fmu3_path(id).unwrap_or_else(|e| panic!("{e}"));
    fmi::import::from_path::<Fmi3Import>(&path)
        .unwrap_or_else(|e| panic!("cannot import {}: {e}", path.display()))
}

/// The Real outputs of `id` (value references, the same in both standards).
fn real_outputs(id: &str) -> Vec<u32> {
    let desc = lookup(id);
    desc.variables
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            v.causality == seatvib_fmi::Causality::Output
                && v.var_type == seatvib_fmi::VarType::Real
        })
        .map(|(vr, _)| vr as u32)
        .collect()
}

/// The first continuous Real input and a small amplitude for it, if any.
fn first_input(id: &str) -> Option<(u32, f64)> {
    let desc = lookup(id);
    desc.variables
        .iter()
        .position(|v| {
            v.causality == seatvib_fmi::Causality::Input && v.var_type == seatvib_fmi::VarType::Real
        })
        .map(|vr| {
            let amplitude = match desc.variables[vr].unit {
                Some("N") => 50.0,
                Some("N.m") => 5.0,
                _ => 0.003,
            };
            (vr as u32, amplitude)
        })
}

fn input_at(amplitude: f64, k: usize) -> f64 {
    amplitude * (0.02 * k as f64).sin()
}

#[test]
fn description_as_the_importer_reads_it() {
    for id in IDS {
        let import = import3(id);
        let md = import.model_description();
        assert_eq!(md.fmi_version, "3.0");
        assert_eq!(md.model_name, id);
        let desc = lookup(id);
        assert_eq!(
            md.instantiation_token, desc.guid,
            "{id}: token = FMI 2.0 GUID"
        );
        assert!(md.co_simulation.is_some() && md.model_exchange.is_some());
        assert_eq!(
            md.model_structure.outputs().count(),
            desc.variables
                .iter()
                .filter(|v| v.causality == seatvib_fmi::Causality::Output)
                .count()
        );
        assert_eq!(
            md.model_structure.continuous_state_derivatives().count(),
            desc.derivatives.len()
        );
    }
}

#[test]
fn co_simulation_steps_equal_fmi2() {
    const STEPS: usize = 200;
    const H: f64 = 1e-3;
    for id in IDS {
        let outputs = real_outputs(id);
        let input = first_input(id);

        let import = import3(id);
        let mut cs = import
            .instantiate_cs("cs3", false, false, false, false, &[])
            .unwrap_or_else(|e| panic!("{id}: instantiate_cs: {e}"));
        cs.enter_initialization_mode(None, 0.0, None).unwrap();
        cs.exit_initialization_mode().unwrap();
        let mut fmi3_out = vec![0.0; outputs.len() * STEPS];
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
        for k in 0..STEPS {
            if let Some((vr, a)) = input {
                cs.set_float64(&[vr], &[input_at(a, k)]).unwrap();
            }
            cs.do_step(
                k as f64 * H,
                H,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
            .unwrap();
            assert!(!event && !terminate && !early);
            assert!((last - (k + 1) as f64 * H).abs() < 1e-12, "{id}: {last}");
            let row = &mut fmi3_out[k * outputs.len()..(k + 1) * outputs.len()];
            cs.get_float64(&outputs, row).unwrap();
        }
        cs.terminate().unwrap();

        // The same through rust-fmi's FMI 2.0 importer and the FMI 2.0 archive.
        let path2 = seatvib_fmi_import_tests::fmu_path(id).unwrap();
        let import2 = fmi::import::from_path::<Fmi2Import>(&path2).unwrap();
        let mut cs2 = import2
            .instantiate_cs("cs2", false, false)
            .unwrap_or_else(|e| panic!("{id}: fmi2 instantiate: {e}"));
        cs2.setup_experiment(None, 0.0, None).unwrap();
        cs2.enter_initialization_mode().unwrap();
        cs2.exit_initialization_mode().unwrap();
        let mut fmi2_out = vec![0.0; outputs.len() * STEPS];
        for k in 0..STEPS {
            if let Some((vr, a)) = input {
                cs2.set_real(&[vr], &[input_at(a, k)]).unwrap();
            }
            cs2.do_step(k as f64 * H, H, true).unwrap();
            let row = &mut fmi2_out[k * outputs.len()..(k + 1) * outputs.len()];
            cs2.get_real(&outputs, row).unwrap();
        }
        assert!(fmi3_out.iter().all(|v| v.is_finite()));
        assert!(fmi3_out.iter().any(|v| *v != 0.0), "{id}: all outputs zero");
        assert_eq!(fmi3_out, fmi2_out, "{id}: FMI 3.0 and FMI 2.0 steps differ");
    }
}

#[test]
fn model_exchange_evaluates_derivatives() {
    for id in IDS {
        let desc = lookup(id);
        let import = import3(id);
        let mut me = import
            .instantiate_me("me3", false, false)
            .unwrap_or_else(|e| panic!("{id}: instantiate_me: {e}"));
        me.enter_initialization_mode(None, 0.0, None).unwrap();
        me.exit_initialization_mode().unwrap();
        let mut flags = EventFlags::default();
        me.update_discrete_states(&mut flags).unwrap();
        assert!(!flags.discrete_states_need_update && !flags.terminate_simulation);
        me.enter_continuous_time_mode().unwrap();
        let nx = me.get_number_of_continuous_states().unwrap();
        assert_eq!(nx, desc.states.len(), "{id}");
        // Explicit Euler over 50 steps of 0.1 ms: the states stay finite and follow dx.
        let mut x = vec![0.0; nx];
        let mut dx = vec![0.0; nx];
        me.get_continuous_states(&mut x).unwrap();
        for k in 0..50 {
            me.set_time(k as f64 * 1e-4).unwrap();
            me.set_continuous_states(&x).unwrap();
            me.get_continuous_state_derivatives(&mut dx).unwrap();
            for (xi, di) in x.iter_mut().zip(&dx) {
                *xi += 1e-4 * di;
            }
        }
        assert!(x.iter().all(|v| v.is_finite()), "{id}: {x:?}");
        me.terminate().unwrap();
    }
}

#[test]
fn the_binary_refuses_event_mode_in_co_simulation() {
    let import = import3("SeatedBody5DOF");
    assert!(import
        .instantiate_cs("x", false, false, true, false, &[])
        .is_err());
}
