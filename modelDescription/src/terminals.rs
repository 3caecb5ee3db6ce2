//! `terminalsAndIcons/terminalsAndIcons.xml` of the FMI 3.0 archives: the seat port and the
//! actuator port as terminals, so a tool can connect a vehicle, the occupant and the
//! controller port to port instead of variable by variable.
//!
//! A terminal is declared for an FMU that has every member of the port (by variable name; the
//! vehicles and the plant have the seat port, the plant and the controller the actuator port).
//! Members match by name (`matchingRule="bus"`): the motion and load variables keep the names
//! the README's seat-port table gives them on both sides.

use std::fmt::Write as _;

use seatvib_fmi::Description;

use crate::xml::{escape, Attrs};

/// One port: the terminal's name, kind, description and member variables.
#[derive(Clone, Copy, Debug)]
pub struct Port {
    /// Terminal name.
    pub name: &'static str,
    /// `terminalKind`: what the terminal connects to (a port of the same kind).
    pub kind: &'static str,
    /// One-line description.
    pub description: &'static str,
    /// Member variables (the member name is the variable name).
    pub members: &'static [&'static str],
}

/// The seat port (README "The seat port") and the actuator port.
pub const PORTS: &[Port] = &[
    Port {
        name: "seat",
        kind: "org.seatvib.SeatPort",
        description: "Seat motion at the contact point O (vehicle to occupant) and the occupant's \
                      dynamic load on the seat (occupant to vehicle)",
        members: &[
            "seat_x",
            "seat_z",
            "seat_pitch",
            "seat_vx",
            "seat_vz",
            "seat_pitch_rate",
            "seat_Fx",
            "seat_Fz",
            "seat_My",
        ],
    },
    Port {
        name: "actuator",
        kind: "org.seatvib.ActuatorPort",
        description: "Seat actuator loads Fx, Fz, My (controller to occupant)",
        members: &["Fx", "Fz", "My"],
    },
];

/// The ports `desc` has completely.
pub fn ports_of(desc: &Description) -> Vec<&'static Port> {
    PORTS
        .iter()
        .filter(|p| {
            p.members
                .iter()
                .all(|m| desc.variables.iter().any(|v| v.name == *m))
        })
        .collect()
}

/// The terminalsAndIcons.xml of `desc`, or `None` if it has none of the ports.
pub fn render_terminals(desc: &Description) -> Option<String> {
    let ports = ports_of(desc);
    if ports.is_empty() {
        return None;
    }
    let mut x = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str("<fmiTerminalsAndIcons fmiVersion=\"3.0\">\n  <Terminals>\n");
    for p in ports {
        let mut a = Attrs::new();
        a.add("name", p.name)
            .add("matchingRule", "bus")
            .add("terminalKind", p.kind)
            .add("description", p.description);
        let _ = writeln!(x, "    <Terminal{}>", a.0);
        for m in p.members {
            let _ = writeln!(
                x,
                "      <TerminalMemberVariable variableName=\"{0}\" memberName=\"{0}\" \
                 variableKind=\"signal\"/>",
                escape(m)
            );
        }
        x.push_str("    </Terminal>\n");
    }
    x.push_str("  </Terminals>\n</fmiTerminalsAndIcons>\n");
    Some(x)
}
