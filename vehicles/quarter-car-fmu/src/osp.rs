//! The OSP-IS variable groups of `QuarterCarSeat` (Open Simulation Platform Interface
//! Specification 1.0): plain data, rendered by `seatvib-model-description` into
//! `QuarterCarSeat_OspModelDescription.xml` and checked there against the variable table.
//!
//! The seat port mirrors the plant's (`plant_fmu::osp`) by name: per seat degree of freedom a
//! power bond (`seat_port_x`, `seat_port_z`: LinearMechanicalPort, the seat velocity out and
//! the occupant's load in, in the plant's convention, +X / +Z; `seat_pitch_port`:
//! AngularMechanicalPort) and the seat displacements out. Axes: X forward, Y to the left, Z
//! up. The fore-and-aft and pitch members are 0 / unused in a quarter car, but declared, so
//! the port is the same for every vehicle.

/// `(group name, OSP-IS type, members, axes)`: see `seatvib_model_description::GroupDecl`.
pub const VARIABLE_GROUPS: &[(&str, &str, &[&str], &[&str])] = &[
    (
        "seat_port_x",
        "LinearMechanicalPort",
        &["seat_load_x", "seat_velocity_x"],
        &[],
    ),
    ("seat_load_x", "Force", &["seat_Fx"], &["x"]),
    ("seat_velocity_x", "LinearVelocity", &["seat_vx"], &["x"]),
    (
        "seat_port_z",
        "LinearMechanicalPort",
        &["seat_load_z", "seat_velocity_z"],
        &[],
    ),
    ("seat_load_z", "Force", &["seat_Fz"], &["z"]),
    ("seat_velocity_z", "LinearVelocity", &["seat_vz"], &["z"]),
    (
        "seat_pitch_port",
        "AngularMechanicalPort",
        &["seat_moment", "seat_pitch_velocity"],
        &[],
    ),
    ("seat_moment", "Torque", &["seat_My"], &["y"]),
    (
        "seat_pitch_velocity",
        "AngularVelocity",
        &["seat_pitch_rate"],
        &["y"],
    ),
    (
        "seat_displacement_x",
        "LinearDisplacement",
        &["seat_x"],
        &["x"],
    ),
    (
        "seat_displacement_z",
        "LinearDisplacement",
        &["seat_z"],
        &["z"],
    ),
    (
        "seat_rotation",
        "AngularDisplacement",
        &["seat_pitch"],
        &["y"],
    ),
    (
        "seat_acceleration",
        "LinearAcceleration",
        &["seat_ax", "seat_az"],
        &["x", "z"],
    ),
    (
        "seat_pitch_acceleration",
        "AngularAcceleration",
        &["seat_pitch_acc"],
        &["y"],
    ),
    // the vehicle's own motion and the road
    (
        "sprung_mass_displacement",
        "LinearDisplacement",
        &["sprung_z"],
        &["z"],
    ),
    (
        "sprung_mass_acceleration",
        "LinearAcceleration",
        &["sprung_az"],
        &["z"],
    ),
    (
        "unsprung_mass_displacement",
        "LinearDisplacement",
        &["unsprung_z"],
        &["z"],
    ),
    (
        "road_height",
        "LinearDisplacement",
        &["road_z_front"],
        &["z"],
    ),
    (
        "road_height_input",
        "LinearDisplacement",
        &["road_z"],
        &["z"],
    ),
];
