//! The FMI 3.0 modelDescription.xml writer: the same checked variable table as the FMI 2.0
//! writer ([`crate::render`]), in FMI 3.0 form.
//!
//! What differs from FMI 2.0: typed variable elements (`<Float64>`, `<Int32>`, `<Boolean>`,
//! `<Enumeration>`) instead of `<ScalarVariable>`; `instantiationToken` (the FMI 2.0 GUID: the
//! same table hash, so one binary checks both); `derivative` and the ModelStructure
//! `dependencies` name value references, not indices; `<EnumerationType>`; the FMI 3.0-only
//! variables of [`seatvib_fmi::fmi3::Fmi3Extras`] (`time`, and `event_indicators` with
//! `<EventIndicator>` for a model with event indicators); the capability flags of FMI 3.0
//! (`providesAdjointDerivatives`, `hasEventMode="false"`, no early return).
//!
//! Units: a Float64 variable takes its unit and display unit from a declared `<Float64Type>`
//! (one per unit and display unit the table uses, named after them: `m`, `m [mm]`), not from
//! attributes of its own. Both forms are FMI 3.0; the declared type is the one rust-fmi 0.8's
//! FMI 3.0 reader accepts (its `<Float64>` has no `unit` attribute), and it keeps the
//! units in one place.

use std::fmt::Write as _;

use seatvib_fmi::fmi3::{Fmi3Array, Fmi3Extras, EVENT_INDICATORS_NAME, TIME_NAME};
use seatvib_fmi::{Causality, Description, VarType, Variable};

use crate::check::{
    causality_str, check, check_date_time, effective_initial, has_start, initial_str,
    is_initial_unknown, variability_str,
};
use crate::xml::{continuous_dependencies, escape, render_units_with, Attrs};

