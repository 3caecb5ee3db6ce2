//! The OSP-IS variable groups of `SeatedBody5DOF` (Open Simulation Platform Interface
//! Specification 1.0): plain data, rendered by `seatvib-model-description` into
//! `SeatedBody5DOF_OspModelDescription.xml` and checked there against the variable table
//! (unknown names, causalities, units).
//!
//! Axes: X forward, Y to the left, Z up; pitch (forward lean) is a rotation about +Y.
//!
//! - The seat port, one power bond per seat degree of freedom: `seat_port_x`, `seat_port_z`
//!   (LinearMechanicalPort: the body's load on the seat out, the seat velocity in) and
//!   `seat_pitch_port` (AngularMechanicalPort: the pitch moment out, the pitch rate in). The
//!   loads are in the plant's convention: the dynamic load of the body on the seat along
//!   +X / +Z / +pitch (a vehicle whose force input is positive down needs the opposite sign).
//! - The seat displacements the plant also takes (`seat_displacement_x`,
//!   `seat_displacement_z`, `seat_rotation`).
//! - The actuator port: `actuator_force` (Fx, Fz) and `actuator_moment` (My), inputs from the
//!   controller.
//! - The occupant's load in a vehicle frame with z down (x forward, y right, z down, pitch
//!   nose-up positive; the axes below are that frame's): `seat_load_on_vehicle_x`,
//!   `seat_load_on_vehicle_z_down` (Force) and `seat_moment_on_vehicle` (Torque), for a vehicle
//!   whose force input is positive down (a power-bond chassis: connect its Force group to
//!   `seat_load_on_vehicle_z_down`, no sign adapter); and the seat displacements the plant
//!   integrates itself in `seat_input = velocity` (`seat_integrated_*`).
//! - The body's states (the controller's inputs) per body: seat contact point P1
//!   (`pelvis_displacement`, `pelvis_velocity`), trunk and head pitch, viscera; their
//!   accelerations and the head point's.

use seatvib_fmu_shared::ports::{
    GroupDecl, ACTUATOR_GROUPS, BODY_STATE_GROUPS, SEAT_DISPLACEMENT_GROUPS, SEAT_POWER_BOND_GROUPS,
};

/// `(group name, OSP-IS type, members, axes)`: see `seatvib_fmu_shared::ports::GroupDecl`; the
/// seat-port, actuator-port and body-state groups are the shared ones of
/// `seatvib_fmu_shared::ports`.
pub const VARIABLE_GROUPS: &[GroupDecl] = seatvib_fmu_shared::variable_groups![
    SEAT_POWER_BOND_GROUPS,
    SEAT_DISPLACEMENT_GROUPS,
    [
        // the occupant's load in the z-down vehicle frame
        (
            "seat_load_on_vehicle_x",
            "Force",
            &["seat_load_on_vehicle_x"],
            &["x"],
        ),
        (
            "seat_load_on_vehicle_z_down",
            "Force",
            &["seat_load_on_vehicle_z_down"],
            &["z"],
        ),
        (
            "seat_moment_on_vehicle",
            "Torque",
            &["seat_load_on_vehicle_My_nose_up"],
            &["y"],
        ),
        // the seat displacements integrated from the velocities (seat_input = velocity)
        (
            "seat_integrated_displacement_x",
            "LinearDisplacement",
            &["seat_x_integrated"],
            &["x"],
        ),
        (
            "seat_integrated_displacement_z",
            "LinearDisplacement",
            &["seat_z_integrated"],
            &["z"],
        ),
        (
            "seat_integrated_rotation",
            "AngularDisplacement",
            &["seat_pitch_integrated"],
            &["y"],
        ),
    ],
    ACTUATOR_GROUPS,
    BODY_STATE_GROUPS,
    [
        // accelerations
        (
            "pelvis_acceleration",
            "LinearAcceleration",
            &["x1_ddot", "z1_ddot"],
            &["x", "z"],
        ),
        (
            "trunk_pitch_acceleration",
            "AngularAcceleration",
            &["theta1_ddot"],
            &["y"],
        ),
        (
            "head_pitch_acceleration",
            "AngularAcceleration",
            &["theta2_ddot"],
            &["y"],
        ),
        (
            "viscera_acceleration",
            "LinearAcceleration",
            &["s3_ddot"],
            &[],
        ),
        (
            "head_acceleration",
            "LinearAcceleration",
            &["head_ax", "head_az"],
            &["x", "z"],
        ),
    ],
];
