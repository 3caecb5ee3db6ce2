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
    ],
];
