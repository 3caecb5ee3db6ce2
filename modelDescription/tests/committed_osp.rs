//! The committed `modelDescription/<ID>_OspModelDescription.xml` files are exactly what the OSP
//! writer produces from the FMU crates' `osp::VARIABLE_GROUPS` and variable tables, and every
//! FMU's groups pass the checks (names, causalities, units). The schema validation of these
//! files is in `tests/python/test_osp.py` (lxml against the OSP-IS XSD).

use seatvib_model_description::{fmus, osp, render_osp_committed};

#[test]
fn committed_osp_model_descriptions_are_up_to_date() {
    let mut stale = Vec::new();
    for id in fmus::IDS {
        let (desc, _) = fmus::lookup(id).expect("every listed FMU has a description");
        let groups = fmus::osp_groups(id).expect("every listed FMU declares OSP groups");
        let xml = render_osp_committed(&desc, groups).unwrap_or_else(|e| panic!("{id}: {e}"));
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join(format!("{id}_OspModelDescription.xml"));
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
fn every_fmu_declares_the_seat_port_and_its_groups_pass_the_checks() {
    for id in fmus::IDS {
        let (desc, _) = fmus::lookup(id).unwrap();
        let groups = fmus::osp_groups(id).unwrap();
        osp::check_groups(&desc, groups).unwrap_or_else(|e| panic!("{id}:\n{e}"));
        let role = fmus::FMUS.iter().find(|f| f.id == *id).unwrap().role;
        let names: Vec<&str> = groups.iter().map(|g| g.0).collect();
        let want: &[&str] = match role {
            "controller" => &["actuator_force", "actuator_moment", "seat_displacement_z"],
            _ => &[
                "seat_port_x",
                "seat_port_z",
                "seat_pitch_port",
                "seat_displacement_z",
            ],
        };
        for w in want {
            assert!(names.contains(w), "{id} ({role}) has no group {w}");
        }
    }
}
