//! The OSP-IS `<ModelName>_OspModelDescription.xml` writer (Open Simulation Platform Interface
//! Specification 1.0, schema `OspModelDescription-1.0.1.xsd`).
//!
//! An FMU crate declares its variable groups as plain data next to its variable table (its
//! `osp::VARIABLE_GROUPS`, a [`GroupDecl`] list); [`render_osp`] checks them against the FMU's
//! [`Description`] and writes the file a master (libcosim) reads next to the `.fmu` to connect
//! whole groups (`<VariableGroupConnection>`) and power bonds.
//!
//! Rules checked here (a violation is an error naming the group and variable, so a wrong
//! declaration fails `update-xml`, `package` and the tests):
//! - the OSP-IS type is one this writer knows ([`OSP_TYPES`]: the mechanical quantities and
//!   ports; the electric, hydraulic and NMEA types have no use in seatvib);
//! - group names are unique (nested ones included: a master finds nested groups by name);
//! - a quantity group (`Force`, `LinearVelocity`, ...) has 1 to 3 members, each a Real input or
//!   output of the table, all of one causality, each with a unit of the type's dimension (a
//!   `Force` member in N, a `LinearVelocity` member in m/s, ...), with an axis `x`, `y` or `z`
//!   per member or none at all;
//! - a port (`LinearMechanicalPort` = Force + LinearVelocity, `AngularMechanicalPort` = Torque +
//!   AngularVelocity, and the quasi ports with a displacement) names exactly its two member
//!   groups, of the required types in the schema's order and of opposite causalities; each
//!   member group belongs to one port and is rendered inside it only;
//! - a variable belongs to at most one group (OSP-IS validator rule V4; libcosim would connect
//!   it twice otherwise).
//!
//! The units: each member's `unit` is its own FMI unit, and `<UnitDefinitions>` repeats those
//! units with their SI exponents (OSP-IS lets either file define them; here both do, equal).
//! Axes: X forward, Y to the left, Z up (right-handed), so a pitch (forward lean, nose down
//! positive) is a rotation about +Y.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;

use seatvib_fmi::{units, Causality, Description, VarType};

use crate::xml::escape;

/// One variable group as an FMU crate declares it: `(name, OSP-IS type, members, axes)`
/// (defined with the shared port groups in `seatvib_fmu_shared::ports`).
pub use seatvib_fmu_shared::ports::GroupDecl;

/// The XML namespace of OSP-IS 1.0 model descriptions (schema version 1.0.1).
pub const OSP_NAMESPACE: &str = "https://open-simulation-platform.com/OspModelDescription/1.0.1";

/// SI exponents (kg, m, s, rad) of a quantity.
type Dimension = [i32; 4];

