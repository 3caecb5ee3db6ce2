//! The controller's FMI 3.0 description declares its pole lists as arrays and keeps the gain
//! K (a unit per column) as scalars.

use seatvib_fmi::fmi3::Fmi3Extras;
use seatvib_model_description::render_committed3;

#[test]
fn the_controller_poles_are_arrays() {
    let desc = controller_fmu::description();
    let extras = Fmi3Extras::of(&desc);
    let names: Vec<(&str, Vec<usize>)> = extras
        .arrays
        .iter()
        .map(|a| (a.name.as_str(), a.dims.clone()))
        .collect();
    assert_eq!(
        names,
        [
            ("pole_re", vec![10]),
            ("pole_im", vec![10]),
            ("cl_pole_re", vec![10]),
            ("cl_pole_im", vec![10]),
            // the observer's poles (feedback = observer, issue 15)
            ("obs_pole_re", vec![19]),
            ("obs_pole_im", vec![19]),
        ]
    );
    // K has a unit per column (N/m, N.s/m, N.m/rad, ...): it stays scalars.
    assert!(desc.variables.iter().any(|v| v.name == "K[1,1]"));
    let xml = render_committed3(&desc).unwrap();
    assert!(xml.contains("name=\"K[1,1]\" valueReference=\""));
    assert!(!xml.contains("name=\"pole_re[1]\""));
}
