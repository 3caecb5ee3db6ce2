//! The OSP-IS variable groups of `PowerBondVehicle` (plain data, rendered with the workspace's
//! OSP writer by `examples/package.rs` into `PowerBondVehicle_OspModelDescription.xml` next to
//! the .fmu, and checked there against the variable table).
//!
//! The chassis port is a power bond, `chassis_port` (LinearMechanicalPort: the force in, the
//! chassis velocity out). Every vertical quantity of this vehicle is positive DOWN (axis `z` of a
//! z-down frame), so its force bonds to the plant's `seat_load_on_vehicle_z_down` (Force group of
//! the same name) without a sign change, while its velocity is the opposite of the plant's
//! `seat_vz` (up +).

use seatvib_fmu_shared::ports::GroupDecl;

/// `(group name, OSP-IS type, members, axes)`: see `seatvib_fmu_shared::ports::GroupDecl` (no
/// seat port: this vehicle's chassis port is a power bond of its own).
pub const VARIABLE_GROUPS: &[GroupDecl] = seatvib_fmu_shared::variable_groups![[
    (
        "chassis_port",
        "LinearMechanicalPort",
        &["chassis_force", "chassis_velocity"],
        &[],
    ),
    ("chassis_force", "Force", &["force"], &["z"]),
    ("chassis_velocity", "LinearVelocity", &["velocity"], &["z"]),
    (
        "chassis_acceleration",
        "LinearAcceleration",
        &["acceleration"],
        &["z"],
    ),
    ("road", "LinearDisplacement", &["road_displacement"], &["z"]),
],];
