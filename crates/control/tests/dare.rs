//! `solve_discrete_are`, `kalman_predictor` and the observer design against scipy
//! (tests/data/dare_reference.json, written by scripts/generate/dare_reference.py: scipy's
//! solve_discrete_are on two random problems and on the observer problem built independently in
//! numpy from python/src/seatvib/data/reference.json).

use nalgebra::SMatrix;
use seatvib_control::observer::{kalman_problem, N_ESTIMATOR, N_MEASUREMENTS};
use seatvib_control::{
    design_observer, kalman_predictor, lu_solve, solve_discrete_are, spectral_radius_bound,
    NoiseLevels, Sensors,
};
use seatvib_model::{LinearModel, Params};
use serde_json::Value;

const PATH: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../tests/data/dare_reference.json"
);

fn reference() -> Value {
    let text = std::fs::read_to_string(PATH).unwrap_or_else(|e| {
        panic!("cannot read {PATH}: {e} (run scripts/generate/dare_reference.py)")
    });
    serde_json::from_str(&text).expect("valid JSON")
}

fn matrix<const R: usize, const C: usize>(v: &Value) -> SMatrix<f64, R, C> {
    let rows = v.as_array().expect("rows");
    assert_eq!(rows.len(), R, "row count");
    SMatrix::from_fn(|i, j| {
        let row = rows[i].as_array().expect("row");
        assert_eq!(row.len(), C, "column count");
        row[j].as_f64().expect("number")
    })
}

fn rel<const R: usize, const C: usize>(a: &SMatrix<f64, R, C>, b: &SMatrix<f64, R, C>) -> f64 {
    (a - b).norm() / b.norm()
}

fn random_case<const N: usize, const M: usize>(case: &Value) {
    let a: SMatrix<f64, N, N> = matrix(&case["a"]);
    let b: SMatrix<f64, N, M> = matrix(&case["b"]);
    let q: SMatrix<f64, N, N> = matrix(&case["q"]);
    let r: SMatrix<f64, M, M> = matrix(&case["r"]);
    let want: SMatrix<f64, N, N> = matrix(&case["x"]);
    let x = solve_discrete_are(&a, &b, &q, &r).expect("solvable");
    let e = rel(&x, &want);
    println!("{N}x{M}: |X - X_scipy| / |X_scipy| = {e:.2e}");
    assert!(e < 1e-10, "{e}");
    assert!(
        spectral_radius_bound(&a) > 1.0,
        "the case should be open-loop unstable"
    );
}

/// Relative residual of the filter equation P = F P F^T - F P H^T (H P H^T + R)^-1 H P F^T + Q.
fn residual(
    f: &SMatrix<f64, N_ESTIMATOR, N_ESTIMATOR>,
    h: &SMatrix<f64, N_MEASUREMENTS, N_ESTIMATOR>,
    q: &SMatrix<f64, N_ESTIMATOR, N_ESTIMATOR>,
    r: &SMatrix<f64, N_MEASUREMENTS, N_MEASUREMENTS>,
    p: &SMatrix<f64, N_ESTIMATOR, N_ESTIMATOR>,
) -> f64 {
    let s = h * p * h.transpose() + r;
    let k = lu_solve(&s, &(h * p * f.transpose())).expect("regular");
    let res = f * p * f.transpose() - f * p * h.transpose() * k + q - p;
    res.norm() / p.norm()
}

#[test]
fn random_problems_equal_scipy() {
    let r = reference();
    random_case::<4, 2>(&r["random_4x2"]);
    random_case::<6, 3>(&r["random_6x3"]);
}

