//! Validation of a [`Description`] against the FMI 2.0.5 rules for a Co-Simulation FMU.
//!
//! The XML schema only checks shapes; the standard has many more rules (section 2.2.7: which
//! combinations of causality, variability and initial are legal, which variables need a start
//! value; section 2.2.8: what `ModelStructure` lists). [`check`] enforces them on the Rust table,
//! so a broken table fails in a unit test instead of in a master.

use std::collections::{HashMap, HashSet};

use seatvib_fmi::{
    units, Causality, Description, EnumType, Initial, VarType, Variability, Variable,
};

/// Checks a description; `Err` lists every problem found, one per line, each naming the
/// variable (with its value reference) and the rule it breaks.
pub fn check(desc: &Description) -> Result<(), String> {
    let mut problems = Vec::new();
    check_info(desc, &mut problems);
    check_enum_types(desc, &mut problems);
    check_variables(desc, &mut problems);
    let expected = seatvib_fmi::vars::guid(
        desc.info.model_identifier,
        desc.info.version,
        &desc.variables,
    );
    if desc.guid != expected {
        problems.push(format!(
            "GUID {} does not match the variable table (expected {expected}): build the \
             description with seatvib_fmi::describe",
            desc.guid
        ));
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(problems.join("\n"))
    }
}

/// The `initial` attribute in force: the declared one, or the standard's default for the
/// causality and variability (FMI 2.0.5, table in section 2.2.7). `None` for inputs, which
/// have no `initial` attribute.
pub fn effective_initial(v: &Variable) -> Option<Initial> {
    if let Some(i) = v.initial {
        return Some(i);
    }
    match (v.causality, v.variability) {
        (Causality::Input, _) => None,
        (_, Variability::Constant) => Some(Initial::Exact),
        (Causality::Parameter, _) => Some(Initial::Exact),
        _ => Some(Initial::Calculated),
    }
}

/// Whether the variable carries a start value in the XML (initial exact/approx, or an input).
pub fn has_start(v: &Variable) -> bool {
    v.causality == Causality::Input
        || matches!(effective_initial(v), Some(Initial::Exact | Initial::Approx))
}

/// Whether the variable is an initial unknown (FMI 2.0.5 section 2.2.8): an output with
/// initial calculated or approx, or a calculated parameter (there are no exposed states in a
/// Co-Simulation FMU).
pub fn is_initial_unknown(v: &Variable) -> bool {
    match v.causality {
        Causality::Output => matches!(
            effective_initial(v),
            Some(Initial::Calculated | Initial::Approx)
        ),
        Causality::CalculatedParameter => true,
        _ => false,
    }
}

/// Checks an FMI `generationDateAndTime` in the form `YYYY-MM-DDThh:mm:ssZ`.
pub fn check_date_time(s: &str) -> Result<(), String> {
    let b = s.as_bytes();
    let shape_ok = b.len() == 20
        && b.iter().enumerate().all(|(i, &c)| match i {
            4 | 7 => c == b'-',
            10 => c == b'T',
            13 | 16 => c == b':',
            19 => c == b'Z',
            _ => c.is_ascii_digit(),
        });
    if !shape_ok {
        return Err(format!(
            "generationDateAndTime {s:?} is not of the form YYYY-MM-DDThh:mm:ssZ"
        ));
    }
    let num = |r: std::ops::Range<usize>| s[r].parse::<u32>().unwrap_or(u32::MAX);
    let (month, day, hour, minute, second) =
        (num(5..7), num(8..10), num(11..13), num(14..16), num(17..19));
    if !(1..=12).contains(&month)
        || !(1..=31).contains(&day)
        || hour > 23
        || minute > 59
        || second > 59
    {
        return Err(format!(
            "generationDateAndTime {s:?} is not a valid date and time"
        ));
    }
    Ok(())
}