/// Renders the FMI 3.0 `modelDescription.xml` of an FMU (Co-Simulation, and Model Exchange
/// when the model's capabilities say so). Refuses what [`check`] rejects, a malformed date, and
/// a table that already uses a name of the FMI 3.0-only variables.
///
/// Element order is the FMI 3.0 schema's: ModelExchange, CoSimulation, UnitDefinitions,
/// TypeDefinitions, LogCategories, DefaultExperiment, ModelVariables, ModelStructure (Output,
/// ContinuousStateDerivative, InitialUnknown, EventIndicator).
pub fn render3(desc: &Description, generation_date_and_time: &str) -> Result<String, String> {
    check(desc)?;
    check_date_time(generation_date_and_time)?;
    for name in [TIME_NAME, EVENT_INDICATORS_NAME] {
        if desc.variables.iter().any(|v| v.name == name) {
            return Err(format!(
                "variable name '{name}' is reserved for the FMI 3.0 description"
            ));
        }
    }
    let extras = Fmi3Extras::of(desc);
    let info = &desc.info;
    let caps = &desc.capabilities;
    let yes_no = |b: bool| if b { "true" } else { "false" };
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");

    let mut root = Attrs::new();
    root.add("fmiVersion", "3.0")
        .add("modelName", info.model_identifier)
        .add("instantiationToken", &desc.guid)
        .opt("description", info.description)
        .opt("author", info.author)
        .opt("version", info.version)
        .opt("copyright", info.copyright)
        .opt("license", info.license)
        .add("generationTool", &crate::generation_tool())
        .add("generationDateAndTime", generation_date_and_time)
        .add("variableNamingConvention", "structured");
    let _ = writeln!(x, "<fmiModelDescription{}>", root.0);

    // The attributes every interface shares (fmi3InterfaceType.xsd).
    let common = |a: &mut Attrs| {
        a.add("modelIdentifier", info.model_identifier)
            .add("canBeInstantiatedOnlyOncePerProcess", "false")
            .add("canGetAndSetFMUState", "true")
            .add("canSerializeFMUState", "true")
            .add(
                "providesDirectionalDerivatives",
                yes_no(caps.directional_derivatives),
            )
            // fmi3GetAdjointDerivative is J^T seed from the same exact partials.
            .add(
                "providesAdjointDerivatives",
                yes_no(caps.directional_derivatives),
            )
            .add("providesPerElementDependencies", "false");
    };
    if caps.model_exchange {
        let mut me = Attrs::new();
        common(&mut me);
        me.add("needsCompletedIntegratorStep", "false")
            .add("providesEvaluateDiscreteStates", "false");
        let _ = writeln!(x, "  <ModelExchange{}/>", me.0);
    }
    let mut cs = Attrs::new();
    common(&mut cs);
    cs.add("canHandleVariableCommunicationStepSize", "true")
        .add(
            "maxOutputDerivativeOrder",
            &caps.max_output_derivative_order.to_string(),
        )
        .add("providesIntermediateUpdate", "false")
        .add("mightReturnEarlyFromDoStep", "false")
        .add("canReturnEarlyAfterIntermediateUpdate", "false")
        .add("hasEventMode", "false")
        .add("providesEvaluateDiscreteStates", "false");
    let _ = writeln!(x, "  <CoSimulation{}/>", cs.0);

    render_units_with(desc, &["s"], &mut x);
    let float_types = float_types(desc);
    render_types(desc, &float_types, &mut x);

    x.push_str("  <LogCategories>\n");
    for (name, description) in crate::LOG_CATEGORIES {
        let mut a = Attrs::new();
        a.add("name", name)
            .opt("description", &description.replace("fmi2", "fmi3"));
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
        if let Some(a) = extras.array_of(vr) {
            // An array replaces its scalar elements, where its first element was.
            if vr == a.first {
                render_array(desc, a, &float_types, &mut x);
            }
            continue;
        }
        // A state derivative names its state by value reference.
        let derivative_of = desc
            .derivatives
            .iter()
            .position(|&d| d == vr)
            .map(|i| desc.states[i]);
        render_variable(vr, v, derivative_of, &float_types, &mut x);
    }
    let mut t = Attrs::new();
    t.add("name", TIME_NAME)
        .add("valueReference", &extras.time.to_string())
        .add("description", "Simulation time")
        .add("causality", "independent")
        .add("variability", "continuous")
        .add("declaredType", &float_type_name(Some("s"), None));
    let _ = writeln!(x, "    <Float64{}/>", t.0);
    if let Some((vr, n)) = extras.event_indicators {
        let mut e = Attrs::new();
        e.add("name", EVENT_INDICATORS_NAME)
            .add("valueReference", &vr.to_string())
            .add(
                "description",
                "Event indicators of Model Exchange: an event is due where one changes sign",
            )
            .add("causality", "local")
            .add("variability", "continuous")
            .add("initial", "calculated");
        let _ = writeln!(x, "    <Float64{}>", e.0);
        let _ = writeln!(x, "      <Dimension start=\"{n}\"/>");
        x.push_str("    </Float64>\n");
    }
    x.push_str("  </ModelVariables>\n");

    render_structure(desc, &extras, &mut x);
    x.push_str("</fmiModelDescription>\n");
    Ok(x)
}

/// The name of the declared Float64 type of a unit and display unit.
fn float_type_name(unit: Option<&str>, display_unit: Option<&str>) -> String {
    match (unit, display_unit) {
        (Some(u), Some(d)) => format!("{u} [{d}]"),
        (Some(u), None) => u.to_string(),
        _ => String::new(),
    }
}

/// The (unit, display unit) pairs of the Float64 variables, `time`'s `s` first, in order of
/// appearance.
fn float_types(desc: &Description) -> Vec<(&'static str, Option<&'static str>)> {
    let mut out = vec![("s", None)];
    for v in &desc.variables {
        if let (VarType::Real, Some(unit)) = (v.var_type, v.unit) {
            if !out.contains(&(unit, v.display_unit)) {
                out.push((unit, v.display_unit));
            }
        }
    }
    out
}

