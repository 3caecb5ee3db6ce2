//! The OSP-IS variable groups of `PolePlacementController` (Open Simulation Platform Interface
//! Specification 1.0): plain data, rendered by `seatvib-model-description` into
//! `PolePlacementController_OspModelDescription.xml` and checked there against the variable
//! table. The groups mirror the plant's (`plant_fmu::osp`) by name, so plant and controller
//! connect group to group: the body's states and the seat displacements in, the actuator port
//! out. Axes: X forward, Y to the left, Z up.

use seatvib_fmu_shared::ports::{
    GroupDecl, ACTUATOR_GROUPS, BODY_STATE_GROUPS, SEAT_DISPLACEMENT_GROUPS,
};

/// `(group name, OSP-IS type, members, axes)`: see `seatvib_fmu_shared::ports::GroupDecl`; the
/// seat-port, actuator-port and body-state groups are the shared ones of
/// `seatvib_fmu_shared::ports`.
pub const VARIABLE_GROUPS: &[GroupDecl] = seatvib_fmu_shared::variable_groups![
    ACTUATOR_GROUPS,
    BODY_STATE_GROUPS,
    SEAT_DISPLACEMENT_GROUPS,
];
