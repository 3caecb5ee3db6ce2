//! Simulators sharing model data across threads: created and dropped concurrently with a few
//! parameter sets and step sizes, every state stays bit-identical to the plain discretisation
//! (registry races would show as a wrong or missing core, a panic or a deadlock).

use std::thread;

use seatvib_model::{InputVec, LinearModel, Params, PlantSimulator, Vec10, Zoh};

fn params(variant: usize) -> Params {
    let mut p = Params::DEFAULT;
    p.kz *= 1.0 + 0.01 * variant as f64;
    p
}

#[test]
fn concurrent_simulators_share_safely_and_exactly() {
    let variants = 3;
    let models: Vec<LinearModel> = (0..variants)
        .map(|v| LinearModel::new(&params(v)).expect("valid"))
        .collect();
    let steps = [1e-3, 2e-3, 5e-4];
    // The plain (unshared) result of 50 steps per (model, h).
    let reference = |model: &LinearModel, h: f64| {
        let zoh = Zoh::new(&model.a, &model.b, h);
        let mut x = Vec10::zeros();
        for k in 0..50 {
            x = zoh.step(&x, &input(k));
        }
        x
    };
    let expected: Vec<Vec<Vec10>> = models
        .iter()
        .map(|m| steps.iter().map(|&h| reference(m, h)).collect())
        .collect();
    thread::scope(|scope| {
        for t in 0..8 {
            let (models, expected) = (&models, &expected);
            scope.spawn(move || {
                for round in 0..40 {
                    let v = (t + round) % variants;
                    let j = (t * 7 + round) % steps.len();
                    let mut sim = PlantSimulator::new(models[v].clone());
                    // Another simulator of the same model, alive or not, depending on the round.
                    let twin = (round % 2 == 0).then(|| PlantSimulator::new(models[v].clone()));
                    for k in 0..50 {
                        sim.step(&input(k), steps[j]);
                    }
                    assert_eq!(*sim.state(), expected[v][j], "thread {t}, round {round}");
                    if let Some(twin) = twin {
                        assert!(twin.shares_model_with(&sim));
                    }
                }
            });
        }
    });
}

fn input(k: usize) -> InputVec {
    InputVec::from_fn(|i, _| ((i * 3 + k) as f64 * 0.41).sin() * 1e-2)
}