fn check_info(desc: &Description, problems: &mut Vec<String>) {
    let info = &desc.info;
    let id = info.model_identifier;
    let mut chars = id.chars();
    let is_c_ident = matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !is_c_ident {
        problems.push(format!(
            "modelIdentifier {id:?} is not a C identifier (it names the shared library and \
             prefixes its functions)"
        ));
    }
    for (what, value) in [("description", info.description), ("version", info.version)] {
        if value.trim().is_empty() {
            problems.push(format!("model {what} is empty"));
        }
    }
    for (what, value) in [
        ("description", info.description),
        ("author", info.author),
        ("license", info.license),
        ("copyright", info.copyright),
    ] {
        if let Err(e) = xml_string_ok(value) {
            problems.push(format!("model {what}: {e}"));
        }
    }
    if let Err(e) = normalized_string_ok(info.version) {
        problems.push(format!("model version: {e}"));
    }
    let de = &info.default_experiment;
    if !(de.start_time.is_finite() && de.stop_time.is_finite() && de.step_size.is_finite()) {
        problems.push("DefaultExperiment: start, stop and step size must be finite".into());
    } else {
        if de.stop_time <= de.start_time {
            problems.push(format!(
                "DefaultExperiment: stopTime {} is not after startTime {}",
                de.stop_time, de.start_time
            ));
        }
        if de.step_size <= 0.0 {
            problems.push(format!(
                "DefaultExperiment: stepSize {} is not positive",
                de.step_size
            ));
        }
    }
    if desc.variables.is_empty() {
        problems.push("the variable table is empty (ModelVariables needs a variable)".into());
    }
}

fn check_enum_types(desc: &Description, problems: &mut Vec<String>) {
    let mut names = HashSet::new();
    let var_names: HashSet<&str> = desc.variables.iter().map(|v| v.name.as_ref()).collect();
    for t in desc.info.enum_types {
        if let Err(e) = normalized_string_ok(t.name) {
            problems.push(format!("enumeration type {:?}: {e}", t.name));
        }
        if !names.insert(t.name) {
            problems.push(format!("enumeration type {:?} is declared twice", t.name));
        }
        if var_names.contains(t.name) {
            problems.push(format!(
                "enumeration type {:?} has the name of a variable (SimpleType names must differ \
                 from ScalarVariable names)",
                t.name
            ));
        }
        if t.items.is_empty() {
            problems.push(format!("enumeration type {:?} has no items", t.name));
        }
        let mut items = HashSet::new();
        for (item, description) in t.items {
            if let Err(e) = normalized_string_ok(item) {
                problems.push(format!("enumeration type {:?}, item {item:?}: {e}", t.name));
            }
            if let Err(e) = xml_string_ok(description) {
                problems.push(format!(
                    "enumeration type {:?}, item {item:?} description: {e}",
                    t.name
                ));
            }
            if !items.insert(*item) {
                problems.push(format!(
                    "enumeration type {:?}: item {item:?} appears twice",
                    t.name
                ));
            }
        }
    }
}

fn declared_enum(desc: &Description, t: &EnumType) -> bool {
    desc.info.enum_types.contains(&t)
}

fn check_variables(desc: &Description, problems: &mut Vec<String>) {
    let mut seen: HashMap<&str, usize> = HashMap::new();
    for (vr, v) in desc.variables.iter().enumerate() {
        let mut p = |msg: String| problems.push(format!("variable {:?} (vr {vr}): {msg}", v.name));
        if let Some(first) = seen.insert(v.name.as_ref(), vr) {
            p(format!("name already used by vr {first}"));
        }
        if let Err(e) = structured_name_ok(&v.name) {
            p(e);
        }
        if let Err(e) = xml_string_ok(&v.description) {
            p(format!("description: {e}"));
        }
        if u32::try_from(vr).is_err() {
            p("value reference does not fit in fmi2ValueReference".into());
        }
        if let Err(e) = legal_combination(v) {
            p(e);
        }
        if v.var_type != VarType::Real && v.variability == Variability::Continuous {
            p("only Real variables may be continuous".into());
        }
        check_values(desc, v, &mut p);
        check_units(v, &mut p);
        check_dependencies(desc, v, &mut p);
    }
}

