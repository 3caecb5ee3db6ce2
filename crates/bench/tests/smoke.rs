//! Smoke test of the native master over the packaged FMUs in `build/fmus` (or
//! `$SEATVIB_FMU_DIR`; run `bash scripts/build_fmus.sh` first): each FMU alone, the plant +
//! controller loop and, when their archives exist, the vehicle + plant + controller loops run
//! 100 steps each with finite outputs. Keeps the benchmark code from rotting; times nothing.

use seatvib_bench::fmu::Fmu;
use seatvib_bench::master::{ClosedLoop, Single, VehicleLoop, CONTROLLER, PLANT, VEHICLES};

const H: f64 = 1e-3;

fn load(id: &str) -> Fmu {
    Fmu::load_from(&seatvib_bench::fmu_dir(), id).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn each_fmu_alone_steps_with_finite_outputs() {
    for id in [PLANT, CONTROLLER] {
        let fmu = load(id);
        let mut single = Single::new(&fmu, H).unwrap();
        for k in 0..100 {
            single.set_step_get(k).unwrap();
            single.do_step().unwrap();
        }
        assert!(
            single.out_values.iter().all(|v| v.is_finite()),
            "{id}: {:?}",
            single.out_values
        );
        assert!(
            single.out_values.iter().any(|&v| v != 0.0),
            "{id}: all outputs zero"
        );
        assert!((single.inst.time - 200.0 * H).abs() < 1e-12);
    }
}

#[test]
fn plant_and_controller_loop_runs_100_steps() {
    let plant = load(PLANT);
    let ctrl = load(CONTROLLER);
    let mut cl = ClosedLoop::new(&plant, &ctrl, H).unwrap();
    for k in 0..100 {
        cl.step(k).unwrap();
    }
    assert!(cl.all_finite());
    assert!(
        cl.states.iter().any(|&x| x != 0.0),
        "the seat motion moved nothing"
    );
    assert!(
        cl.forces.iter().any(|&f| f != 0.0),
        "the controller did nothing"
    );
}

#[test]
fn vehicle_loops_run_100_steps_when_packaged() {
    let plant = load(PLANT);
    let ctrl = load(CONTROLLER);
    for id in VEHICLES {
        if !seatvib_bench::fmu_dir().join(format!("{id}.fmu")).is_file() {
            eprintln!("{id}.fmu not packaged: skipped");
            continue;
        }
        let vehicle = load(id);
        let mut vl = VehicleLoop::new(&vehicle, &plant, &ctrl, H).unwrap();
        for _ in 0..100 {
            vl.step().unwrap();
        }
        assert!(
            vl.all_finite(),
            "{id} + plant + controller: non-finite values"
        );
    }
}

#[test]
fn model_description_parser_reads_the_plant() {
    let plant = load(PLANT);
    assert_eq!(plant.model_identifier, PLANT);
    assert!(plant.guid.starts_with('{'));
    assert_eq!(plant.names_with_causality("input").len(), 9);
    // 20 body and seat-load outputs, seat_*_integrated (3) and seat_load_on_vehicle_* (3)
    assert_eq!(plant.names_with_causality("output").len(), 26);
    assert_eq!(plant.variable("seat_z").unwrap().causality, "input");
}
