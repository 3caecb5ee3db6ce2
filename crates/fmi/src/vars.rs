//! The variable table: one declaration per FMU variable.
//!
//! Every FMU declares its variables once, through a [`TableBuilder`]. The value reference of a
//! variable is its position in the table, so the binary (which indexes its value array by value
//! reference) and the modelDescription.xml (rendered from the same table) cannot disagree. The
//! GUID is a hash of the table, so a changed interface gets a new GUID.

use std::borrow::Cow;

/// FMI 2.0 causality of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Causality {
    /// Set by the user before (fixed) or during (tunable) the simulation.
    Parameter,
    /// Computed by the FMU from parameters; readable after initialisation.
    CalculatedParameter,
    /// Set by the master every step.
    Input,
    /// Read by the master every step.
    Output,
    /// Internal, exposed for inspection only.
    Local,
}

/// FMI 2.0 variability of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Changes only before the end of initialisation.
    Fixed,
    /// May change between communication steps.
    Tunable,
    /// Changes only at discrete instants.
    Discrete,
    /// May change at any time.
    Continuous,
}

/// FMI 2.0 `initial` attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Initial {
    /// The start value is the value.
    Exact,
    /// The start value is a guess.
    Approx,
    /// Computed from other variables; no start value.
    Calculated,
}

/// The type of a variable. All values are stored as `f64` (an `i32` is exact in an `f64`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VarType {
    /// `fmi2Real`.
    Real,
    /// `fmi2Integer`.
    Integer,
    /// `fmi2Boolean` (stored as 0.0 / 1.0).
    Boolean,
    /// An `Enumeration` of a [`EnumType`] declared in the model's type definitions; read and
    /// written with `fmi2GetInteger` / `fmi2SetInteger`. Items are numbered from 1.
    Enumeration(&'static EnumType),
}

/// An enumeration type (rendered to `<TypeDefinitions>`).
#[derive(Debug, PartialEq, Eq, Hash)]
pub struct EnumType {
    /// Type name, e.g. `"PoleMode"`.
    pub name: &'static str,
    /// Items as (name, description); item `i` (0-based) has value `i + 1`.
    pub items: &'static [(&'static str, &'static str)],
}

