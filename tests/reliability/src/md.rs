//! The part of `modelDescription.xml` the reliability tests need: GUID, capability flags, log
//! categories and, per variable, value reference, type, causality, variability, initial,
//! start and range (FMI 2.0 defaults applied where an attribute is absent).

use std::collections::HashMap;

/// Base type of a scalar variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ty {
    /// `<Real>`.
    Real,
    /// `<Integer>`.
    Integer,
    /// `<Boolean>`.
    Boolean,
    /// `<String>`.
    String,
    /// `<Enumeration>` (accessed with the Integer functions).
    Enumeration,
}

impl Ty {
    /// The type of the get/set functions for this variable.
    pub fn access(self) -> Ty {
        match self {
            Ty::Enumeration => Ty::Integer,
            t => t,
        }
    }
}

/// `causality`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// `variability`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// `initial`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// One `<ScalarVariable>`.
#[derive(Clone, Debug)]
pub struct Var {
    /// `name`.
    pub name: String,
    /// `valueReference`.
    pub vr: u32,
    /// Base type.
    pub ty: Ty,
    /// `causality` (default local).
    pub causality: Causality,
    /// `variability` (default continuous).
    pub variability: Variability,
    /// `initial`, with the FMI 2.0 default for the causality/variability when absent.
    pub initial: Option<Initial>,
    /// `start` (Booleans as 0/1).
    pub start: Option<f64>,
    /// `min` (own or from the declared type).
    pub min: Option<f64>,
    /// `max` (own or from the declared type).
    pub max: Option<f64>,
}

/// The parsed description.
#[derive(Clone, Debug)]
pub struct ModelDescription {
    /// `modelName`.
    pub model_name: String,
    /// `guid`.
    pub guid: String,
    /// `CoSimulation/@modelIdentifier`.
    pub model_identifier: String,
    /// `canGetAndSetFMUstate`.
    pub can_get_set_state: bool,
    /// `canSerializeFMUstate`.
    pub can_serialize_state: bool,
    /// `providesDirectionalDerivative`.
    pub directional_derivative: bool,
    /// `canInterpolateInputs`.
    pub interpolate_inputs: bool,
    /// `maxOutputDerivativeOrder`.
    pub max_output_derivative_order: u32,
    /// `canHandleVariableCommunicationStepSize`.
    pub variable_step: bool,
    /// A `<ModelExchange>` element is declared.
    pub model_exchange: bool,
    /// `numberOfEventIndicators` (nz).
    pub event_indicators: usize,
    /// Number of `<ModelStructure><Derivatives>` entries (nx).
    pub states: usize,
    /// `<LogCategories>` names.
    pub log_categories: Vec<String>,
    /// The variables in document order.
    pub vars: Vec<Var>,
    /// `DefaultExperiment/@stepSize`, if any.
    pub default_step: Option<f64>,
}

fn flag(node: Option<roxmltree::Node>, name: &str) -> bool {
    node.and_then(|n| n.attribute(name))
        .map(|v| v == "true")
        .unwrap_or(false)
}

fn num(node: roxmltree::Node, name: &str) -> Option<f64> {
    node.attribute(name).and_then(|v| match v {
        "true" => Some(1.0),
        "false" => Some(0.0),
        other => other.parse().ok(),
    })
}