fn legal_combination(v: &Variable) -> Result<(), String> {
    use Causality as C;
    use Initial as I;
    use Variability as V;
    if v.causality == C::Input && v.initial.is_some() {
        return Err("an input must not declare `initial`".into());
    }
    let initial = effective_initial(v);
    let allowed: &[Initial] = match (v.causality, v.variability) {
        (C::Parameter, V::Fixed | V::Tunable) => &[I::Exact],
        (C::CalculatedParameter, V::Fixed | V::Tunable) => &[I::Calculated, I::Approx],
        (C::Input, V::Discrete | V::Continuous) => return Ok(()),
        (C::Output | C::Local, V::Constant) => &[I::Exact],
        (C::Local, V::Fixed | V::Tunable) => &[I::Calculated, I::Approx],
        (C::Output | C::Local, V::Discrete | V::Continuous) => {
            &[I::Calculated, I::Exact, I::Approx]
        }
        (c, var) => {
            return Err(format!(
                "causality {} with variability {} is not allowed",
                causality_str(c),
                variability_str(var)
            ))
        }
    };
    match initial {
        Some(i) if allowed.contains(&i) => Ok(()),
        Some(i) => Err(format!(
            "initial {} is not allowed with causality {} and variability {}",
            initial_str(i),
            causality_str(v.causality),
            variability_str(v.variability)
        )),
        None => Err("missing initial".into()),
    }
}

fn check_values(desc: &Description, v: &Variable, p: &mut impl FnMut(String)) {
    let with_start = has_start(v);
    if with_start && !v.start.is_finite() {
        p(format!("start value {} is not finite", v.start));
    }
    for (what, bound) in [("min", v.min), ("max", v.max)] {
        if bound.is_some_and(f64::is_nan) {
            p(format!("{what} is NaN"));
        }
    }
    if v.min == Some(f64::INFINITY) || v.max == Some(f64::NEG_INFINITY) {
        p("range excludes every value".into());
    }
    if let (Some(lo), Some(hi)) = (v.min, v.max) {
        if lo > hi {
            p(format!("min {lo} is larger than max {hi}"));
        }
    }
    let out_of_range = v.min.is_some_and(|lo| v.start < lo) || v.max.is_some_and(|hi| v.start > hi);
    if with_start && v.start.is_finite() && out_of_range {
        p(format!(
            "start value {} is outside [{}, {}]",
            v.start,
            v.min.map_or("-inf".into(), |x| x.to_string()),
            v.max.map_or("inf".into(), |x| x.to_string())
        ));
    }
    let is_int = |x: f64| x.fract() == 0.0 && x >= f64::from(i32::MIN) && x <= f64::from(i32::MAX);
    match v.var_type {
        VarType::Real => {}
        VarType::Integer => {
            if with_start && v.start.is_finite() && !is_int(v.start) {
                p(format!("Integer start value {} is not an i32", v.start));
            }
            for (what, bound) in [("min", v.min), ("max", v.max)] {
                if let Some(b) = bound.filter(|b| b.is_finite()) {
                    if !is_int(b) {
                        p(format!("Integer {what} {b} is not an i32"));
                    }
                }
            }
        }
        VarType::Boolean => {
            if with_start && v.start != 0.0 && v.start != 1.0 {
                p(format!("Boolean start value {} is not 0 or 1", v.start));
            }
            if v.min.is_some() || v.max.is_some() {
                p("a Boolean has no min/max".into());
            }
        }
        VarType::Enumeration(t) => {
            if !declared_enum(desc, t) {
                p(format!(
                    "enumeration type {:?} is not in the model's enum_types",
                    t.name
                ));
            }
            let n = t.items.len() as f64;
            if with_start
                && v.start.is_finite()
                && !(is_int(v.start) && v.start >= 1.0 && v.start <= n)
            {
                p(format!(
                    "start value {} is not an item of {:?} (1..={})",
                    v.start,
                    t.name,
                    t.items.len()
                ));
            }
            if v.min.is_some() || v.max.is_some() {
                p("an Enumeration variable takes its range from its type: no min/max".into());
            }
        }
    }
}

