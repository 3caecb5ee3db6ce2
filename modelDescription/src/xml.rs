//! The modelDescription.xml writer.

use std::fmt::Write as _;

use seatvib_fmi::{units, Causality, Description, VarType, Variable};

use crate::check::{
    causality_str, check, check_date_time, effective_initial, has_start, initial_str,
    is_initial_unknown, variability_str,
};

/// Formats an `f64` as the shortest text that parses back to the same value, in a form that is
/// a valid `xs:double` (e.g. `0.01`, `90400.0`, `1e-7`). Non-finite values have no such form in
/// this writer: they give `None` (the checks keep them out of the XML).
pub fn format_f64(x: f64) -> Option<String> {
    // Rust's `{:?}` for f64 is the shortest round-trip representation; it uses exponent form
    // (`1e-7`, `1e16`) for very small and large magnitudes, which xs:double accepts.
    x.is_finite().then(|| format!("{x:?}"))
}

/// Escapes text for a double-quoted XML attribute value.
pub(crate) fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            // Attribute-value normalisation would turn these into spaces: keep them as
            // character references.
            '\t' => out.push_str("&#9;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            c => out.push(c),
        }
    }
    out
}

/// An element's attributes, written in insertion order.
pub(crate) struct Attrs(pub(crate) String);

impl Attrs {
    pub(crate) fn new() -> Self {
        Attrs(String::new())
    }

    pub(crate) fn add(&mut self, name: &str, value: &str) -> &mut Self {
        let _ = write!(self.0, " {name}=\"{}\"", escape(value));
        self
    }

    pub(crate) fn opt(&mut self, name: &str, value: &str) -> &mut Self {
        if !value.is_empty() {
            self.add(name, value);
        }
        self
    }

    pub(crate) fn num(&mut self, name: &str, value: f64) -> &mut Self {
        if let Some(text) = format_f64(value) {
            self.add(name, &text);
        }
        self
    }
}

/// Renders the complete `modelDescription.xml` of an FMU (Co-Simulation, and Model Exchange
/// when the model's capabilities say so).
///
/// `generation_date_and_time` is the `generationDateAndTime` attribute
/// (`YYYY-MM-DDThh:mm:ssZ`). Refuses a description that [`check`] rejects, and a malformed date.
///
/// Element order is the schema's: ModelExchange, CoSimulation, UnitDefinitions, TypeDefinitions,
/// LogCategories, DefaultExperiment, ModelVariables, ModelStructure (Outputs, Derivatives, InitialUnknowns); empty optional elements
/// are left out.
pub fn render(desc: &Description, generation_date_and_time: &str) -> Result<String, String> {
    check(desc)?;
    check_date_time(generation_date_and_time)?;
    let info = &desc.info;
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");

    let mut root = Attrs::new();
    root.add("fmiVersion", "2.0")
        .add("modelName", info.model_identifier)
        .add("guid", &desc.guid)
        .opt("description", info.description)
        .opt("author", info.author)
        .opt("version", info.version)
        .opt("copyright", info.copyright)
        .opt("license", info.license)
        .add("generationTool", &crate::generation_tool())
        .add("generationDateAndTime", generation_date_and_time)
        .add("variableNamingConvention", "structured")
        .add(
            "numberOfEventIndicators",
            &desc.capabilities.event_indicators.to_string(),
        );
    let _ = writeln!(x, "<fmiModelDescription{}>", root.0);

    // Both interfaces' attributes come from the model's one Capabilities declaration, which
    // the FMI layer also reads to refuse what is not provided.
    let caps = &desc.capabilities;
    let yes_no = |b: bool| if b { "true" } else { "false" };
    if caps.model_exchange {
        let mut me = Attrs::new();
        me.add("modelIdentifier", info.model_identifier)
            .add("completedIntegratorStepNotNeeded", "true")
            .add("canBeInstantiatedOnlyOncePerProcess", "false")
            .add("canNotUseMemoryManagementFunctions", "true")
            .add("canGetAndSetFMUstate", "true")
            .add("canSerializeFMUstate", "true")
            .add(
                "providesDirectionalDerivative",
                yes_no(caps.directional_derivatives),
            );
        let _ = writeln!(x, "  <ModelExchange{}/>", me.0);
    }
    let mut cs = Attrs::new();
    cs.add("modelIdentifier", info.model_identifier)
        .add("canHandleVariableCommunicationStepSize", "true")
        .add("canInterpolateInputs", yes_no(caps.can_interpolate_inputs))
        .add(
            "maxOutputDerivativeOrder",
            &caps.max_output_derivative_order.to_string(),
        )
        .add("canBeInstantiatedOnlyOncePerProcess", "false")
        .add("canNotUseMemoryManagementFunctions", "true")
        .add("canGetAndSetFMUstate", "true")
        .add("canSerializeFMUstate", "true")
        .add(
            "providesDirectionalDerivative",
            yes_no(caps.directional_derivatives),
        );
    let _ = writeln!(x, "  <CoSimulation{}/>", cs.0);

    render_units(desc, &mut x);
    render_types(desc, &mut x);

    x.push_str("  <LogCategories>\n");
    for (name, description) in crate::LOG_CATEGORIES {
        let mut a = Attrs::new();
        a.add("name", name).opt("description", description);
        let _ = writeln!(x, "    <Category{}/>", a.0);
    }
    x.push_str("  </LogCategories>\n");

    let de = &info.default_experiment;
    let mut a = Attrs::new();
    a.num("startTime", de.start_time)
        .num("stopTime", de.stop_time)
        .num("stepSize", de.step_size);
    let _ = writeln!(x, "  <DefaultExperiment{}/>", a.0);

    x.push_str("  <ModelVariables>\n");
    for (vr, v) in desc.variables.iter().enumerate() {
        // A state derivative names its state (1-based index) in `derivative`.
        let derivative_of = desc
            .derivatives
            .iter()
            .position(|&d| d == vr)
            .map(|i| desc.states[i]);
        render_variable(vr, v, derivative_of, &mut x);
    }
    x.push_str("  </ModelVariables>\n");

    render_structure(desc, &mut x);
    x.push_str("</fmiModelDescription>\n");
    Ok(x)
}

