//! Shared helpers of the integration tests: the reference file and complex frequency response.

#![allow(dead_code)]

use nalgebra::{Complex, SMatrix, SVector};
use seatvib_model::{InputVec, LinearModel, Vec10};
use serde_json::Value;

/// Path of the independent reference values (computed outside this crate; copied into the
/// repository with their provenance: tests/data/README.md).
pub const REFERENCE_PATH: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../python/src/seatvib/data/reference.json"
);

/// The parsed reference file. Panics with a clear message if it is missing: the tests must
/// not pass silently without it.
pub fn reference() -> Value {
    let text = std::fs::read_to_string(REFERENCE_PATH).unwrap_or_else(|e| {
        panic!(
            "cannot read the model reference file {REFERENCE_PATH}: {e}. It is \
             python/src/seatvib/data/reference.json of this repository (see tests/data/README.md)"
        )
    });
    serde_json::from_str(&text)
        .unwrap_or_else(|e| panic!("{REFERENCE_PATH} is not valid JSON: {e}"))
}

/// A number from the reference.
pub fn number(value: &Value) -> f64 {
    value
        .as_f64()
        .unwrap_or_else(|| panic!("expected a number in reference.json, found {value}"))
}

/// A list of numbers from the reference.
pub fn numbers(value: &Value) -> Vec<f64> {
    value
        .as_array()
        .unwrap_or_else(|| panic!("expected an array in reference.json, found {value}"))
        .iter()
        .map(number)
        .collect()
}

/// A row-major R x C matrix from the reference (a list of rows).
pub fn matrix<const R: usize, const C: usize>(value: &Value) -> SMatrix<f64, R, C> {
    let rows = value
        .as_array()
        .unwrap_or_else(|| panic!("expected a matrix (list of rows) in reference.json"));
    assert_eq!(
        rows.len(),
        R,
        "reference matrix has {} rows, expected {R}",
        rows.len()
    );
    let mut m = SMatrix::<f64, R, C>::zeros();
    for (i, row) in rows.iter().enumerate() {
        let row = numbers(row);
        assert_eq!(
            row.len(),
            C,
            "reference matrix row {i} has {} columns, expected {C}",
            row.len()
        );
        for (j, x) in row.into_iter().enumerate() {
            m[(i, j)] = x;
        }
    }
    m
}

/// Largest elementwise error |a - b| / max(1, |b|).
pub fn max_mixed_error<const R: usize, const C: usize>(
    a: &SMatrix<f64, R, C>,
    b: &SMatrix<f64, R, C>,
) -> f64 {
    a.iter()
        .zip(b.iter())
        .map(|(x, y)| (x - y).abs() / y.abs().max(1.0))
        .fold(0.0, f64::max)
}

/// Seat direction of a frequency response: 0 fore-aft (xs), 1 vertical (zs), 2 pitch (thetas).
pub type SeatAxis = usize;

/// Complex response at frequency `f_hz` to a unit harmonic seat displacement along `axis`:
/// solves (s^2 M + s C + K) q = (Kb + s Cb) e_axis with s = j 2 pi f, and returns the complex
/// state x = [q; s q] and input v = [e; s e; 0].
pub fn harmonic_response(
    model: &LinearModel,
    axis: SeatAxis,
    f_hz: f64,
) -> (SVector<Complex<f64>, 10>, SVector<Complex<f64>, 9>) {
    let s = Complex::new(0.0, 2.0 * std::f64::consts::PI * f_hz);
    let to_c = |m: &SMatrix<f64, 5, 5>| m.map(|x| Complex::new(x, 0.0));
    let dynamic_stiffness = to_c(&model.m) * (s * s) + to_c(&model.c) * s + to_c(&model.k);
    let mut rhs = SVector::<Complex<f64>, 5>::zeros();
    for i in 0..5 {
        rhs[i] = Complex::new(model.kb[(i, axis)], 0.0) + s * model.cb[(i, axis)];
    }
    let q = dynamic_stiffness
        .lu()
        .solve(&rhs)
        .expect("dynamic stiffness is regular off the poles");
    let mut x = SVector::<Complex<f64>, 10>::zeros();
    let mut v = SVector::<Complex<f64>, 9>::zeros();
    for i in 0..5 {
        x[i] = q[i];
        x[i + 5] = s * q[i];
    }
    v[axis] = Complex::new(1.0, 0.0);
    v[axis + 3] = s;
    (x, v)
}

/// Apparent mass |F_axis / seat acceleration| [kg] for a seat translation along `axis`
/// (0 or 1), using the model's `seat_loads` on the real and imaginary parts (it is linear).
pub fn apparent_mass(model: &LinearModel, axis: SeatAxis, f_hz: f64) -> f64 {
    let (x, v) = harmonic_response(model, axis, f_hz);
    let re_x: Vec10 = x.map(|c| c.re);
    let im_x: Vec10 = x.map(|c| c.im);
    let re_v: InputVec = v.map(|c| c.re);
    let im_v: InputVec = v.map(|c| c.im);
    let load = Complex::new(
        model.seat_loads(&re_x, &re_v)[axis],
        model.seat_loads(&im_x, &im_v)[axis],
    );
    let omega = 2.0 * std::f64::consts::PI * f_hz;
    load.norm() / (omega * omega)
}

/// Local maximum of `f` in [lo, hi] by golden-section search, returning (argmax, max).
pub fn golden_max(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> (f64, f64) {
    let r = (5f64.sqrt() - 1.0) / 2.0;
    let mut a = hi - r * (hi - lo);
    let mut b = lo + r * (hi - lo);
    let (mut fa, mut fb) = (f(a), f(b));
    while hi - lo > 1e-10 {
        if fa > fb {
            hi = b;
            b = a;
            fb = fa;
            a = hi - r * (hi - lo);
            fa = f(a);
        } else {
            lo = a;
            a = b;
            fa = fb;
            b = lo + r * (hi - lo);
            fb = f(b);
        }
    }
    let x = 0.5 * (lo + hi);
    (x, f(x))
}

/// All local maxima of `f` on a grid over [lo, hi] with `n` points, refined by golden section.
pub fn peaks(f: impl Fn(f64) -> f64 + Copy, lo: f64, hi: f64, n: usize) -> Vec<(f64, f64)> {
    let step = (hi - lo) / (n - 1) as f64;
    let values: Vec<f64> = (0..n).map(|i| f(lo + step * i as f64)).collect();
    let mut found = Vec::new();
    for i in 1..n - 1 {
        if values[i] > values[i - 1] && values[i] >= values[i + 1] {
            let centre = lo + step * i as f64;
            found.push(golden_max(f, centre - step, centre + step));
        }
    }
    found
}
