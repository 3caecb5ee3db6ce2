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

/// One port as a terminal: its name, kind, description and member variables.
pub use seatvib_fmu_shared::ports::Terminal as Port;

/// The seat port and the actuator port (defined once, in `seatvib_fmu_shared::ports`).
pub use seatvib_fmu_shared::ports::TERMINALS as PORTS;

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