fn render_types(
    desc: &Description,
    float_types: &[(&'static str, Option<&'static str>)],
    x: &mut String,
) {
    let types = desc.info.enum_types;
    x.push_str("  <TypeDefinitions>\n");
    for &(unit, display) in float_types {
        let mut a = Attrs::new();
        a.add("name", &float_type_name(Some(unit), display))
            .add("unit", unit)
            .opt("displayUnit", display.unwrap_or(""));
        let _ = writeln!(x, "    <Float64Type{}/>", a.0);
    }
    for t in types {
        let _ = writeln!(x, "    <EnumerationType name=\"{}\">", escape(t.name));
        for (i, (name, description)) in t.items.iter().enumerate() {
            let mut a = Attrs::new();
            a.add("name", name)
                .add("value", &(i + 1).to_string())
                .opt("description", description);
            let _ = writeln!(x, "      <Item{}/>", a.0);
        }
        x.push_str("    </EnumerationType>\n");
    }
    x.push_str("  </TypeDefinitions>\n");
}

fn render_variable(
    vr: usize,
    v: &Variable,
    derivative_of: Option<usize>,
    float_types: &[(&'static str, Option<&'static str>)],
    x: &mut String,
) {
    let tag = match v.var_type {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
        VarType::Enumeration(_) => "Enumeration",
    };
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
    let start = has_start(v);
    match v.var_type {
        VarType::Real => {
            if let Some(state) = derivative_of {
                a.add("derivative", &state.to_string());
            }
            if let Some(unit) = v.unit {
                debug_assert!(float_types.contains(&(unit, v.display_unit)));
                a.add("declaredType", &float_type_name(Some(unit), v.display_unit));
            }
            if let Some(lo) = v.min {
                a.num("min", lo);
            }
            if let Some(hi) = v.max {
                a.num("max", hi);
            }
            if start {
                a.num("start", v.start);
            }
        }
        VarType::Integer | VarType::Enumeration(_) => {
            if let VarType::Enumeration(e) = v.var_type {
                a.add("declaredType", e.name);
            }
            // `check` guarantees integral values within i32.
            for (name, bound) in [("min", v.min), ("max", v.max)] {
                if let Some(b) = bound.filter(|b| b.is_finite()) {
                    a.add(name, &(b as i32).to_string());
                }
            }
            if start {
                a.add("start", &(v.start as i32).to_string());
            }
        }
        VarType::Boolean => {
            if start {
                a.add("start", if v.start != 0.0 { "true" } else { "false" });
            }
        }
    }
    let _ = writeln!(x, "    <{tag}{}/>", a.0);
}

/// An array variable ([`Fmi3Array`]): the attributes its elements share, their start values
/// as a list, and its `<Dimension>`s.
fn render_array(
    desc: &Description,
    a: &Fmi3Array,
    float_types: &[(&'static str, Option<&'static str>)],
    x: &mut String,
) {
    let elements = &desc.variables[a.first..a.first + a.len()];
    let v = &elements[0];
    let dims: Vec<String> = a.dims.iter().map(usize::to_string).collect();
    let description = format!(
        "{}-element array of the FMI 2.0 scalars {}..{}; {}: {}",
        dims.join("x"),
        elements[0].name,
        elements[elements.len() - 1].name,
        elements[0].name,
        v.description
    );
    let mut attrs = Attrs::new();
    attrs
        .add("name", &a.name)
        .add("valueReference", &a.vr.to_string())
        .add("description", &description)
        .add("causality", causality_str(v.causality))
        .add("variability", variability_str(v.variability));
    if let Some(i) = effective_initial(v) {
        attrs.add("initial", initial_str(i));
    }
    if let Some(unit) = v.unit {
        debug_assert!(float_types.contains(&(unit, v.display_unit)));
        attrs.add("declaredType", &float_type_name(Some(unit), v.display_unit));
    }
    if let Some(lo) = v.min {
        attrs.num("min", lo);
    }
    if let Some(hi) = v.max {
        attrs.num("max", hi);
    }
    if has_start(v) {
        let starts: Vec<String> = elements
            .iter()
            .filter_map(|e| crate::format_f64(e.start))
            .collect();
        attrs.add("start", &starts.join(" "));
    }
    let _ = writeln!(x, "    <Float64{}>", attrs.0);
    for d in &a.dims {
        let _ = writeln!(x, "      <Dimension start=\"{d}\"/>");
    }
    x.push_str("    </Float64>\n");
}