fn render_units(desc: &Description, x: &mut String) {
    render_units_with(desc, &[], x);
}

/// `<UnitDefinitions>` of the units the variables use, plus `also` (units of variables that
/// are not in the table, such as FMI 3.0's `time`).
pub(crate) fn render_units_with(desc: &Description, also: &[&str], x: &mut String) {
    let used: Vec<&units::Unit> = units::UNITS
        .iter()
        .filter(|u| also.contains(&u.name) || desc.variables.iter().any(|v| v.unit == Some(u.name)))
        .collect();
    if used.is_empty() {
        return;
    }
    x.push_str("  <UnitDefinitions>\n");
    for u in used {
        let _ = writeln!(x, "    <Unit name=\"{}\">", escape(u.name));
        let mut base = Attrs::new();
        for (name, exp) in [("kg", u.kg), ("m", u.m), ("s", u.s), ("rad", u.rad)] {
            if exp != 0 {
                base.add(name, &exp.to_string());
            }
        }
        let _ = writeln!(x, "      <BaseUnit{}/>", base.0);
        for (name, factor) in u.display {
            let mut d = Attrs::new();
            d.add("name", name).num("factor", *factor);
            let _ = writeln!(x, "      <DisplayUnit{}/>", d.0);
        }
        x.push_str("    </Unit>\n");
    }
    x.push_str("  </UnitDefinitions>\n");
}

fn render_types(desc: &Description, x: &mut String) {
    let types = desc.info.enum_types;
    if types.is_empty() {
        return;
    }
    x.push_str("  <TypeDefinitions>\n");
    for t in types {
        let _ = writeln!(x, "    <SimpleType name=\"{}\">", escape(t.name));
        x.push_str("      <Enumeration>\n");
        for (i, (name, description)) in t.items.iter().enumerate() {
            let mut a = Attrs::new();
            a.add("name", name)
                .add("value", &(i + 1).to_string())
                .opt("description", description);
            let _ = writeln!(x, "        <Item{}/>", a.0);
        }
        x.push_str("      </Enumeration>\n");
        x.push_str("    </SimpleType>\n");
    }
    x.push_str("  </TypeDefinitions>\n");
}

fn render_variable(vr: usize, v: &Variable, derivative_of: Option<usize>, x: &mut String) {
    let mut a = Attrs::new();
    a.add("name", &v.name)
        .add("valueReference", &vr.to_string())
        .opt("description", &v.description)
        .add("causality", causality_str(v.causality))
        .add("variability", variability_str(v.variability));
    if v.causality != Causality::Input {
        if let Some(i) = effective_initial(v) {
            a.add("initial", initial_str(i));
        }
    }
    let _ = writeln!(x, "    <ScalarVariable{}>", a.0);

    let start = has_start(v);
    let mut t = Attrs::new();
    let tag = match v.var_type {
        VarType::Real => {
            if let Some(state) = derivative_of {
                t.add("derivative", &(state + 1).to_string());
            }
            t.opt("unit", v.unit.unwrap_or(""))
                .opt("displayUnit", v.display_unit.unwrap_or(""));
            // Infinite bounds mean "unbounded": no attribute.
            if let Some(lo) = v.min {
                t.num("min", lo);
            }
            if let Some(hi) = v.max {
                t.num("max", hi);
            }
            if start {
                t.num("start", v.start);
            }
            "Real"
        }
        VarType::Integer => {
            // `check` guarantees integral values within i32.
            for (name, bound) in [("min", v.min), ("max", v.max)] {
                if let Some(b) = bound.filter(|b| b.is_finite()) {
                    t.add(name, &(b as i32).to_string());
                }
            }
            if start {
                t.add("start", &(v.start as i32).to_string());
            }
            "Integer"
        }
        VarType::Boolean => {
            if start {
                t.add("start", if v.start != 0.0 { "true" } else { "false" });
            }
            "Boolean"
        }
        VarType::Enumeration(e) => {
            t.add("declaredType", e.name);
            if start {
                t.add("start", &(v.start as i32).to_string());
            }
            "Enumeration"
        }
    };
    let _ = writeln!(x, "      <{tag}{}/>", t.0);
    x.push_str("    </ScalarVariable>\n");
}