/// What an OSP-IS type contains.
#[derive(Clone, Copy, Debug)]
enum Content {
    /// Variables of one dimension.
    Quantity(Dimension, &'static str),
    /// Exactly these two quantity groups, in this order, of opposite causalities.
    Port(&'static str, &'static str),
}

/// The OSP-IS variable-group types this writer renders, in the order of the schema's
/// `VariableGroupsType` sequence (the order the groups must appear in).
pub const OSP_TYPES: &[&str] = &[
    "Force",
    "Torque",
    "LinearVelocity",
    "AngularVelocity",
    "LinearDisplacement",
    "AngularDisplacement",
    "LinearAcceleration",
    "AngularAcceleration",
    "LinearMechanicalPort",
    "AngularMechanicalPort",
    "LinearMechanicalQuasiPort",
    "AngularMechanicalQuasiPort",
];

fn content(osp_type: &str) -> Option<Content> {
    use Content::{Port, Quantity};
    Some(match osp_type {
        "Force" => Quantity([1, 1, -2, 0], "kg.m/s2 (N)"),
        "Torque" => Quantity([1, 2, -2, 0], "kg.m2/s2 (N.m)"),
        "LinearVelocity" => Quantity([0, 1, -1, 0], "m/s"),
        "AngularVelocity" => Quantity([0, 0, -1, 1], "rad/s"),
        "LinearDisplacement" => Quantity([0, 1, 0, 0], "m"),
        "AngularDisplacement" => Quantity([0, 0, 0, 1], "rad"),
        "LinearAcceleration" => Quantity([0, 1, -2, 0], "m/s2"),
        "AngularAcceleration" => Quantity([0, 0, -2, 1], "rad/s2"),
        "LinearMechanicalPort" => Port("Force", "LinearVelocity"),
        "AngularMechanicalPort" => Port("Torque", "AngularVelocity"),
        "LinearMechanicalQuasiPort" => Port("Force", "LinearDisplacement"),
        "AngularMechanicalQuasiPort" => Port("Torque", "AngularDisplacement"),
        _ => return None,
    })
}

fn order(osp_type: &str) -> usize {
    OSP_TYPES
        .iter()
        .position(|t| *t == osp_type)
        .unwrap_or(usize::MAX)
}

/// Checks `groups` against the variable table of `desc`; returns every violation, one a line.
pub fn check_groups(desc: &Description, groups: &[GroupDecl]) -> Result<(), String> {
    let id = desc.info.model_identifier;
    let mut errors = Vec::new();
    let by_name: BTreeMap<&str, &GroupDecl> = groups.iter().map(|g| (g.0, g)).collect();
    let mut seen_groups = BTreeSet::new();
    let mut seen_vars: BTreeMap<&str, &str> = BTreeMap::new();
    let mut parent: BTreeMap<&str, &str> = BTreeMap::new();
    // causality of each quantity group (None: unknown, already reported)
    let mut causality: BTreeMap<&str, Option<Causality>> = BTreeMap::new();

    for &(name, osp_type, members, axes) in groups {
        let at = format!("{id}: variable group {name:?} ({osp_type})");
        if name.is_empty() || name.trim() != name {
            errors.push(format!(
                "{at}: the name must be non-empty without surrounding blanks"
            ));
        }
        if !seen_groups.insert(name) {
            errors.push(format!(
                "{at}: a second group of this name (names must be unique)"
            ));
        }
        match content(osp_type) {
            None => errors.push(format!(
                "{at}: unknown OSP-IS type {osp_type:?} (known: {})",
                OSP_TYPES.join(", ")
            )),
            Some(Content::Quantity(dim, dim_text)) => {
                if members.is_empty() || members.len() > 3 {
                    errors.push(format!(
                        "{at}: has {} members; a quantity group has 1 to 3",
                        members.len()
                    ));
                }
                if !axes.is_empty() && axes.len() != members.len() {
                    errors.push(format!(
                        "{at}: {} axes for {} members (give one per member or none)",
                        axes.len(),
                        members.len()
                    ));
                }
                for axis in axes {
                    if !matches!(*axis, "x" | "y" | "z") {
                        errors.push(format!("{at}: axis {axis:?} is not x, y or z"));
                    }
                }
                let mut group_causality = None;
                let mut consistent = true;
                for &member in members {
                    if let Some(other) = seen_vars.insert(member, name) {
                        errors.push(format!(
                            "{at}: variable {member:?} is already in group {other:?} (a variable \
                             belongs to one group)"
                        ));
                    }
                    let Some(v) = desc.variables.iter().find(|v| v.name == member) else {
                        errors.push(format!("{at}: unknown variable {member:?}"));
                        consistent = false;
                        continue;
                    };
                    if v.var_type != VarType::Real {
                        errors.push(format!("{at}: {member:?} is not a Real"));
                    }
                    if !matches!(v.causality, Causality::Input | Causality::Output) {
                        errors.push(format!(
                            "{at}: {member:?} has causality {}; a group member must be an input \
                             or an output",
                            crate::check::causality_str(v.causality)
                        ));
                        consistent = false;
                    }
                    match group_causality {
                        None => group_causality = Some(v.causality),
                        Some(c) if c != v.causality => {
                            errors.push(format!(
                                "{at}: {member:?} is an {} but the group's first member is an {} \
                                 (one causality per group)",
                                crate::check::causality_str(v.causality),
                                crate::check::causality_str(c)
                            ));
                            consistent = false;
                        }
                        Some(_) => {}
                    }
                    match v.unit.and_then(units::unit) {
                        None => errors.push(format!(
                            "{at}: {member:?} has no unit (unit mismatch: a {osp_type} needs \
                             {dim_text})"
                        )),
                        Some(u) if [u.kg, u.m, u.s, u.rad] != dim => errors.push(format!(
                            "{at}: {member:?} is in {} (unit mismatch: a {osp_type} needs \
                             {dim_text})",
                            u.name
                        )),
                        Some(_) => {}
                    }
                }
                causality.insert(name, group_causality.filter(|_| consistent));
            }
            Some(Content::Port(..)) => {
                if !axes.is_empty() {
                    errors.push(format!("{at}: a port takes no axes (its member groups do)"));
                }
            }
        }
    }
    // the ports, once every quantity group's causality is known
    for &(name, osp_type, members, _) in groups {
        let Some(Content::Port(first, second)) = content(osp_type) else {
            continue;
        };
        let at = format!("{id}: variable group {name:?} ({osp_type})");
        if members.len() != 2 {
            errors.push(format!(
                "{at}: has {} members; it needs one {first} and one {second} group",
                members.len()
            ));
            continue;
        }
        let mut causalities = Vec::new();
        for (&member, want) in members.iter().zip([first, second]) {
            let Some(&&(_, member_type, ..)) = by_name.get(member) else {
                errors.push(format!("{at}: member group {member:?} is not declared"));
                continue;
            };
            if member_type != want {
                errors.push(format!(
                    "{at}: member {member:?} is a {member_type}; this place needs a {want}"
                ));
            }
            if let Some(other) = parent.insert(member, name) {
                errors.push(format!(
                    "{at}: member group {member:?} is already in port {other:?}"
                ));
            }
            causalities.push(causality.get(member).copied().flatten());
        }
        if let [Some(a), Some(b)] = causalities[..] {
            if a == b {
                errors.push(format!(
                    "{at}: both member groups are {}s; a port needs opposite causalities (one \
                     input, one output)",
                    crate::check::causality_str(a)
                ));
            }
        }
    }
    if errors.is_empty() {
        Ok(())
    } else {
        Err(errors.join("\n"))
    }
}

/// Renders the `OspModelDescription.xml` of `desc` with the variable groups `groups`, after
/// [`check_groups`]. `generation_tool` goes into the leading comment.
pub fn render_osp(
    desc: &Description,
    groups: &[GroupDecl],
    generation_tool: &str,
) -> Result<String, String> {
    check_groups(desc, groups)?;
    let nested: BTreeSet<&str> = groups
        .iter()
        .filter(|g| matches!(content(g.1), Some(Content::Port(..))))
        .flat_map(|g| g.2.iter().copied())
        .collect();
    let by_name: BTreeMap<&str, &GroupDecl> = groups.iter().map(|g| (g.0, g)).collect();

    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<!-- OSP-IS variable groups of {} (written by {} from the FMU's variable table; \
         place next to {}.fmu) -->",
        escape(desc.info.model_identifier),
        escape(generation_tool),
        escape(desc.info.model_identifier)
    );
    let _ = writeln!(
        x,
        "<OspModelDescription xmlns=\"{OSP_NAMESPACE}\" version=\"1.0\">"
    );

    let used_units: BTreeSet<&str> = groups
        .iter()
        .filter(|g| matches!(content(g.1), Some(Content::Quantity(..))))
        .flat_map(|g| g.2.iter())
        .filter_map(|m| desc.variables.iter().find(|v| v.name == *m))
        .filter_map(|v| v.unit)
        .collect();
    if !used_units.is_empty() {
        x.push_str("  <UnitDefinitions>\n");
        // in the order of the FMI layer's unit table, like modelDescription.xml
        for u in units::UNITS.iter().filter(|u| used_units.contains(u.name)) {
            let mut base = String::new();
            for (name, exp) in [("kg", u.kg), ("m", u.m), ("s", u.s), ("rad", u.rad)] {
                if exp != 0 {
                    let _ = write!(base, " {name}=\"{exp}\"");
                }
            }
            let _ = writeln!(
                x,
                "    <Unit name=\"{}\">\n      <BaseUnit{base}/>\n    </Unit>",
                escape(u.name)
            );
        }
        x.push_str("  </UnitDefinitions>\n");
    }

    let mut top: Vec<&GroupDecl> = groups.iter().filter(|g| !nested.contains(g.0)).collect();
    // stable: groups of one type keep their declared order
    top.sort_by_key(|g| order(g.1));
    if !top.is_empty() {
        x.push_str("  <VariableGroups>\n");
        for g in top {
            render_group(desc, g, &by_name, 2, &mut x);
        }
        x.push_str("  </VariableGroups>\n");
    }
    x.push_str("</OspModelDescription>\n");
    Ok(x)
}

fn render_group(
    desc: &Description,
    &(name, osp_type, members, axes): &GroupDecl,
    by_name: &BTreeMap<&str, &GroupDecl>,
    depth: usize,
    x: &mut String,
) {
    let pad = "  ".repeat(depth);
    let _ = writeln!(x, "{pad}<{osp_type} name=\"{}\">", escape(name));
    match content(osp_type) {
        Some(Content::Port(..)) => {
            for m in members {
                render_group(desc, by_name[m], by_name, depth + 1, x);
            }
        }
        _ => {
            for (i, m) in members.iter().enumerate() {
                let unit = desc
                    .variables
                    .iter()
                    .find(|v| v.name == *m)
                    .and_then(|v| v.unit)
                    .unwrap_or("");
                let _ = write!(x, "{pad}  <Variable ref=\"{}\"", escape(m));
                if !unit.is_empty() {
                    let _ = write!(x, " unit=\"{}\"", escape(unit));
                }
                if let Some(axis) = axes.get(i) {
                    let _ = write!(x, " axis=\"{axis}\"");
                }
                x.push_str("/>\n");
            }
        }
    }
    let _ = writeln!(x, "{pad}</{osp_type}>");
}

#[cfg(test)]
mod tests {
    use super::*;
    use seatvib_fmi::{DefaultExperiment, ModelInfo, Variable};

