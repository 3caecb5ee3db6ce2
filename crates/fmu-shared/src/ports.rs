//! The seat port and the actuator port: the one definition of their members (name, unit), of
//! the OSP-IS variable groups over them and of their FMI 3.0 terminals.
//!
//! The seat port joins a vehicle and the occupant at the seat contact point O: the vehicle
//! sends the seat motion ([`SEAT_MOTION`], optionally [`SEAT_ACCELERATIONS`]) and receives the
//! occupant's dynamic load on the seat ([`SEAT_LOADS`], in the plant's convention: along +X /
//! +Z / +pitch). The actuator port ([`ACTUATOR`]) carries the seat actuator's loads from the
//! controller to the occupant. Axes: X forward, Y to the left, Z up; pitch (forward lean) is a
//! rotation about +Y.
//!
//! Members match by name on both sides of a connection, so renaming one here renames it in
//! every FMU's variable table, OSP-IS description, terminals and in the Python front
//! (`python/src/seatvib/data/ports.json`, written by [`ports_json`]).

use std::fmt::Write as _;

/// One port member: the variable name (the same on both sides) and its FMI unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Member {
    /// Variable name.
    pub name: &'static str,
    /// FMI unit (a unit of `seatvib_fmi::units`).
    pub unit: &'static str,
}

const fn member(name: &'static str, unit: &'static str) -> Member {
    Member { name, unit }
}

/// Seat fore-and-aft displacement at O (forward +).
pub const SEAT_X: Member = member("seat_x", "m");
/// Seat vertical displacement at O (up +).
pub const SEAT_Z: Member = member("seat_z", "m");
/// Seat pitch about O (forward lean +).
pub const SEAT_PITCH: Member = member("seat_pitch", "rad");
/// Seat fore-and-aft velocity.
pub const SEAT_VX: Member = member("seat_vx", "m/s");
/// Seat vertical velocity.
pub const SEAT_VZ: Member = member("seat_vz", "m/s");
/// Seat pitch rate.
pub const SEAT_PITCH_RATE: Member = member("seat_pitch_rate", "rad/s");
/// Seat fore-and-aft acceleration.
pub const SEAT_AX: Member = member("seat_ax", "m/s2");
/// Seat vertical acceleration.
pub const SEAT_AZ: Member = member("seat_az", "m/s2");
/// Seat pitch acceleration.
pub const SEAT_PITCH_ACC: Member = member("seat_pitch_acc", "rad/s2");
/// The occupant's dynamic fore-and-aft load on the seat.
pub const SEAT_FX: Member = member("seat_Fx", "N");
/// The occupant's dynamic vertical load on the seat.
pub const SEAT_FZ: Member = member("seat_Fz", "N");
/// The occupant's dynamic pitch moment on the seat.
pub const SEAT_MY: Member = member("seat_My", "N.m");
/// Actuator fore-and-aft force on the occupant.
pub const ACTUATOR_FX: Member = member("Fx", "N");
/// Actuator vertical force on the occupant.
pub const ACTUATOR_FZ: Member = member("Fz", "N");
/// Actuator pitch moment on the occupant.
pub const ACTUATOR_MY: Member = member("My", "N.m");

/// The seat displacements (x, z, pitch).
pub const SEAT_DISPLACEMENTS: [Member; 3] = [SEAT_X, SEAT_Z, SEAT_PITCH];
/// The seat velocities (x, z, pitch), the derivatives of [`SEAT_DISPLACEMENTS`].
pub const SEAT_VELOCITIES: [Member; 3] = [SEAT_VX, SEAT_VZ, SEAT_PITCH_RATE];
/// The seat motion, vehicle to occupant: the displacements, then the velocities (the order
/// of the plant's seat inputs).
pub const SEAT_MOTION: [Member; 6] = [
    SEAT_X,
    SEAT_Z,
    SEAT_PITCH,
    SEAT_VX,
    SEAT_VZ,
    SEAT_PITCH_RATE,
];
/// The seat accelerations a vehicle may also send (x, z, pitch).
pub const SEAT_ACCELERATIONS: [Member; 3] = [SEAT_AX, SEAT_AZ, SEAT_PITCH_ACC];
/// The occupant's dynamic load on the seat, occupant to vehicle (x, z, pitch).
pub const SEAT_LOADS: [Member; 3] = [SEAT_FX, SEAT_FZ, SEAT_MY];
/// The actuator port, controller to occupant (x, z, pitch).
pub const ACTUATOR: [Member; 3] = [ACTUATOR_FX, ACTUATOR_FZ, ACTUATOR_MY];

