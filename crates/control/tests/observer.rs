//! The observer's observability check and refusals.

use seatvib_control::observer::check_observability;
use seatvib_control::{design_observer, NoiseLevels, Sensors};
use seatvib_model::{LinearModel, Params};

fn default_model() -> LinearModel {
    LinearModel::new(&Params::DEFAULT).expect("default")
}

/// A design model whose vertical (z1, s3) and fore-aft/pitch (x1, theta1, theta2) motions
/// are decoupled: no horizontal offsets of the masses (Sz = 0, hx = 0, vx = 0) and a vertical
/// viscera axis (ex = 0, ez = 1).
fn decoupled_model() -> LinearModel {
    let mut p = Params::DEFAULT;
    p.d1x = 0.0;
    p.nx = 0.0;
    p.vx = 0.0;
    p.hx = 0.0;
    p.ex = 0.0;
    p.ez = 1.0;
    let m = LinearModel::new(&p).expect("valid decoupled model");
    assert_eq!(m.m[(1, 0)], 0.0);
    assert_eq!(m.m[(1, 2)], 0.0);
    assert_eq!(m.m[(1, 3)], 0.0);
    assert_eq!(m.m[(4, 2)], 0.0);
    m
}

#[test]
fn default_sensor_sets_are_observable() {
    let m = default_model();
    check_observability(&m, &Sensors::DEFAULT).expect("default set");
    for j in 0..4 {
        let mut enabled = [false; 4];
        enabled[j] = true;
        // the default body is fully coupled: any one body sensor sees every mode
        check_observability(&m, &Sensors { enabled }).expect("one sensor");
    }
}

#[test]
fn no_body_sensor_is_refused_with_the_names() {
    let e = check_observability(
        &default_model(),
        &Sensors {
            enabled: [false; 4],
        },
    )
    .unwrap_err()
    .to_string();
    println!("{e}");
    for name in [
        "use_seat_Fx",
        "use_seat_Fz",
        "use_seat_My",
        "use_theta1_dot",
    ] {
        assert!(e.contains(name), "{e}");
    }
}

#[test]
fn decoupled_body_with_only_the_vertical_load_cell_is_refused() {
    let m = decoupled_model();
    let only_fz = Sensors {
        enabled: [false, true, false, false],
    };
    let e = check_observability(&m, &only_fz).unwrap_err().to_string();
    println!("{e}");
    assert!(e.contains("unobservable"), "{e}");
    // the three fore-aft/pitch modes are named, with the sensors that would see them
    assert_eq!(e.matches("open-loop mode").count(), 3, "{e}");
    assert!(
        e.contains("use_seat_Fx") && e.contains("use_seat_My"),
        "{e}"
    );
    assert!(e.contains("use_theta1_dot"), "{e}");
    let err = design_observer(&m, &only_fz, &NoiseLevels::DEFAULT, 1e-3).unwrap_err();
    assert_eq!(err.to_string(), e);
    // adding the moment load cell makes it observable
    let fz_my = Sensors {
        enabled: [false, true, true, false],
    };
    check_observability(&m, &fz_my).expect("observable");
    design_observer(&m, &fz_my, &NoiseLevels::DEFAULT, 1e-3).expect("designable");
}

#[test]
fn bad_noise_levels_and_steps_are_refused() {
    let m = default_model();
    let mut n = NoiseLevels::DEFAULT;
    n.seat_travel = 0.0;
    let e = design_observer(&m, &Sensors::DEFAULT, &n, 1e-3)
        .unwrap_err()
        .to_string();
    assert!(e.contains("seat_travel"), "{e}");
    n = NoiseLevels::DEFAULT;
    n.acc = f64::NAN;
    assert!(design_observer(&m, &Sensors::DEFAULT, &n, 1e-3).is_err());
    for h in [0.0, -1e-3, f64::INFINITY] {
        let e = design_observer(&m, &Sensors::DEFAULT, &NoiseLevels::DEFAULT, h)
            .unwrap_err()
            .to_string();
        assert!(e.contains("step size"), "{e}");
    }
}

#[test]
fn observer_is_stable_over_step_sizes_and_the_filter_converges_to_one_design() {
    let m = default_model();
    let mut slowest = Vec::new();
    for h in [1e-4, 5e-4, 1e-3, 2e-3, 5e-3] {
        let o = design_observer(&m, &Sensors::DEFAULT, &NoiseLevels::DEFAULT, h).expect("ok");
        assert!(o.poles.iter().all(|p| p.norm() < 1.0));
        // continuous-time equivalent of the slowest pole
        slowest.push(o.poles[0].ln().re / h);
        // sorted by modulus, conjugates adjacent
        for w in o.poles.windows(2) {
            assert!(w[0].norm() >= w[1].norm() - 1e-15);
        }
    }
    println!("slowest observer pole, continuous equivalent (1/s): {slowest:?}");
    // same noise density at every h: the slowest filter mode barely moves
    let (lo, hi) = slowest
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &s| {
            (a.min(s), b.max(s))
        });
    assert!(hi - lo < 0.05 * lo.abs(), "{slowest:?}");
}

#[test]
fn designable_over_the_fmu_step_range() {
    // the FMU designs for 1 us ..= 50 ms (longer steps run in sub-steps)
    let m = default_model();
    let mut h = 1e-6_f64;
    while h <= 0.05 * (1.0 + 1e-12) {
        let o = design_observer(&m, &Sensors::DEFAULT, &NoiseLevels::DEFAULT, h)
            .unwrap_or_else(|e| panic!("h = {h}: {e}"));
        assert!(o.poles[0].norm() < 1.0);
        h *= 1.5;
    }
    design_observer(&m, &Sensors::DEFAULT, &NoiseLevels::DEFAULT, 0.05).expect("h = 50 ms");
}
