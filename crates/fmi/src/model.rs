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

/// What a model provides beyond FMI 2.0 Co-Simulation's mandatory functions: declared once,
/// read by the modelDescription writer (the `<CoSimulation>`/`<ModelExchange>` attributes)
/// and by the layer (which refuses the functions a model does not provide, with the reason).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Capabilities {
    /// The FMU also declares `<ModelExchange>` (the model implements the continuous-state
    /// functions of [`Model`]).
    pub model_exchange: bool,
    /// `providesDirectionalDerivative` (the model implements [`Model::partial`]).
    pub directional_derivatives: bool,
    /// CS `canInterpolateInputs` (`fmi2SetRealInputDerivatives`).
    pub can_interpolate_inputs: bool,
    /// CS `maxOutputDerivativeOrder` (`fmi2GetRealOutputDerivatives`).
    pub max_output_derivative_order: u32,
    /// CS `canRunAsynchronuously` / `fmi2CancelStep` (steps complete synchronously here).
    pub can_cancel_step: bool,
    /// ME `numberOfEventIndicators`: the length of [`Model::event_indicators`]; a model with
    /// indicators keeps discrete state that changes only in [`Model::update_discrete_states`].
    pub event_indicators: usize,
}

impl Capabilities {
    /// Co-Simulation only, with nothing optional.
    pub const CO_SIMULATION: Capabilities = Capabilities {
        model_exchange: false,
        directional_derivatives: false,
        can_interpolate_inputs: false,
        max_output_derivative_order: 0,
        can_cancel_step: false,
        event_indicators: 0,
    };
}

/// A known of a directional derivative (FMI 2.0: an input, or in ME a continuous state).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Known {
    /// The variable with this value reference (an input).
    Input(usize),
    /// Continuous state `i` (the order of [`Model::continuous_states`]).
    State(usize),
}

/// An unknown of a directional derivative.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unknown {
    /// The variable with this value reference (an output).
    Output(usize),
    /// The derivative of continuous state `i`.
    Derivative(usize),
}

