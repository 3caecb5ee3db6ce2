//! The test vehicle's OSP-IS variable groups pass the writer's checks against its variable table
//! (the schema validation of the rendered file is in tests/python/test_osp.py).

use seatvib_model_description::{osp, render_osp_committed};

#[test]
fn osp_groups_are_valid_and_the_port_is_a_force_velocity_bond() {
    let desc = power_bond_vehicle::description();
    osp::check_groups(&desc, power_bond_vehicle::osp::VARIABLE_GROUPS).unwrap();
    let xml = render_osp_committed(&desc, power_bond_vehicle::osp::VARIABLE_GROUPS).unwrap();
    let port = xml
        .find("<LinearMechanicalPort name=\"chassis_port\">")
        .unwrap();
    let force = xml
        .find("<Variable ref=\"force\" unit=\"N\" axis=\"z\"/>")
        .unwrap();
    let velocity = xml
        .find("<Variable ref=\"velocity\" unit=\"m/s\" axis=\"z\"/>")
        .unwrap();
    assert!(port < force && force < velocity, "{xml}");
}