fn check_units(v: &Variable, p: &mut impl FnMut(String)) {
    if v.var_type != VarType::Real && (v.unit.is_some() || v.display_unit.is_some()) {
        p("only Real variables have a unit".into());
        return;
    }
    match (v.unit, v.display_unit) {
        (None, Some(d)) => p(format!("display unit {d:?} without a unit")),
        (Some(u), d) => match units::unit(u) {
            None => p(format!(
                "unit {u:?} is not defined in seatvib_fmi::units::UNITS"
            )),
            Some(unit) => {
                if let Some(d) = d {
                    if !unit.display.iter().any(|(name, _)| *name == d) {
                        p(format!("display unit {d:?} is not a display unit of {u:?}"));
                    }
                }
            }
        },
        (None, None) => {}
    }
}

fn check_dependencies(desc: &Description, v: &Variable, p: &mut impl FnMut(String)) {
    if v.depends_on.is_empty() {
        return;
    }
    let is_derivative = desc
        .derivatives
        .iter()
        .any(|&d| desc.variables.get(d).is_some_and(|d| d.name == v.name));
    if !is_derivative
        && !matches!(
            v.causality,
            Causality::Output | Causality::CalculatedParameter
        )
    {
        p("only outputs and calculated parameters declare dependencies (and ME state derivatives)".into());
        return;
    }
    let mut seen = HashSet::new();
    for &d in &v.depends_on {
        if !seen.insert(d) {
            p(format!("dependency on vr {d} is listed twice"));
        }
        match desc.variables.get(d) {
            None => p(format!("dependency on vr {d}, which does not exist")),
            Some(dep) if dep.causality != Causality::Input => p(format!(
                "dependency on {:?} (vr {d}), which is not an input",
                dep.name
            )),
            Some(_) => {}
        }
    }
}

/// Checks a name against the `structured` naming convention of FMI 2.0 (section 2.2.9):
/// `name := identifier | "der(" identifier ["," unsignedInteger] ")"`, identifiers made of
/// `bname [arrayIndices]` parts joined by `.`, where `bname` is a C-like name or a quoted name.
/// Array indices are 1-based in seatvib (`K[1,2]`); 0 is refused.
pub fn structured_name_ok(name: &str) -> Result<(), String> {
    let b = name.as_bytes();
    let err = |why: &str| Err(format!("name {name:?} is not a structured FMI name: {why}"));
    if b.is_empty() {
        return err("empty");
    }
    let mut i = 0;
    let der = name.starts_with("der(");
    if der {
        i = 4;
    }
    if let Err(why) = identifier(b, &mut i) {
        return err(why);
    }
    if der {
        if b.get(i) == Some(&b',') {
            i += 1;
            if unsigned(b, &mut i).is_err() {
                return err("der(...) order is not an unsigned integer");
            }
        }
        if b.get(i) != Some(&b')') {
            return err("der( is not closed");
        }
        i += 1;
    }
    if i != b.len() {
        return err(&format!("unexpected character at byte {i}"));
    }
    Ok(())
}

fn identifier(b: &[u8], i: &mut usize) -> Result<(), &'static str> {
    loop {
        bname(b, i)?;
        if b.get(*i) == Some(&b'[') {
            *i += 1;
            loop {
                let n = unsigned(b, i)?;
                if n == 0 {
                    return Err("array indices start at 1");
                }
                match b.get(*i) {
                    Some(b',') => *i += 1,
                    Some(b']') => {
                        *i += 1;
                        break;
                    }
                    _ => return Err("array index list not closed by ]"),
                }
            }
        }
        if b.get(*i) == Some(&b'.') {
            *i += 1;
        } else {
            return Ok(());
        }
    }
}