/// A model exported by [`crate::export_fmu!`] as Co-Simulation and, if its
/// [`Capabilities::model_exchange`], Model Exchange.
///
/// `values` is the FMU's value array: `values[vr]` is the current value of the variable with
/// value reference `vr` (Booleans as 0.0/1.0, Integers and Enumerations as exact integers).
pub trait Model: Sized + Clone + Send + 'static {
    /// The value references of the variables the model reads and writes (returned by
    /// [`Model::declare`]; usually a struct of `usize` fields).
    type Vars: Clone + Send + Sync + 'static;

    /// Static facts about the model.
    const INFO: ModelInfo;

    /// What the model provides beyond CS's mandatory functions.
    const CAPABILITIES: Capabilities = Capabilities::CO_SIMULATION;

    /// ME: the value references of the continuous states, in state-vector order (each must
    /// have a derivative variable, see [`Model::derivative_vars`]). Empty: no states.
    fn state_vars(_vars: &Self::Vars) -> Vec<usize> {
        Vec::new()
    }

    /// ME: the value references of the derivatives of the states of [`Model::state_vars`].
    fn derivative_vars(_vars: &Self::Vars) -> Vec<usize> {
        Vec::new()
    }

    /// Declares every variable once; returns their value references.
    fn declare(table: &mut TableBuilder) -> Self::Vars;

    /// Builds the model from the parameters and inputs in `values` (validating them) and writes
    /// the calculated parameters and the initial outputs into `values`. An `Err` is a message for
    /// the user that names the offending variable and the rule it breaks.
    fn initialize(vars: &Self::Vars, values: &mut [f64]) -> Result<Self, String>;

    /// Recomputes the outputs at time `t` (the FMU's one clock: the communication point in
    /// CS, `fmi2SetTime` in ME) from the current state and the inputs in `values` (called after
    /// initialization and after the master changed the time, states, inputs or tunable
    /// parameters). Must not allocate.
    fn calculate_outputs(&mut self, vars: &Self::Vars, values: &mut [f64], t: f64);

    /// Advances the state from time `t` (the FMU's clock, the start of the step) by `h`
    /// seconds with the inputs in `values` held over the step, then writes the outputs at
    /// `t + h`. `h` is finite and positive. Must not allocate once a step size has been seen.
    fn do_step(
        &mut self,
        vars: &Self::Vars,
        values: &mut [f64],
        t: f64,
        h: f64,
    ) -> Result<(), String>;

    /// Whether the model, as built from `values` by [`Model::initialize`], can run under
    /// `interface` (a parameter may select a mode one interface cannot serve, e.g. a
    /// discrete-time estimator that only a Co-Simulation step advances). An `Err` is a message
    /// naming the parameter; the layer refuses initialization with it. Default: both.
    fn check_interface(
        &self,
        _vars: &Self::Vars,
        _values: &[f64],
        _interface: crate::machine::Interface,
    ) -> Result<(), String> {
        Ok(())
    }

    /// ME: writes the continuous states (the order of [`Model::state_vars`]) into `x`.
    fn continuous_states(&self, _x: &mut [f64]) {}

    /// ME: replaces the continuous states by `x` (finite, checked by the layer; the layer
    /// then recomputes the outputs with [`Model::calculate_outputs`]). Must not allocate.
    fn set_continuous_states(&mut self, _x: &[f64]) {}

    /// ME: the time derivatives of the continuous states at time `t` with the inputs in
    /// `values`, into `dx`. Must not allocate.
    fn derivatives(&self, _vars: &Self::Vars, _values: &[f64], _t: f64, _dx: &mut [f64]) {}

    /// ME: the event indicators at time `t` with the current state and the inputs in `values`,
    /// into `z` (length [`Capabilities::event_indicators`]). An event is due where one
    /// changes sign; the master then calls `fmi2NewDiscreteStates`
    /// ([`Model::update_discrete_states`]). Must not allocate.
    fn event_indicators(&self, _vars: &Self::Vars, _values: &[f64], _t: f64, _z: &mut [f64]) {}

    /// ME only (never called for a Co-Simulation instance): event mode, at the end of
    /// `fmi2ExitInitializationMode` and in every `fmi2NewDiscreteStates`. Sets the model's
    /// discrete state from the time `t` and the inputs in `values`; between two calls it stays
    /// frozen, so the outputs and derivatives of continuous-time mode are smooth (FMI 2.0
    /// section 3.1). The layer recomputes the outputs afterwards with
    /// [`Model::calculate_outputs`]. The default (no discrete state) does nothing.
    fn update_discrete_states(&mut self, _vars: &Self::Vars, _values: &[f64], _t: f64) {}

    /// The exact partial derivative d unknown / d known at the current point, or `None` when
    /// the unknown does not depend on the known (as declared in ModelStructure).
    fn partial(&self, _vars: &Self::Vars, _unknown: Unknown, _known: Known) -> Option<f64> {
        None
    }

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
    /// What the model provides beyond CS's mandatory functions.
    pub capabilities: Capabilities,
    /// ME: value references of the continuous states, in state-vector order.
    pub states: Vec<usize>,
    /// ME: value references of their derivatives (same order).
    pub derivatives: Vec<usize>,
    /// ME: for each variable (by value reference), the states (their value references) it
    /// depends on directly, from [`Model::partial`] at the start values; empty for CS-only
    /// models.
    pub state_dependencies: Vec<Vec<usize>>,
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
    let mut capabilities = M::CAPABILITIES;
    if !capabilities.model_exchange {
        // Event indicators are a Model Exchange notion.
        capabilities.event_indicators = 0;
    }
    let (states, derivatives) = if capabilities.model_exchange {
        (M::state_vars(&vars), M::derivative_vars(&vars))
    } else {
        (Vec::new(), Vec::new())
    };
    let state_dependencies = state_dependencies::<M>(&vars, &variables, &states, &derivatives);
    let description = Description {
        info: M::INFO,
        capabilities,
        states,
        derivatives,
        state_dependencies,
        variables,
        guid,
    };
    (description, vars)
}

/// The direct dependencies of the outputs and derivatives on the continuous states: the
/// pairs for which [`Model::partial`] of the model built from the start values answers.
fn state_dependencies<M: Model>(
    vars: &M::Vars,
    variables: &[Variable],
    states: &[usize],
    derivatives: &[usize],
) -> Vec<Vec<usize>> {
    let mut deps = vec![Vec::new(); variables.len()];
    if states.is_empty() {
        return deps;
    }
    let mut values: Vec<f64> = variables.iter().map(|v| v.start).collect();
    let Ok(model) = M::initialize(vars, &mut values) else {
        return deps;
    };
    for (vr, v) in variables.iter().enumerate() {
        let unknown = match derivatives.iter().position(|&d| d == vr) {
            Some(i) => Unknown::Derivative(i),
            None if v.causality == crate::vars::Causality::Output => Unknown::Output(vr),
            None => continue,
        };
        deps[vr] = (0..states.len())
            .filter(|&j| model.partial(vars, unknown, Known::State(j)).is_some())
            .map(|j| states[j])
            .collect();
    }
    deps
}

/// Builds the description of model `M` (what the modelDescription writer renders).
pub fn describe<M: Model>() -> Description {
    describe_with_vars::<M>().0
}
