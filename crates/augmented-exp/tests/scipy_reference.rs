//! [`hold_exponential`] against `scipy.linalg.expm`: the controller observer's zero-order hold
//! at h = 1 ms (19 states, 6 inputs), whose F and G = [Ga, Gu] scripts/generate/dare_reference.py
//! computed with scipy into tests/data/dare_reference.json, from the plant matrices A, Bw, Bu of
//! python/src/seatvib/data/reference.json (the continuous model is rebuilt here as that script builds it:
//! x' = A x + Bw [ub; vb] + Bu u, ub' = vb, vb' = a - b, b' = 0; inputs [a; u]).

use nalgebra::SMatrix;
use seatvib_augmented_exp::hold_exponential;
use serde_json::Value;

/// Reads a JSON file of the repository, `relative` to its root.
fn read(relative: &str) -> Value {
    let path = format!("{}/../../{relative}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn matrix<const R: usize, const C: usize>(v: &Value) -> SMatrix<f64, R, C> {
    let rows = v.as_array().expect("a list of rows");
    assert_eq!(rows.len(), R);
    SMatrix::from_fn(|i, j| {
        let row = rows[i].as_array().expect("a row");
        assert_eq!(row.len(), C);
        row[j].as_f64().expect("a number")
    })
}

#[test]
fn observer_zero_order_hold_matches_scipy_expm() {
    let plant = read("python/src/seatvib/data/reference.json");
    let observer = &read("tests/data/dare_reference.json")["observer_default_h1ms"];
    let a: SMatrix<f64, 10, 10> = matrix(&plant["A"]);
    let bw: SMatrix<f64, 10, 6> = matrix(&plant["Bw"]);
    let bu: SMatrix<f64, 10, 3> = matrix(&plant["Bu"]);
    let mut ac = SMatrix::<f64, 19, 19>::zeros();
    ac.fixed_view_mut::<10, 10>(0, 0).copy_from(&a);
    ac.fixed_view_mut::<10, 6>(0, 10).copy_from(&bw);
    let mut bc = SMatrix::<f64, 19, 6>::zeros();
    for i in 0..3 {
        ac[(10 + i, 13 + i)] = 1.0;
        ac[(13 + i, 16 + i)] = -1.0;
        bc[(13 + i, i)] = 1.0;
    }
    bc.fixed_view_mut::<10, 3>(0, 3).copy_from(&bu);
    let h = observer["h"].as_f64().expect("h");
    let e = hold_exponential::<19, 6, 25>(&ac, &bc, h, 0.0).expect("finite");
    let f_ref: SMatrix<f64, 19, 19> = matrix(&observer["F"]);
    let ga_ref: SMatrix<f64, 19, 3> = matrix(&observer["Ga"]);
    let gu_ref: SMatrix<f64, 19, 3> = matrix(&observer["Gu"]);
    let f = e.fixed_view::<19, 19>(0, 0);
    let ga = e.fixed_view::<19, 3>(0, 19);
    let gu = e.fixed_view::<19, 3>(0, 22);
    // relative to each block's largest entry: both are Pade exponentials of the same matrix
    for (name, got, want) in [
        ("F", (f - f_ref).amax(), f_ref.amax()),
        ("Ga", (ga - ga_ref).amax(), ga_ref.amax()),
        ("Gu", (gu - gu_ref).amax(), gu_ref.amax()),
    ] {
        assert!(
            got <= 1e-13 * want,
            "{name}: max difference {got:e} of {want:e}"
        );
    }
    // the bottom block rows are [0, I]
    assert_eq!(e.fixed_view::<6, 19>(19, 0).amax(), 0.0);
    assert_eq!(
        e.fixed_view::<6, 6>(19, 19),
        SMatrix::<f64, 6, 6>::identity()
    );
}