#[test]
fn observer_problem_and_gain_equal_numpy_scipy() {
    let r = &reference()["observer_default_h1ms"];
    let model = LinearModel::new(&Params::DEFAULT).expect("default");
    let h = r["h"].as_f64().expect("h");
    let p = kalman_problem(&model, &Sensors::DEFAULT, &NoiseLevels::DEFAULT, h).expect("problem");
    let f: SMatrix<f64, N_ESTIMATOR, N_ESTIMATOR> = matrix(&r["F"]);
    let hm: SMatrix<f64, N_MEASUREMENTS, N_ESTIMATOR> = matrix(&r["H"]);
    let q: SMatrix<f64, N_ESTIMATOR, N_ESTIMATOR> = matrix(&r["Q"]);
    let rr: SMatrix<f64, N_MEASUREMENTS, N_MEASUREMENTS> = matrix(&r["R"]);
    let ga: SMatrix<f64, N_ESTIMATOR, 3> = matrix(&r["Ga"]);
    let gu: SMatrix<f64, N_ESTIMATOR, 3> = matrix(&r["Gu"]);
    for (name, e) in [
        ("F", rel(&p.f, &f)),
        ("H", rel(&p.h_matrix, &hm)),
        ("Q", rel(&p.q, &q)),
        ("R", rel(&p.r, &rr)),
        ("Ga", rel(&p.g_acc, &ga)),
        ("Gu", rel(&p.g_force, &gu)),
    ] {
        println!("{name}: relative difference from numpy {e:.2e}");
        assert!(e < 1e-10, "{name}: {e}");
    }
    let want_p: SMatrix<f64, N_ESTIMATOR, N_ESTIMATOR> = matrix(&r["P"]);
    let want_l: SMatrix<f64, N_ESTIMATOR, N_MEASUREMENTS> = matrix(&r["L"]);
    // the solver on the reference's own matrices
    let (pp, l) = kalman_predictor(&f, &hm, &q, &rr).expect("solvable");
    let (ep, el) = (rel(&pp, &want_p), rel(&l, &want_l));
    // The slowest filter mode has |z| = 0.99988, so the equation is ill conditioned: an error
    // r in the residual moves P by about r / (1 - |z|^2) ~ 4e3 r. Both solutions are judged by
    // their residual; they must agree within what scipy's own residual allows.
    let (res_own, res_scipy) = (
        residual(&f, &hm, &q, &rr, &pp),
        residual(&f, &hm, &q, &rr, &want_p),
    );
    println!(
        "P vs scipy {ep:.2e}, L vs scipy {el:.2e}; relative residual: ours {res_own:.2e}, scipy \
         {res_scipy:.2e}"
    );
    assert!(
        res_own <= res_scipy.max(1e-10),
        "residual {res_own:.2e} worse than scipy's"
    );
    assert!(ep < 1e-5 && el < 1e-6, "P {ep:.2e}, L {el:.2e}");
    // the whole design
    let obs = design_observer(&model, &Sensors::DEFAULT, &NoiseLevels::DEFAULT, h).expect("ok");
    let ed = rel(&obs.l, &want_l);
    println!("design_observer L vs scipy {ed:.2e}");
    assert!(ed < 1e-6);
    let want_abs: Vec<f64> = r["poles_abs_sorted"]
        .as_array()
        .expect("poles")
        .iter()
        .map(|v| v.as_f64().expect("number"))
        .collect();
    for (i, (p, w)) in obs.poles.iter().zip(&want_abs).enumerate() {
        assert!((p.norm() - w).abs() <= 1e-9, "pole {i}: |{p}| vs scipy {w}");
    }
}

#[test]
fn lu_solve_and_refusals() {
    let a = SMatrix::<f64, 3, 3>::new(0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 3.0, 0.0, 1.0);
    let b = SMatrix::<f64, 3, 1>::new(1.0, 2.0, 3.0);
    let x = lu_solve(&a, &b).expect("regular");
    assert!((a * x - b).norm() < 1e-14);
    assert!(lu_solve(
        &SMatrix::<f64, 2, 2>::new(1.0, 2.0, 2.0, 4.0),
        &b.fixed_rows::<2>(0).into_owned()
    )
    .is_none());
    // singular R, non-finite A, and a mode neither reachable nor stable
    let a2 = SMatrix::<f64, 2, 2>::new(1.5, 0.0, 0.0, 0.5);
    let b2 = SMatrix::<f64, 2, 1>::new(0.0, 1.0);
    let q2 = SMatrix::<f64, 2, 2>::identity();
    let r2 = SMatrix::<f64, 1, 1>::new(1.0);
    let e = solve_discrete_are(&a2, &b2, &q2, &r2)
        .unwrap_err()
        .to_string();
    assert!(e.contains("stabiliz") || e.contains("converge"), "{e}");
    let e = solve_discrete_are(&a2, &b2, &q2, &SMatrix::<f64, 1, 1>::new(0.0))
        .unwrap_err()
        .to_string();
    assert!(e.contains("R is singular"), "{e}");
    let mut bad = a2;
    bad[(0, 1)] = f64::NAN;
    assert!(solve_discrete_are(&bad, &b2, &q2, &r2).is_err());
}