/// Writes `dependencies` / `dependenciesKind` as value references.
fn dependency_attrs(a: &mut Attrs, deps: &[usize]) {
    let refs: Vec<String> = deps.iter().map(usize::to_string).collect();
    a.add("dependencies", &refs.join(" "));
    if !deps.is_empty() {
        a.add("dependenciesKind", &vec!["dependent"; deps.len()].join(" "));
    }
}

/// The FMI 3.0 value reference of table variable `vr`: its array's, or its own.
fn ref3(extras: &Fmi3Extras, vr: usize) -> usize {
    extras.array_of(vr).map_or(vr, |a| a.vr as usize)
}

/// Unknowns `(table vr, dependencies)` as FMI 3.0 value references: the elements of an array
/// become one unknown with the union of their dependencies.
fn grouped(extras: &Fmi3Extras, unknowns: Vec<(usize, Vec<usize>)>) -> Vec<(usize, Vec<usize>)> {
    let mut out: Vec<(usize, Vec<usize>)> = Vec::new();
    for (vr, deps) in unknowns {
        let r = ref3(extras, vr);
        let mut deps: Vec<usize> = deps.into_iter().map(|d| ref3(extras, d)).collect();
        match out.iter_mut().find(|(u, _)| *u == r) {
            Some((_, existing)) => existing.append(&mut deps),
            None => out.push((r, deps)),
        }
    }
    for (_, deps) in &mut out {
        deps.sort_unstable();
        deps.dedup();
    }
    out
}

fn render_structure(desc: &Description, extras: &Fmi3Extras, x: &mut String) {
    let vars = &desc.variables;
    let outputs: Vec<usize> = (0..vars.len())
        .filter(|&i| vars[i].causality == Causality::Output)
        .collect();
    // As FMI 2.0 (section 2.4.8 of FMI 3.0): outputs and calculated parameters, and in ME the
    // continuous states and their derivatives that are calculated.
    let initial: Vec<usize> = (0..vars.len())
        .filter(|&i| {
            is_initial_unknown(&vars[i])
                || ((desc.states.contains(&i) || desc.derivatives.contains(&i))
                    && vars[i].initial == Some(seatvib_fmi::Initial::Calculated))
        })
        .collect();
    let params: Vec<usize> = (0..vars.len())
        .filter(|&i| vars[i].causality == Causality::Parameter)
        .collect();
    x.push_str("  <ModelStructure>\n");
    let sections = [
        (
            "Output",
            outputs
                .iter()
                .map(|&i| (i, continuous_dependencies(desc, i)))
                .collect::<Vec<_>>(),
        ),
        (
            "ContinuousStateDerivative",
            desc.derivatives
                .iter()
                .map(|&i| (i, continuous_dependencies(desc, i)))
                .collect(),
        ),
        (
            "InitialUnknown",
            initial
                .iter()
                .map(|&i| {
                    let deps = params
                        .iter()
                        .copied()
                        .chain(vars[i].depends_on.iter().copied())
                        .collect();
                    (i, deps)
                })
                .collect(),
        ),
    ];
    for (tag, unknowns) in sections {
        for (vr, deps) in grouped(extras, unknowns) {
            let mut a = Attrs::new();
            a.add("valueReference", &vr.to_string());
            dependency_attrs(&mut a, &deps);
            let _ = writeln!(x, "    <{tag}{}/>", a.0);
        }
    }
    if let Some((vr, _)) = extras.event_indicators {
        // No `dependencies`: the indicators may depend on every known.
        let _ = writeln!(x, "    <EventIndicator valueReference=\"{vr}\"/>");
    }
    x.push_str("  </ModelStructure>\n");
}