fn bname(b: &[u8], i: &mut usize) -> Result<(), &'static str> {
    let nondigit = |c: u8| c == b'_' || c.is_ascii_alphabetic();
    match b.get(*i) {
        Some(&c) if nondigit(c) => {
            *i += 1;
            while b
                .get(*i)
                .is_some_and(|&c| nondigit(c) || c.is_ascii_digit())
            {
                *i += 1;
            }
            Ok(())
        }
        Some(b'\'') => {
            *i += 1;
            let start = *i;
            loop {
                match b.get(*i) {
                    None => return Err("quoted name not closed"),
                    Some(b'\'') if *i > start => {
                        *i += 1;
                        return Ok(());
                    }
                    Some(b'\'') => return Err("empty quoted name"),
                    Some(b'\\') => {
                        if !matches!(
                            b.get(*i + 1),
                            Some(
                                b'\''
                                    | b'"'
                                    | b'?'
                                    | b'\\'
                                    | b'a'
                                    | b'b'
                                    | b'f'
                                    | b'n'
                                    | b'r'
                                    | b't'
                                    | b'v'
                            )
                        ) {
                            return Err("bad escape in quoted name");
                        }
                        *i += 2;
                    }
                    Some(&c)
                        if c.is_ascii_alphanumeric()
                            || b"_!#$%&()*+,-./:;<>=?@[]^{}|~ ".contains(&c) =>
                    {
                        *i += 1
                    }
                    Some(_) => return Err("character not allowed in a quoted name"),
                }
            }
        }
        _ => Err("a name part must start with a letter, '_' or a quote"),
    }
}

fn unsigned(b: &[u8], i: &mut usize) -> Result<u64, &'static str> {
    let start = *i;
    while b.get(*i).is_some_and(u8::is_ascii_digit) {
        *i += 1;
    }
    if *i == start {
        return Err("expected an unsigned integer");
    }
    std::str::from_utf8(&b[start..*i])
        .ok()
        .and_then(|s| s.parse().ok())
        .ok_or("integer too large")
}

/// Characters XML 1.0 can carry (as text or escaped).
fn xml_char(c: char) -> bool {
    matches!(c, '\t' | '\n' | '\r') || (c >= ' ' && c != '\u{FFFE}' && c != '\u{FFFF}')
}

fn xml_string_ok(s: &str) -> Result<(), String> {
    match s.chars().find(|&c| !xml_char(c)) {
        Some(c) => Err(format!("contains {c:?}, which XML cannot carry")),
        None => Ok(()),
    }
}

fn normalized_string_ok(s: &str) -> Result<(), String> {
    xml_string_ok(s)?;
    if s.contains(['\t', '\n', '\r']) {
        return Err(format!("{s:?} contains a tab or line break"));
    }
    Ok(())
}

/// FMI spelling of a causality.
pub fn causality_str(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

/// FMI spelling of a variability.
pub fn variability_str(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// FMI spelling of an `initial` value.
pub fn initial_str(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn structured_names() {
        for ok in [
            "x",
            "seat_z",
            "K[1,2]",
            "pole_re[3]",
            "a.b[2].c",
            "der(x)",
            "der(a.b,2)",
            "'a b'",
        ] {
            assert!(structured_name_ok(ok).is_ok(), "{ok}");
        }
        for bad in [
            "", "1x", "K[1, 2]", "K[0]", "K[]", "a..b", "a b", "der(x", "x]", "''", "K[1",
        ] {
            assert!(structured_name_ok(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn date_time() {
        assert!(check_date_time("2026-01-01T00:00:00Z").is_ok());
        for bad in [
            "2026-01-01 00:00:00Z",
            "2026-13-01T00:00:00Z",
            "2026-01-01T00:00:00",
            "x",
        ] {
            assert!(check_date_time(bad).is_err(), "{bad}");
        }
    }
}