/// One OSP-IS variable group as an FMU crate declares it: `(name, OSP-IS type, members,
/// axes)`.
///
/// For a quantity group the members are variable names and `axes` is empty or one of `"x"`,
/// `"y"`, `"z"` per member; for a port the members are the names of its two quantity groups
/// (declared in the same list) and `axes` is empty. `seatvib_model_description::osp` checks
/// and renders them.
pub type GroupDecl = (
    &'static str,
    &'static str,
    &'static [&'static str],
    &'static [&'static str],
);

/// The seat port's power bonds, one per seat degree of freedom: `seat_port_x`, `seat_port_z`
/// (LinearMechanicalPort: load and velocity) and `seat_pitch_port` (AngularMechanicalPort:
/// moment and pitch rate), with their quantity groups.
pub const SEAT_POWER_BOND_GROUPS: [GroupDecl; 9] = [
    (
        "seat_port_x",
        "LinearMechanicalPort",
        &["seat_load_x", "seat_velocity_x"],
        &[],
    ),
    ("seat_load_x", "Force", &[SEAT_FX.name], &["x"]),
    ("seat_velocity_x", "LinearVelocity", &[SEAT_VX.name], &["x"]),
    (
        "seat_port_z",
        "LinearMechanicalPort",
        &["seat_load_z", "seat_velocity_z"],
        &[],
    ),
    ("seat_load_z", "Force", &[SEAT_FZ.name], &["z"]),
    ("seat_velocity_z", "LinearVelocity", &[SEAT_VZ.name], &["z"]),
    (
        "seat_pitch_port",
        "AngularMechanicalPort",
        &["seat_moment", "seat_pitch_velocity"],
        &[],
    ),
    ("seat_moment", "Torque", &[SEAT_MY.name], &["y"]),
    (
        "seat_pitch_velocity",
        "AngularVelocity",
        &[SEAT_PITCH_RATE.name],
        &["y"],
    ),
];

/// The seat port's displacements.
pub const SEAT_DISPLACEMENT_GROUPS: [GroupDecl; 3] = [
    (
        "seat_displacement_x",
        "LinearDisplacement",
        &[SEAT_X.name],
        &["x"],
    ),
    (
        "seat_displacement_z",
        "LinearDisplacement",
        &[SEAT_Z.name],
        &["z"],
    ),
    (
        "seat_rotation",
        "AngularDisplacement",
        &[SEAT_PITCH.name],
        &["y"],
    ),
];

/// The seat port's accelerations (a vehicle's optional outputs).
pub const SEAT_ACCELERATION_GROUPS: [GroupDecl; 2] = [
    (
        "seat_acceleration",
        "LinearAcceleration",
        &[SEAT_AX.name, SEAT_AZ.name],
        &["x", "z"],
    ),
    (
        "seat_pitch_acceleration",
        "AngularAcceleration",
        &[SEAT_PITCH_ACC.name],
        &["y"],
    ),
];

/// The actuator port.
pub const ACTUATOR_GROUPS: [GroupDecl; 2] = [
    (
        "actuator_force",
        "Force",
        &[ACTUATOR_FX.name, ACTUATOR_FZ.name],
        &["x", "z"],
    ),
    ("actuator_moment", "Torque", &[ACTUATOR_MY.name], &["y"]),
];

/// The occupant's states the controller reads (the plant's outputs, the controller's
/// inputs, by the same names): per body the seat contact point P1, trunk and head pitch,
/// viscera, each a displacement and its rate.
pub const BODY_STATE_GROUPS: [GroupDecl; 8] = [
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
    // along the viscera axis in body 1: no x/y/z axis
    ("viscera_displacement", "LinearDisplacement", &["s3"], &[]),
    ("viscera_velocity", "LinearVelocity", &["s3_dot"], &[]),
];

/// Total length of `parts` (for [`crate::variable_groups!`]).
pub const fn total_len(parts: &[&[GroupDecl]]) -> usize {
    let mut n = 0;
    let mut p = 0;
    while p < parts.len() {
        n += parts[p].len();
        p += 1;
    }
    n
}

/// `parts` one after the other (for [`crate::variable_groups!`]); `N` must be their total length.
pub const fn concat<const N: usize>(parts: &[&[GroupDecl]]) -> [GroupDecl; N] {
    let mut out: [GroupDecl; N] = [("", "", &[], &[]); N];
    let mut k = 0;
    let mut p = 0;
    while p < parts.len() {
        let mut i = 0;
        while i < parts[p].len() {
            out[k] = parts[p][i];
            k += 1;
            i += 1;
        }
        p += 1;
    }
    assert!(k == N, "N must be the total length of the parts");
    out
}

