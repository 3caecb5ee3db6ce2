//! The model against the independent reference values of python/src/seatvib/data/reference.json and
//! docs/model.md section 5.

mod common;

use common::{apparent_mass, matrix, max_mixed_error, number, numbers, peaks, reference};
use seatvib_model::{LinearModel, Params, PARAMETERS};

/// Elementwise tolerance: |a - b| <= TOL * max(1, |b|).
const MATRIX_TOLERANCE: f64 = 1e-9;

fn default_model() -> LinearModel {
    LinearModel::new(&Params::DEFAULT).expect("the default parameter set is valid")
}

#[test]
fn default_parameters_equal_reference_exactly() {
    let reference = reference();
    let table = &reference["parameters"];
    let values = Params::DEFAULT.to_array();
    for (info, value) in PARAMETERS.iter().zip(values) {
        let expected = number(&table[info.name]);
        assert_eq!(value, expected, "parameter {}", info.name);
        assert_eq!(
            info.default, expected,
            "PARAMETERS default of {}",
            info.name
        );
    }
    let names: Vec<&str> = table
        .as_object()
        .expect("parameters is an object")
        .keys()
        .map(String::as_str)
        .collect();
    assert_eq!(names.len(), PARAMETERS.len());
}

#[test]
fn matrices_equal_reference() {
    let reference = reference();
    let model = default_model();
    let errors = [
        (
            "M",
            max_mixed_error(&model.m, &matrix::<5, 5>(&reference["M"])),
        ),
        (
            "K",
            max_mixed_error(&model.k, &matrix::<5, 5>(&reference["K"])),
        ),
        (
            "Kg",
            max_mixed_error(&model.kg, &matrix::<5, 5>(&reference["Kg"])),
        ),
        (
            "C",
            max_mixed_error(&model.c, &matrix::<5, 5>(&reference["C"])),
        ),
        (
            "Kb",
            max_mixed_error(&model.kb, &matrix::<5, 3>(&reference["Kb"])),
        ),
        (
            "Cb",
            max_mixed_error(&model.cb, &matrix::<5, 3>(&reference["Cb"])),
        ),
        (
            "A",
            max_mixed_error(&model.a, &matrix::<10, 10>(&reference["A"])),
        ),
        (
            "Bu",
            max_mixed_error(&model.bu, &matrix::<10, 3>(&reference["Bu"])),
        ),
        (
            "Bw",
            max_mixed_error(&model.bw, &matrix::<10, 6>(&reference["Bw"])),
        ),
    ];
    for (name, error) in errors {
        eprintln!("max |model - reference| / max(1, |reference|) for {name}: {error:.3e}");
        assert!(
            error <= MATRIX_TOLERANCE,
            "{name} differs from reference.json by {error:e}"
        );
    }
    assert_eq!(model.k, model.ks + model.kg);
}

#[test]
fn input_matrix_is_seat_then_actuator_columns() {
    let model = default_model();
    assert_eq!(model.b.fixed_columns::<6>(0), model.bw);
    assert_eq!(model.b.fixed_columns::<3>(6), model.bu);
}

#[test]
fn natural_frequencies_equal_reference_and_spec() {
    let reference = reference();
    let expected = numbers(&reference["undamped_natural_frequencies_Hz"]);
    let spec = [0.9452, 2.4492, 3.7681, 6.1743, 8.9778];
    let frequencies = default_model().natural_frequencies_hz();
    let mut worst: f64 = 0.0;
    for i in 0..5 {
        let relative = (frequencies[i] - expected[i]).abs() / expected[i];
        worst = worst.max(relative);
        assert!(
            relative <= 1e-6,
            "mode {i}: {} Hz vs {}",
            frequencies[i],
            expected[i]
        );
        assert!(
            (frequencies[i] - spec[i]).abs() <= 0.5e-4,
            "mode {i} vs SPEC {}",
            spec[i]
        );
    }
    eprintln!("natural frequencies: max relative error {worst:.3e}");
}