    fn toy() -> Description {
        let variables = vec![
            Variable::input("v", 0.0, Some("m/s"), "velocity in"),
            Variable::output("f", Some("N"), "force out"),
            Variable::output("x", Some("m"), "position out"),
            Variable::input("w", 0.0, Some("rad/s"), "angular velocity in"),
            Variable::output("t", Some("N.m"), "torque out"),
            Variable::parameter("k", 1.0, Some("N/m"), "a parameter"),
            Variable::input("count", 0.0, None, "an integer").with_type(VarType::Integer),
        ];
        Description {
            info: ModelInfo {
                model_identifier: "Toy",
                description: "toy",
                version: "0",
                author: "",
                license: "",
                copyright: "",
                default_experiment: DefaultExperiment {
                    start_time: 0.0,
                    stop_time: 1.0,
                    step_size: 1e-3,
                },
                enum_types: &[],
            },
            capabilities: seatvib_fmi::Capabilities::CO_SIMULATION,
            states: vec![],
            derivatives: vec![],
            state_dependencies: vec![vec![]; variables.len()],
            guid: String::new(),
            variables,
        }
    }

    const GOOD: &[GroupDecl] = &[
        ("position", "LinearDisplacement", &["x"], &["z"]),
        ("port", "LinearMechanicalPort", &["load", "speed"], &[]),
        ("load", "Force", &["f"], &["z"]),
        ("speed", "LinearVelocity", &["v"], &["z"]),
        ("pitch", "AngularMechanicalPort", &["moment", "rate"], &[]),
        ("moment", "Torque", &["t"], &["y"]),
        ("rate", "AngularVelocity", &["w"], &["y"]),
    ];