/// One FMU variable.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    /// Name as the master sees it, e.g. `"seat_x"` or `"K[1,2]"`.
    pub name: Cow<'static, str>,
    /// Value type.
    pub var_type: VarType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial` attribute, or `None` where the standard forbids it (inputs).
    pub initial: Option<Initial>,
    /// Start value (ignored when `initial` is `Calculated`).
    pub start: f64,
    /// Unit name (a key of [`crate::units::UNITS`]), or `None` for dimensionless.
    pub unit: Option<&'static str>,
    /// Preferred display unit (declared under the unit), e.g. `"mm"`.
    pub display_unit: Option<&'static str>,
    /// Smallest legal value; `set` refuses smaller values.
    pub min: Option<f64>,
    /// Largest legal value; `set` refuses larger values.
    pub max: Option<f64>,
    /// One-line description.
    pub description: Cow<'static, str>,
    /// For outputs and calculated parameters: the value references (table indices) of the
    /// inputs this variable depends on directly (direct feedthrough). Empty: none.
    pub depends_on: Vec<usize>,
}

impl Variable {
    fn new(
        name: impl Into<Cow<'static, str>>,
        var_type: VarType,
        causality: Causality,
        variability: Variability,
        initial: Option<Initial>,
        start: f64,
        description: impl Into<Cow<'static, str>>,
    ) -> Self {
        Variable {
            name: name.into(),
            var_type,
            causality,
            variability,
            initial,
            start,
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            description: description.into(),
            depends_on: Vec::new(),
        }
    }

    /// A fixed Real parameter (initial exact).
    pub fn parameter(
        name: impl Into<Cow<'static, str>>,
        start: f64,
        unit: Option<&'static str>,
        description: impl Into<Cow<'static, str>>,
    ) -> Self {
        let mut v = Self::new(
            name,
            VarType::Real,
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
            start,
            description,
        );
        v.unit = unit;
        v
    }

    /// A continuous Real input with a start value, with the plausibility range of its unit
    /// ([`crate::units::input_limit`]) as min/max.
    pub fn input(
        name: impl Into<Cow<'static, str>>,
        start: f64,
        unit: Option<&'static str>,
        description: impl Into<Cow<'static, str>>,
    ) -> Self {
        let mut v = Self::new(
            name,
            VarType::Real,
            Causality::Input,
            Variability::Continuous,
            None,
            start,
            description,
        );
        v.unit = unit;
        if let Some(limit) = unit.and_then(crate::units::input_limit) {
            v.min = Some(-limit);
            v.max = Some(limit);
        }
        v
    }

    /// A continuous Real output, calculated by the model.
    pub fn output(
        name: impl Into<Cow<'static, str>>,
        unit: Option<&'static str>,
        description: impl Into<Cow<'static, str>>,
    ) -> Self {
        let mut v = Self::new(
            name,
            VarType::Real,
            Causality::Output,
            Variability::Continuous,
            Some(Initial::Calculated),
            0.0,
            description,
        );
        v.unit = unit;
        v
    }

    /// A continuous Real local variable, calculated by the model (e.g. a Model Exchange state
    /// or state derivative that is not an output).
    pub fn local(
        name: impl Into<Cow<'static, str>>,
        unit: Option<&'static str>,
        description: impl Into<Cow<'static, str>>,
    ) -> Self {
        let mut v = Self::new(
            name,
            VarType::Real,
            Causality::Local,
            Variability::Continuous,
            Some(Initial::Calculated),
            0.0,
            description,
        );
        v.unit = unit;
        v
    }

    /// A fixed Real calculated parameter (read after initialisation).
    pub fn calculated_parameter(
        name: impl Into<Cow<'static, str>>,
        unit: Option<&'static str>,
        description: impl Into<Cow<'static, str>>,
    ) -> Self {
        let mut v = Self::new(
            name,
            VarType::Real,
            Causality::CalculatedParameter,
            Variability::Fixed,
            Some(Initial::Calculated),
            0.0,
            description,
        );
        v.unit = unit;
        v
    }

    /// Changes the value type (Boolean, Integer, Enumeration).
    pub fn with_type(mut self, var_type: VarType) -> Self {
        self.var_type = var_type;
        if self.variability == Variability::Continuous && var_type != VarType::Real {
            // FMI 2.0: only Reals may be continuous.
            self.variability = Variability::Discrete;
        }
        self
    }

    /// Changes the variability (e.g. `Tunable` for a parameter).
    pub fn with_variability(mut self, variability: Variability) -> Self {
        self.variability = variability;
        self
    }

    /// Sets the display unit.
    pub fn with_display_unit(mut self, display_unit: &'static str) -> Self {
        self.display_unit = Some(display_unit);
        self
    }

    /// Sets the legal range (either bound may be `None`).
    pub fn with_range(mut self, min: Option<f64>, max: Option<f64>) -> Self {
        self.min = min;
        self.max = max;
        self
    }

    /// Declares direct feedthrough from the given inputs (value references).
    pub fn with_dependencies(mut self, inputs: &[usize]) -> Self {
        self.depends_on = inputs.to_vec();
        self
    }

    /// Whether the master may write this variable at all (in some state).
    pub fn is_settable(&self) -> bool {
        matches!(self.causality, Causality::Parameter | Causality::Input)
            && self.variability != Variability::Constant
    }
}

/// Builds a variable table; each `add` returns the new variable's value reference.
#[derive(Debug, Default)]
pub struct TableBuilder {
    vars: Vec<Variable>,
}

impl TableBuilder {
    /// An empty table.
    pub fn new() -> Self {
        Self::default()
    }

    /// Appends a variable and returns its value reference.
    pub fn add(&mut self, var: Variable) -> usize {
        self.vars.push(var);
        self.vars.len() - 1
    }

    /// Appends variables and returns the value reference of the first one.
    pub fn add_all(&mut self, vars: impl IntoIterator<Item = Variable>) -> usize {
        let first = self.vars.len();
        self.vars.extend(vars);
        first
    }

    /// Number of variables so far (the value reference the next `add` returns).
    pub fn len(&self) -> usize {
        self.vars.len()
    }

    /// Whether the table is empty.
    pub fn is_empty(&self) -> bool {
        self.vars.is_empty()
    }

    /// Sets the direct-feedthrough inputs of an already added variable.
    pub fn set_dependencies(&mut self, vr: usize, inputs: &[usize]) {
        self.vars[vr].depends_on = inputs.to_vec();
    }

    /// Finishes the table.
    pub fn finish(self) -> Vec<Variable> {
        self.vars
    }
}

/// FNV-1a, 64 bit: a small, stable, dependency-free hash for the GUID and state checksums.
pub fn fnv1a64(seed: u64, bytes: &[u8]) -> u64 {
    let mut h = seed;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// The FNV-1a 64-bit offset basis.
pub const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

/// The GUID of an FMU: a hash of its identifier, version and whole variable table, formatted
/// as a UUID (`xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx`). Any interface change changes it.
pub fn guid(model_identifier: &str, version: &str, vars: &[Variable]) -> String {
    let mut text = format!("{model_identifier}\n{version}\n");
    for (vr, v) in vars.iter().enumerate() {
        text.push_str(&format!(
            "{vr}|{}|{:?}|{:?}|{:?}|{:?}|{:e}|{:?}|{:?}|{:?}|{:?}|{:?}\n",
            v.name,
            v.var_type,
            v.causality,
            v.variability,
            v.initial,
            v.start,
            v.unit,
            v.display_unit,
            v.min,
            v.max,
            v.depends_on
        ));
    }
    let a = fnv1a64(FNV_OFFSET, text.as_bytes());
    let b = fnv1a64(a ^ 0x9e37_79b9_7f4a_7c15, text.as_bytes());
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        (a >> 32) as u32,
        (a >> 16) as u16,
        a as u16,
        (b >> 48) as u16,
        b & 0x0000_ffff_ffff_ffff
    )
}
