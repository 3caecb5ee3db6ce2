//! The OSP-IS variable groups of `PolePlacementController` (Open Simulation Platform Interface
//! Specification 1.0): plain data, rendered by `seatvib-model-description` into
//! `PolePlacementController_OspModelDescription.xml` and checked there against the variable
//! table. The groups mirror the plant's (`plant_fmu::osp`) by name, so plant and controller
//! connect group to group: the body's states and the seat displacements in, the actuator port
//! out. Axes: X forward, Y to the left, Z up.

/// `(group name, OSP-IS type, members, axes)`: see `seatvib_model_description::GroupDecl`.
pub const VARIABLE_GROUPS: &[(&str, &str, &[&str], &[&str])] = &[
    // the actuator port (to the plant)
    ("actuator_force", "Force", &["Fx", "Fz"], &["x", "z"]),
    ("actuator_moment", "Torque", &["My"], &["y"]),
    // the plant's states
    (
        "pelvis_displacement",
        "LinearDisplacement",
        &["x1", "z1"],
        &["x", "z"],
    ),
    (
        "pelvis_velocity",
        "LinearVelocity",
        &["x1_dot", "z1_dot"],
        &["x", "z"],
    ),
    ("trunk_pitch", "AngularDisplacement", &["theta1"], &["y"]),
    (
        "trunk_pitch_rate",
        "AngularVelocity",
        &["theta1_dot"],
        &["y"],
    ),
    ("head_pitch", "AngularDisplacement", &["theta2"], &["y"]),
    (
        "head_pitch_rate",
        "AngularVelocity",
        &["theta2_dot"],
        &["y"],
    ),
    ("viscera_displacement", "LinearDisplacement", &["s3"], &[]),
    ("viscera_velocity", "LinearVelocity", &["s3_dot"], &[]),
    // the seat displacements (from the vehicle)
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
];