    fn err(groups: &[GroupDecl]) -> String {
        check_groups(&toy(), groups).expect_err("must be refused")
    }

    #[test]
    fn a_good_declaration_renders_in_schema_order_with_ports_nested() {
        let xml = render_osp(&toy(), GOOD, "test").unwrap();
        let force = xml.find("<Force name=\"load\">").unwrap();
        let port = xml.find("<LinearMechanicalPort name=\"port\">").unwrap();
        let displacement = xml.find("<LinearDisplacement name=\"position\">").unwrap();
        assert!(displacement < port && port < force, "{xml}");
        assert_eq!(xml.matches("<Force ").count(), 1, "nested groups only once");
        assert!(xml.contains("<Variable ref=\"f\" unit=\"N\" axis=\"z\"/>"));
        assert!(xml.contains("<Unit name=\"N.m\">\n      <BaseUnit kg=\"1\" m=\"2\" s=\"-2\"/>"));
        assert!(xml.contains(&format!("xmlns=\"{OSP_NAMESPACE}\" version=\"1.0\"")));
    }

    #[test]
    fn unknown_names_and_types_are_refused() {
        let e = err(&[("a", "Force", &["nope"], &[])]);
        assert!(e.contains("unknown variable \"nope\""), "{e}");
        let e = err(&[("a", "Velocity", &["v"], &[])]);
        assert!(e.contains("unknown OSP-IS type \"Velocity\""), "{e}");
        let e = err(&[
            ("p", "LinearMechanicalPort", &["load", "ghost"], &[]),
            GOOD[2],
        ]);
        assert!(e.contains("member group \"ghost\" is not declared"), "{e}");
    }