/// An FMU's `osp::VARIABLE_GROUPS` (`&'static [GroupDecl]`) from shared group lists and its
/// own, in order: `variable_groups![SEAT_POWER_BOND_GROUPS, [("own", "Force", &["f"], &[])]]`.
#[macro_export]
macro_rules! variable_groups {
    ($($part:expr),* $(,)?) => {{
        const PARTS: &[&[$crate::ports::GroupDecl]] = &[$(&$part),*];
        const GROUPS: [$crate::ports::GroupDecl; $crate::ports::total_len(PARTS)] =
            $crate::ports::concat(PARTS);
        &GROUPS
    }};
}

/// One FMI 3.0 terminal: its name, kind, description and member variables.
#[derive(Clone, Copy, Debug)]
pub struct Terminal {
    /// Terminal name.
    pub name: &'static str,
    /// `terminalKind`: what the terminal connects to (a terminal of the same kind).
    pub kind: &'static str,
    /// One-line description.
    pub description: &'static str,
    /// Member variables (the member name is the variable name).
    pub members: &'static [&'static str],
}

/// The seat port and the actuator port as FMI 3.0 terminals (`terminalsAndIcons.xml`); an
/// FMU declares a terminal when it has all its members.
pub const TERMINALS: &[Terminal] = &[
    Terminal {
        name: "seat",
        kind: "org.seatvib.SeatPort",
        description: "Seat motion at the contact point O (vehicle to occupant) and the occupant's \
                      dynamic load on the seat (occupant to vehicle)",
        members: &[
            SEAT_X.name,
            SEAT_Z.name,
            SEAT_PITCH.name,
            SEAT_VX.name,
            SEAT_VZ.name,
            SEAT_PITCH_RATE.name,
            SEAT_FX.name,
            SEAT_FZ.name,
            SEAT_MY.name,
        ],
    },
    Terminal {
        name: "actuator",
        kind: "org.seatvib.ActuatorPort",
        description: "Seat actuator loads Fx, Fz, My (controller to occupant)",
        members: &[ACTUATOR_FX.name, ACTUATOR_FZ.name, ACTUATOR_MY.name],
    },
];

/// Path of the committed JSON copy for the Python front, relative to the workspace root.
pub const PORTS_JSON_PATH: &str = "python/src/seatvib/data/ports.json";

/// The ports for the Python front (`python/src/seatvib/data/ports.json`): each member list as
/// `[{"name": ..., "unit": ...}, ...]`.
pub fn ports_json() -> String {
    let lists: [(&str, &[Member]); 5] = [
        ("seat_motion", &SEAT_MOTION),
        ("seat_accelerations", &SEAT_ACCELERATIONS),
        ("seat_loads", &SEAT_LOADS),
        ("actuator", &ACTUATOR),
        ("seat_displacements", &SEAT_DISPLACEMENTS),
    ];
    let mut s = String::from(
        "{\n  \"generated_by\": \"cargo run -p seatvib-fmu-shared --example write_ports_json \
         (from crates/fmu-shared/src/ports.rs)\",\n",
    );
    for (k, (key, members)) in lists.iter().enumerate() {
        let _ = write!(s, "  \"{key}\": [");
        for (i, m) in members.iter().enumerate() {
            let sep = if i == 0 { "" } else { ", " };
            let _ = write!(
                s,
                "{sep}{{\"name\": \"{}\", \"unit\": \"{}\"}}",
                m.name, m.unit
            );
        }
        s.push_str(if k + 1 == lists.len() { "]\n" } else { "],\n" });
    }
    s.push_str("}\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn concatenation_keeps_the_order() {
        const G: &[GroupDecl] = variable_groups![ACTUATOR_GROUPS, [("own", "Force", &["f"], &[])]];
        assert_eq!(G.len(), 3);
        assert_eq!(G[0].0, "actuator_force");
        assert_eq!(G[2], ("own", "Force", &["f"][..], &[][..]));
    }

    #[test]
    fn committed_python_copy_is_current() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../..")
            .join(PORTS_JSON_PATH);
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            committed == ports_json(),
            "{} is stale (or missing): regenerate it with `cargo run -p seatvib-fmu-shared \
             --example write_ports_json`",
            PORTS_JSON_PATH
        );
    }
}