impl ModelDescription {
    /// Parses the XML text.
    pub fn parse(text: &str) -> Result<Self, String> {
        let doc = roxmltree::Document::parse(text).map_err(|e| e.to_string())?;
        let root = doc.root_element();
        if root.tag_name().name() != "fmiModelDescription" {
            return Err("root element is not fmiModelDescription".into());
        }
        let child = |name: &str| root.children().find(|n| n.has_tag_name(name));
        let cs = child("CoSimulation");
        let model_identifier = cs
            .and_then(|n| n.attribute("modelIdentifier"))
            .ok_or("no CoSimulation/@modelIdentifier")?
            .to_string();
        // Enumeration and other simple types: their min/max (items for enumerations).
        let mut types: HashMap<String, (Option<f64>, Option<f64>)> = HashMap::new();
        if let Some(defs) = child("TypeDefinitions") {
            for st in defs.children().filter(|n| n.has_tag_name("SimpleType")) {
                let Some(name) = st.attribute("name") else {
                    continue;
                };
                let Some(base) = st.children().find(|n| n.is_element()) else {
                    continue;
                };
                let range = if base.has_tag_name("Enumeration") {
                    let values: Vec<f64> = base
                        .children()
                        .filter(|n| n.has_tag_name("Item"))
                        .filter_map(|n| num(n, "value"))
                        .collect();
                    (
                        values.iter().cloned().reduce(f64::min),
                        values.iter().cloned().reduce(f64::max),
                    )
                } else {
                    (num(base, "min"), num(base, "max"))
                };
                types.insert(name.to_string(), range);
            }
        }
        let log_categories = child("LogCategories")
            .map(|lc| {
                lc.children()
                    .filter(|n| n.has_tag_name("Category"))
                    .filter_map(|n| n.attribute("name").map(String::from))
                    .collect()
            })
            .unwrap_or_default();
        let mut vars = Vec::new();
        let mv = child("ModelVariables").ok_or("no ModelVariables")?;
        for sv in mv.children().filter(|n| n.has_tag_name("ScalarVariable")) {
            let name = sv.attribute("name").unwrap_or("").to_string();
            let vr: u32 = sv
                .attribute("valueReference")
                .and_then(|v| v.parse().ok())
                .ok_or_else(|| format!("{name}: no valueReference"))?;
            let causality = match sv.attribute("causality").unwrap_or("local") {
                "parameter" => Causality::Parameter,
                "calculatedParameter" => Causality::CalculatedParameter,
                "input" => Causality::Input,
                "output" => Causality::Output,
                "independent" => Causality::Independent,
                _ => Causality::Local,
            };
            let variability = match sv.attribute("variability").unwrap_or("continuous") {
                "constant" => Variability::Constant,
                "fixed" => Variability::Fixed,
                "tunable" => Variability::Tunable,
                "discrete" => Variability::Discrete,
                _ => Variability::Continuous,
            };
            let initial = match sv.attribute("initial") {
                Some("exact") => Some(Initial::Exact),
                Some("approx") => Some(Initial::Approx),
                Some("calculated") => Some(Initial::Calculated),
                _ => default_initial(causality, variability),
            };
            let el = sv
                .children()
                .find(|n| n.is_element())
                .ok_or_else(|| format!("{name}: no type element"))?;
            let ty = match el.tag_name().name() {
                "Real" => Ty::Real,
                "Integer" => Ty::Integer,
                "Boolean" => Ty::Boolean,
                "String" => Ty::String,
                "Enumeration" => Ty::Enumeration,
                other => return Err(format!("{name}: unknown type element {other}")),
            };
            let declared = el.attribute("declaredType").and_then(|t| types.get(t));
            let min = num(el, "min").or(declared.and_then(|d| d.0));
            let max = num(el, "max").or(declared.and_then(|d| d.1));
            vars.push(Var {
                name,
                vr,
                ty,
                causality,
                variability,
                initial,
                start: num(el, "start"),
                min,
                max,
            });
        }
        let default_step = child("DefaultExperiment").and_then(|n| num(n, "stepSize"));
        Ok(ModelDescription {
            model_name: root.attribute("modelName").unwrap_or("").to_string(),
            guid: root.attribute("guid").ok_or("no guid")?.to_string(),
            model_identifier,
            can_get_set_state: flag(cs, "canGetAndSetFMUstate"),
            can_serialize_state: flag(cs, "canSerializeFMUstate"),
            directional_derivative: flag(cs, "providesDirectionalDerivative"),
            interpolate_inputs: flag(cs, "canInterpolateInputs"),
            max_output_derivative_order: cs
                .and_then(|n| n.attribute("maxOutputDerivativeOrder"))
                .and_then(|v| v.parse().ok())
                .unwrap_or(0),
            variable_step: flag(cs, "canHandleVariableCommunicationStepSize"),
            model_exchange: child("ModelExchange").is_some(),
            event_indicators: root
                .attribute("numberOfEventIndicators")
                .and_then(|v| v.parse().ok())
                .unwrap_or(0),
            states: child("ModelStructure")
                .and_then(|m| m.children().find(|n| n.has_tag_name("Derivatives")))
                .map(|d| d.children().filter(|n| n.has_tag_name("Unknown")).count())
                .unwrap_or(0),
            log_categories,
            vars,
            default_step,
        })
    }

    /// The variable with value reference `vr` and access type `ty`, if any.
    pub fn var(&self, vr: u32, ty: Ty) -> Option<&Var> {
        self.vars.iter().find(|v| v.vr == vr && v.ty.access() == ty)
    }

    /// The variable called `name`.
    pub fn by_name(&self, name: &str) -> Option<&Var> {
        self.vars.iter().find(|v| v.name == name)
    }

    /// Variables of one access type and causality.
    pub fn select(&self, ty: Ty, causality: Causality) -> Vec<&Var> {
        self.vars
            .iter()
            .filter(|v| v.ty.access() == ty && v.causality == causality)
            .collect()
    }
}

/// The FMI 2.0 default of `initial` (section 2.2.7, table of combinations).
fn default_initial(c: Causality, v: Variability) -> Option<Initial> {
    match (c, v) {
        (Causality::Parameter, _) => Some(Initial::Exact),
        (Causality::CalculatedParameter, _) => Some(Initial::Calculated),
        (Causality::Input, _) | (Causality::Independent, _) => None,
        (_, Variability::Constant) => Some(Initial::Exact),
        (Causality::Output, _) | (Causality::Local, _) => Some(Initial::Calculated),
    }
}