    #[test]
    fn unit_mismatch_is_refused() {
        let e = err(&[("a", "Force", &["v"], &[])]);
        assert!(
            e.contains("\"v\" is in m/s (unit mismatch: a Force needs"),
            "{e}"
        );
        let e = err(&[("a", "Torque", &["f"], &[])]);
        assert!(e.contains("unit mismatch"), "{e}");
    }

    #[test]
    fn wrong_causality_is_refused() {
        let e = err(&[("a", "LinearVelocity", &["k"], &[])]);
        assert!(e.contains("causality parameter"), "{e}");
        let e = err(&[("a", "LinearDisplacement", &["x", "v"], &[])]);
        assert!(e.contains("one causality per group"), "{e}");
        // a port of two outputs
        let e = err(&[
            ("p", "LinearMechanicalQuasiPort", &["load", "pos"], &[]),
            ("load", "Force", &["f"], &[]),
            ("pos", "LinearDisplacement", &["x"], &[]),
        ]);
        assert!(e.contains("opposite causalities"), "{e}");
        let e = err(&[("a", "Force", &["count"], &[])]);
        assert!(e.contains("is not a Real"), "{e}");
    }

    #[test]
    fn structure_errors_are_refused() {
        let e = err(&[
            ("p", "LinearMechanicalPort", &["speed", "load"], &[]),
            GOOD[2],
            GOOD[3],
        ]);
        assert!(e.contains("this place needs a Force"), "{e}");
        let e = err(&[GOOD[2], ("load", "Force", &["f"], &[])]);
        assert!(e.contains("names must be unique"), "{e}");
        let e = err(&[GOOD[0], ("again", "LinearDisplacement", &["x"], &[])]);
        assert!(e.contains("already in group \"position\""), "{e}");
        let e = err(&[("a", "LinearDisplacement", &["x"], &["q"])]);
        assert!(e.contains("axis \"q\""), "{e}");
        let e = err(&[("a", "LinearDisplacement", &["x"], &["x", "z"])]);
        assert!(e.contains("2 axes for 1 members"), "{e}");
        let e = err(&[("a", "Force", &[], &[])]);
        assert!(e.contains("1 to 3"), "{e}");
        let e = err(&[
            GOOD[1],
            ("other", "LinearMechanicalPort", &["load", "speed"], &[]),
            GOOD[2],
            GOOD[3],
        ]);
        assert!(e.contains("already in port \"port\""), "{e}");
    }
}
