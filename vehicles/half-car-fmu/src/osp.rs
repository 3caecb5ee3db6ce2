//! The OSP-IS variable groups of `HalfCarSeat` (Open Simulation Platform Interface
//! Specification 1.0): plain data, rendered by `seatvib-model-description` into
//! `HalfCarSeat_OspModelDescription.xml` and checked there against the variable table.
//!
//! The seat port mirrors the plant's (`plant_fmu::osp`) by name: per seat degree of freedom a
//! power bond (`seat_port_x`, `seat_port_z`: LinearMechanicalPort, the seat velocity out and
//! the occupant's load in, in the plant's convention, +X / +Z; `seat_pitch_port`:
//! AngularMechanicalPort) and the seat displacements out. Axes: X forward, Y to the left, Z
//! up; the body pitch (nose down +) is a rotation about +Y.

use seatvib_fmu_shared::ports::{
    GroupDecl, SEAT_ACCELERATION_GROUPS, SEAT_DISPLACEMENT_GROUPS, SEAT_POWER_BOND_GROUPS,
};

/// `(group name, OSP-IS type, members, axes)`: see `seatvib_fmu_shared::ports::GroupDecl`; the
/// seat-port, actuator-port and body-state groups are the shared ones of
/// `seatvib_fmu_shared::ports`.
pub const VARIABLE_GROUPS: &[GroupDecl] = seatvib_fmu_shared::variable_groups![
    SEAT_POWER_BOND_GROUPS,
    SEAT_DISPLACEMENT_GROUPS,
    SEAT_ACCELERATION_GROUPS,
    [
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
    ],
];
