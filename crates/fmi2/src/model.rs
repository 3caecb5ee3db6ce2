//! The model side of the FMI layer: what an FMU crate implements.
//!
//! A model never sees an FMI type, a pointer or a C string. It declares its variables once
//! ([`Model::declare`]), builds itself from the values the master set ([`Model::initialize`]),
//! and advances over communication steps ([`Model::do_step`]). The layer owns the value array
//! (indexed by value reference), the state machine, argument checks and the logger.

use crate::vars::{EnumType, TableBuilder, Variable};

/// The `DefaultExperiment` of a model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DefaultExperiment {
    /// Start time, s.
    pub start_time: f64,
    /// Stop time, s.
    pub stop_time: f64,
    /// Communication step size, s.
    pub step_size: f64,
}

/// Static facts about a model (rendered into modelDescription.xml).
#[derive(Clone, Copy, Debug)]
pub struct ModelInfo {
    /// `modelIdentifier` (also the shared library's file name) and `modelName`.
    pub model_identifier: &'static str,
    /// `description` attribute of the model.
    pub description: &'static str,
    /// Model `version`.
    pub version: &'static str,
    /// `author`.
    pub author: &'static str,
    /// `license`.
    pub license: &'static str,
    /// `copyright`.
    pub copyright: &'static str,
    /// The default experiment.
    pub default_experiment: DefaultExperiment,
    /// Enumeration types the variables use (rendered to `<TypeDefinitions>`).
    pub enum_types: &'static [&'static EnumType],
}

/// A co-simulation model exported by [`crate::export_fmu!`].
///
/// `values` is the FMU's value array: `values[vr]` is the current value of the variable with
/// value reference `vr` (Booleans as 0.0/1.0, Integers and Enumerations as exact integers).
pub trait Model: Sized + Clone + Send + 'static {
    /// The value references of the variables the model reads and writes (returned by
    /// [`Model::declare`]; usually a struct of `usize` fields).
    type Vars: Clone + Send + Sync + 'static;

    /// Static facts about the model.
    const INFO: ModelInfo;

    /// Declares every variable once; returns their value references.
    fn declare(table: &mut TableBuilder) -> Self::Vars;

    /// Builds the model from the parameters and inputs in `values` (validating them) and writes
    /// the calculated parameters and the initial outputs into `values`. An `Err` is a message for
    /// the user that names the offending variable and the rule it breaks.
    fn initialize(vars: &Self::Vars, values: &mut [f64]) -> Result<Self, String>;

    /// Recomputes the outputs from the current state and the inputs in `values` (called after
    /// the master changed inputs or tunable parameters between steps). Must not allocate.
    fn calculate_outputs(&mut self, vars: &Self::Vars, values: &mut [f64]);

    /// Advances the state by `h` seconds with the inputs in `values` held over the step, then
    /// writes the outputs at the end of the step. `h` is finite and positive. Must not allocate
    /// once a step size has been seen.
    fn do_step(&mut self, vars: &Self::Vars, values: &mut [f64], h: f64) -> Result<(), String>;

    /// Appends the model's dynamic state (not the value array, which the layer saves) as bytes.
    fn save_state(&self, out: &mut Vec<u8>);

    /// Restores what [`Model::save_state`] wrote. The model was just rebuilt by
    /// [`Model::initialize`] from the saved values. Refuses bytes of the wrong length.
    fn load_state(&mut self, bytes: &[u8]) -> Result<(), String>;
}

/// The complete static description of a model: facts, variables and GUID.
#[derive(Clone, Debug)]
pub struct Description {
    /// Static facts.
    pub info: ModelInfo,
    /// The variable table; a variable's value reference is its index.
    pub variables: Vec<Variable>,
    /// The GUID (`{...}`), derived from the table.
    pub guid: String,
}

impl Description {
    /// The value reference of the variable called `name`.
    pub fn value_reference(&self, name: &str) -> Option<usize> {
        self.variables.iter().position(|v| v.name == name)
    }

    /// The start value of every variable, indexed by value reference: the value array of a
    /// new instance.
    pub fn start_values(&self) -> Vec<f64> {
        self.variables.iter().map(|v| v.start).collect()
    }
}

/// Builds the description of model `M` and its value references from one `declare`.
pub fn describe_with_vars<M: Model>() -> (Description, M::Vars) {
    let mut table = TableBuilder::new();
    let vars = M::declare(&mut table);
    let variables = table.finish();
    let guid = crate::vars::guid(M::INFO.model_identifier, M::INFO.version, &variables);
    let description = Description {
        info: M::INFO,
        variables,
        guid,
    };
    (description, vars)
}

/// Builds the description of model `M` (what the modelDescription writer renders).
pub fn describe<M: Model>() -> Description {
    describe_with_vars::<M>().0
}