/// Writes `dependencies` / `dependenciesKind` for 0-based value references (rendered 1-based).
fn dependency_attrs(a: &mut Attrs, deps: &[usize]) {
    let idx: Vec<String> = deps.iter().map(|d| (d + 1).to_string()).collect();
    a.add("dependencies", &idx.join(" "));
    if !deps.is_empty() {
        a.add("dependenciesKind", &vec!["dependent"; deps.len()].join(" "));
    }
}

/// The direct dependencies of variable `i` on the inputs and (ME) the continuous states,
/// sorted.
pub(crate) fn continuous_dependencies(desc: &Description, i: usize) -> Vec<usize> {
    let mut deps = desc.variables[i].depends_on.clone();
    if let Some(states) = desc.state_dependencies.get(i) {
        deps.extend_from_slice(states);
    }
    deps.sort_unstable();
    deps.dedup();
    deps
}

fn render_structure(desc: &Description, x: &mut String) {
    let vars = &desc.variables;
    let outputs: Vec<usize> = (0..vars.len())
        .filter(|&i| vars[i].causality == Causality::Output)
        .collect();
    // ME: the continuous states and their derivatives are initial unknowns too (FMI 2.0.5
    // section 2.2.8), also when they are local variables.
    let initial: Vec<usize> = (0..vars.len())
        .filter(|&i| {
            is_initial_unknown(&vars[i])
                || ((desc.states.contains(&i) || desc.derivatives.contains(&i))
                    && vars[i].initial == Some(seatvib_fmi::Initial::Calculated))
        })
        .collect();
    if outputs.is_empty() && initial.is_empty() {
        x.push_str("  <ModelStructure/>\n");
        return;
    }
    x.push_str("  <ModelStructure>\n");
    if !outputs.is_empty() {
        // At communication points (CS) the knowns are the inputs; in continuous-time mode (ME)
        // also the continuous states: list the direct dependencies exactly; "" means none.
        x.push_str("    <Outputs>\n");
        for &i in &outputs {
            let deps = continuous_dependencies(desc, i);
            let mut a = Attrs::new();
            a.add("index", &(i + 1).to_string());
            dependency_attrs(&mut a, &deps);
            let _ = writeln!(x, "      <Unknown{}/>", a.0);
        }
        x.push_str("    </Outputs>\n");
    }
    if !desc.derivatives.is_empty() {
        x.push_str("    <Derivatives>\n");
        for &i in &desc.derivatives {
            let deps = continuous_dependencies(desc, i);
            let mut a = Attrs::new();
            a.add("index", &(i + 1).to_string());
            dependency_attrs(&mut a, &deps);
            let _ = writeln!(x, "      <Unknown{}/>", a.0);
        }
        x.push_str("    </Derivatives>\n");
    }
    if !initial.is_empty() {
        // In Initialization Mode the knowns are the inputs and the variables with
        // initial="exact", i.e. the parameters (FMI 2.0.5, section 2.2.8). A calculated
        // output or parameter is computed from the parameters, so they are listed, together
        // with the same direct-feedthrough inputs as at communication points.
        let params: Vec<usize> = (0..vars.len())
            .filter(|&i| vars[i].causality == Causality::Parameter)
            .collect();
        x.push_str("    <InitialUnknowns>\n");
        for &i in &initial {
            let mut deps: Vec<usize> = params
                .iter()
                .copied()
                .chain(vars[i].depends_on.iter().copied())
                .collect();
            deps.sort_unstable();
            deps.dedup();
            let mut a = Attrs::new();
            a.add("index", &(i + 1).to_string());
            dependency_attrs(&mut a, &deps);
            let _ = writeln!(x, "      <Unknown{}/>", a.0);
        }
        x.push_str("    </InitialUnknowns>\n");
    }
    x.push_str("  </ModelStructure>\n");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floats_are_shortest_round_trip() {
        for (x, s) in [
            (0.01, "0.01"),
            (90400.0, "90400.0"),
            (1e-7, "1e-7"),
            (-0.5, "-0.5"),
            (57.295_779_513_082_32, "57.29577951308232"),
            (1.0 / 9.80665, "0.10197162129779283"),
        ] {
            assert_eq!(format_f64(x).as_deref(), Some(s));
        }
        for x in [
            0.1,
            1.0 / 3.0,
            2.2706212052,
            1e300,
            5e-324,
            f64::MAX,
            -f64::MIN_POSITIVE,
        ] {
            let s = format_f64(x).unwrap();
            assert_eq!(s.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{s}");
            assert!(!s.contains("inf") && !s.contains("NaN"));
        }
        assert_eq!(format_f64(f64::NAN), None);
        assert_eq!(format_f64(f64::INFINITY), None);
    }

    #[test]
    fn escaping() {
        assert_eq!(
            escape("a<b & \"c\" 'd'>\n"),
            "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;&#10;"
        );
    }
}
