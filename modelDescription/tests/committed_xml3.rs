//! The committed `modelDescription/fmi3/<ID>.xml` files are exactly what the FMI 3.0 writer
//! produces from the FMU crates' variable tables (with [`COMMITTED_DATE`]), and they agree
//! with the FMI 2.0 description of the same table where the two standards say the same.

use seatvib_fmi::fmi3::Fmi3Extras;
use seatvib_model_description::{fmus, render_committed3, COMMITTED_DATE};

#[test]
fn committed_fmi3_xml_is_up_to_date() {
    let mut stale = Vec::new();
    for id in fmus::IDS {
        let (desc, _) = fmus::lookup(id).expect("every listed FMU has a description");
        let xml = render_committed3(&desc).unwrap_or_else(|e| panic!("{id}: {e}"));
        assert!(xml.contains(&format!("generationDateAndTime=\"{COMMITTED_DATE}\"")));
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("fmi3")
            .join(format!("{id}.xml"));
        match std::fs::read_to_string(&path) {
            Ok(committed) if committed == xml => {}
            Ok(_) => stale.push(format!("{} differs", path.display())),
            Err(e) => stale.push(format!("{} unreadable: {e}", path.display())),
        }
    }
    assert!(
        stale.is_empty(),
        "{}\nregenerate with: cargo run -p seatvib-model-description --bin seatvib-fmu -- update-xml",
        stale.join("\n")
    );
}

#[test]
fn fmi3_xml_keeps_the_fmi2_value_references_and_token() {
    for id in fmus::IDS {
        let (desc, _) = fmus::lookup(id).unwrap();
        let xml = render_committed3(&desc).unwrap();
        assert!(xml.contains(&format!("instantiationToken=\"{}\"", desc.guid)));
        let extras = Fmi3Extras::of(&desc);
        for (vr, v) in desc.variables.iter().enumerate() {
            // A scalar keeps its FMI 2.0 value reference; an array element is read through
            // its array.
            let needle = match extras.array_of(vr) {
                Some(a) => format!("name=\"{}\" valueReference=\"{}\"", a.name, a.vr),
                None => format!(
                    "name=\"{}\" valueReference=\"{vr}\"",
                    v.name.replace('"', "&quot;")
                ),
            };
            assert!(xml.contains(&needle), "{id}: {needle} missing");
        }
        assert!(xml.contains(&format!("name=\"time\" valueReference=\"{}\"", extras.time)));
        assert_eq!(
            xml.matches("<EventIndicator ").count(),
            usize::from(desc.capabilities.event_indicators > 0)
        );
        // One ContinuousStateDerivative per state; each derivative names its state's
        // value reference.
        assert_eq!(
            xml.matches("<ContinuousStateDerivative ").count(),
            desc.derivatives.len()
        );
        for (&d, &s) in desc.derivatives.iter().zip(&desc.states) {
            let name = &desc.variables[d].name;
            let line = xml
                .lines()
                .find(|l| l.contains(&format!("name=\"{name}\" ")))
                .unwrap();
            assert!(
                line.contains(&format!("derivative=\"{s}\"")),
                "{id}: {line}"
            );
        }
    }
}

#[test]
fn terminals_follow_the_ports() {
    use seatvib_model_description::{render_terminals, terminals::ports_of};
    for id in fmus::IDS {
        let (desc, _) = fmus::lookup(id).unwrap();
        let role = fmus::FMUS.iter().find(|f| f.id == *id).unwrap().role;
        let names: Vec<&str> = ports_of(&desc).iter().map(|p| p.name).collect();
        let expected: &[&str] = match role {
            "plant" => &["seat", "actuator"],
            "controller" => &["actuator"],
            _ => &["seat"],
        };
        assert_eq!(names, expected, "{id}");
        let xml = render_terminals(&desc).unwrap();
        for p in ports_of(&desc) {
            for m in p.members {
                assert!(xml.contains(&format!("variableName=\"{m}\" memberName=\"{m}\"")));
            }
        }
    }
}

#[test]
fn the_controller_poles_are_arrays() {
    let (desc, _) = fmus::lookup("PolePlacementController").unwrap();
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
