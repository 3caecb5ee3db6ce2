//! The OSP-IS variable groups of `HalfCarSeat` (Open Simulation Platform Interface
//! Specification 1.0): plain data, rendered by `seatvib-model-description` into
//! `HalfCarSeat_OspModelDescription.xml` and checked there against the variable table.
//!
//! The seat port mirrors the plant's (`plant_fmu::osp`) by name: per seat degree of freedom a
//! power bond (`seat_port_x`, `seat_port_z`: LinearMechanicalPort, the seat velocity out and
//! the occupant's load in, in the plant's convention, +X / +Z; `seat_pitch_port`:
//! AngularMechanicalPort) and the seat displacements out. Axes: X forward, Y to the left, Z
//! up; the body pitch (nose down +) is a rotation about +Y.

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
    // the body and axles
    ("body_heave", "LinearDisplacement", &["body_z"], &["z"]),
    (
        "body_rotation",
        "AngularDisplacement",
        &["body_pitch"],
        &["y"],
    ),
    (
        "front_axle_displacement",
        "LinearDisplacement",
        &["front_unsprung_z"],
        &["z"],
    ),
    (
        "rear_axle_displacement",
        "LinearDisplacement",
        &["rear_unsprung_z"],
        &["z"],
    ),
    // the road
    (
        "road_height_front",
        "LinearDisplacement",
        &["road_z_front"],
        &["z"],
    ),
    (
        "road_height_rear",
        "LinearDisplacement",
        &["road_z_rear"],
        &["z"],
    ),
    (
        "road_height_front_input",
        "LinearDisplacement",
        &["road_z"],
        &["z"],
    ),
    (
        "road_height_rear_input",
        "LinearDisplacement",
        &["road_z_rear_input"],
        &["z"],
    ),
];