#[test]
fn open_loop_poles_equal_reference() {
    let reference = reference();
    let expected = reference["open_loop_poles"]
        .as_array()
        .expect("open_loop_poles is a list");
    assert_eq!(
        expected.len(),
        5,
        "reference lists the upper-half-plane poles"
    );
    let poles = default_model().open_loop_poles();
    let mut worst: f64 = 0.0;
    for (i, pole) in expected.iter().enumerate() {
        let (re, im) = (number(&pole["re"]), number(&pole["im"]));
        let modulus = re.hypot(im);
        let upper = poles[2 * i];
        let lower = poles[2 * i + 1];
        let error = (upper.re - re).hypot(upper.im - im) / modulus;
        worst = worst.max(error);
        assert!(error <= 1e-6, "pole {i}: {upper} vs {re} + {im}j");
        assert!(upper.im > 0.0, "upper-half-plane member first");
        assert_eq!(lower, upper.conj(), "pair {i} is conjugate");
        let fn_hz = modulus / (2.0 * std::f64::consts::PI);
        assert!((upper.norm() / (2.0 * std::f64::consts::PI) - fn_hz).abs() <= 1e-6 * fn_hz);
        let zeta = -upper.re / upper.norm();
        assert!(
            (zeta - number(&pole["zeta"])).abs() <= 1e-6,
            "damping ratio of pole {i}"
        );
        assert!(
            (fn_hz - number(&pole["fn_Hz"])).abs() <= 1e-6 * fn_hz,
            "natural frequency of pole {i}"
        );
    }
    eprintln!("open-loop poles: max relative error {worst:.3e}");
    for pair in poles.windows(2) {
        assert!(
            pair[0].norm() <= pair[1].norm() * (1.0 + 1e-12),
            "ordered by modulus"
        );
    }
}

#[test]
fn vertical_apparent_mass_tends_to_total_mass_at_low_frequency() {
    let model = default_model();
    let total = Params::DEFAULT.total_mass();
    let at_low_frequency = apparent_mass(&model, 1, 0.01);
    let relative = (at_low_frequency - total).abs() / total;
    eprintln!("vertical apparent mass at 0.01 Hz {at_low_frequency} kg, m_t {total} kg");
    assert!(relative <= 1e-5, "relative deviation {relative:e}");
    assert!((total - 57.76).abs() < 0.01);
}

#[test]
fn vertical_apparent_mass_equals_reference() {
    let reference = reference();
    let model = default_model();
    let expected = &reference["apparent_mass_z"];
    // reference.json's "static" value is the apparent mass at 0.2 Hz (SPEC's 57.9 kg).
    let at_0_2_hz = apparent_mass(&model, 1, 0.2);
    assert!((at_0_2_hz - number(&expected["static"])).abs() <= 1e-9 * at_0_2_hz);
    // The reference peak was sampled on a frequency grid: the model at exactly that
    // frequency must give exactly that value ...
    let (f_ref, peak_ref) = (number(&expected["f_peak"]), number(&expected["peak"]));
    let at_reference_frequency = apparent_mass(&model, 1, f_ref);
    assert!((at_reference_frequency - peak_ref).abs() <= 1e-9 * peak_ref);
    // ... and the true maximum is within the grid spacing.
    let (f_peak, peak) = peaks(|f| apparent_mass(&model, 1, f), 0.2, 20.0, 2000)
        .into_iter()
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .expect("a peak exists");
    eprintln!(
        "vertical apparent-mass peak {peak:.5} kg at {f_peak:.5} Hz; reference {peak_ref:.5} \
         kg at {f_ref:.5} Hz"
    );
    assert!((peak - peak_ref).abs() <= 1e-5 * peak_ref);
    assert!((f_peak - f_ref).abs() <= 0.01);
    // docs/model.md section 5: 81.3 kg at 4.77 Hz.
    assert!((peak - 81.3).abs() <= 0.005 * 81.3);
    assert!((f_peak - 4.77).abs() <= 0.02);
}

#[test]
fn fore_aft_apparent_mass_peaks_equal_reference() {
    let reference = reference();
    let model = default_model();
    let expected = reference["apparent_mass_x_peaks"]
        .as_array()
        .expect("apparent_mass_x_peaks is a list");
    let found = peaks(|f| apparent_mass(&model, 0, f), 0.2, 20.0, 2000);
    assert_eq!(found.len(), expected.len(), "peaks found: {found:?}");
    let spec = [(0.89, 124.9), (2.16, 24.0)];
    for ((&(f_peak, peak), reference_peak), (f_spec, mass_spec)) in
        found.iter().zip(expected).zip(spec)
    {
        let (f_ref, peak_ref) = (
            number(&reference_peak["f_Hz"]),
            number(&reference_peak["mass_kg"]),
        );
        eprintln!(
            "fore-aft apparent-mass peak {peak:.5} kg at {f_peak:.5} Hz; reference \
             {peak_ref:.5} kg at {f_ref:.5} Hz"
        );
        let at_reference_frequency = apparent_mass(&model, 0, f_ref);
        assert!((at_reference_frequency - peak_ref).abs() <= 1e-9 * peak_ref);
        assert!((peak - peak_ref).abs() <= 1e-5 * peak_ref);
        assert!((f_peak - f_ref).abs() <= 0.01);
        assert!((peak - mass_spec).abs() <= 0.005 * mass_spec);
        assert!((f_peak - f_spec).abs() <= 0.02);
    }
}
