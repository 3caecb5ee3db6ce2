//! The FMI 3.0 C API (fmi3Functions.h of FMI 3.0.x) beside the FMI 2.0 one, on the same
//! layer: the same [`crate::instance::Instance`] (value array, checks, state machine of
//! [`crate::machine`], FMU state and its serialization), only the C signatures differ.
//!
//! What an FMI 3.0 instance supports: Co-Simulation without event mode and without early
//! return (`hasEventMode="false"`, `canReturnEarlyAfterIntermediateUpdate="false"`; an
//! `fmi3InstantiateCoSimulation` with `eventModeUsed` is refused), Model Exchange with the
//! model's event indicators, `fmi3GetDirectionalDerivative` and `fmi3GetAdjointDerivative`
//! from the model's exact partials, FMU state get/set/serialize. Not supported, refused with
//! the reason: scheduled execution, clocks, configuration mode, intermediate update,
//! `fmi3GetOutputDerivatives`, per-element dependencies, and the variable types the models do
//! not use (Float32, the 8/16-bit and unsigned integers, String, Binary).
//!
//! Value references: an FMI 3.0 value reference of a table variable is its FMI 2.0 one (the
//! index into the value array; the FMI 2.0 value references and GUID do not change). FMI 3.0
//! adds variables beyond the table, with value references after it ([`Fmi3Extras`]): the
//! independent variable `time` (FMI 3.0 requires exactly one) and, for a model with event
//! indicators, the array `event_indicators` (FMI 3.0 declares event indicators as variables).
//! FMI 3.0 also declares runs of scalar elements `K[i,j]` as one array variable `K` with
//! `<Dimension>`s ([`Fmi3Array`]; the elements keep their FMI 2.0 value references, and FMI
//! 3.0 reads them through the array's). The getters and setters map a value reference to its
//! values: one for a table variable, the length for an array.

pub mod export;
pub mod ffi;

use crate::vars::Variable;

/// A run of table variables that FMI 3.0 declares as one array variable: `name[i]` or
/// `name[i,j]` elements, consecutive in the table in row-major order over full 1-based index
/// ranges, with the same type, causality, variability, initial, unit and range (in this
/// workspace the controller's designed and achieved poles; its gain `K[i,j]` has a unit per
/// column and stays scalars). Float64 only. FMI 2.0 keeps the scalars.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Fmi3Array {
    /// The array's name (the elements' name before `[`).
    pub name: String,
    /// The FMI 3.0 value reference of the array.
    pub vr: u32,
    /// The value reference (table index) of the first element.
    pub first: usize,
    /// The dimensions (`[n]` or `[rows, columns]`).
    pub dims: Vec<usize>,
}

impl Fmi3Array {
    /// Number of elements.
    pub fn len(&self) -> usize {
        self.dims.iter().product()
    }

    /// Never empty (at least two elements); for clippy's `len_without_is_empty`.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// True if table variable `vr` is an element of this array.
    pub fn contains(&self, vr: usize) -> bool {
        (self.first..self.first + self.len()).contains(&vr)
    }
}

/// Splits `name[1,2]` into (`name`, [1, 2]).
fn split_index(name: &str) -> Option<(&str, Vec<usize>)> {
    let open = name.find('[')?;
    let inner = name.strip_suffix(']')?.get(open + 1..)?;
    let idx: Option<Vec<usize>> = inner.split(',').map(|p| p.trim().parse().ok()).collect();
    Some((&name[..open], idx?))
}

/// The arrays of a variable table ([`Fmi3Array`]), value references not yet assigned.
fn find_arrays(vars: &[Variable]) -> Vec<Fmi3Array> {
    let same = |a: &Variable, b: &Variable| {
        a.var_type == crate::VarType::Real
            && a.var_type == b.var_type
            && a.causality == b.causality
            && a.variability == b.variability
            && a.initial == b.initial
            && a.unit == b.unit
            && a.display_unit == b.display_unit
            && a.min == b.min
            && a.max == b.max
    };
    let mut out = Vec::new();
    let mut i = 0;
    while i < vars.len() {
        let Some((base, idx)) = split_index(&vars[i].name) else {
            i += 1;
            continue;
        };
        // The run of elements with this base name.
        let mut j = i;
        let mut indices = Vec::new();
        while j < vars.len() {
            match split_index(&vars[j].name) {
                Some((b, ix)) if b == base && ix.len() == idx.len() => {
                    indices.push(ix);
                    j += 1;
                }
                _ => break,
            }
        }
        // Every element alike (a gain with a unit per column stays scalars), and no element of
        // this name elsewhere in the table.
        let uniform = vars[i..j].iter().all(|e| same(&vars[i], e));
        let elsewhere = vars[..i]
            .iter()
            .chain(&vars[j..])
            .any(|e| split_index(&e.name).is_some_and(|(b, _)| b == base));
        let dims: Vec<usize> = (0..idx.len())
            .map(|d| indices.iter().map(|ix| ix[d]).max().unwrap_or(0))
            .collect();
        let n: usize = dims.iter().product();
        // Full row-major order from [1, 1, ...]: element k has the k-th index tuple.
        let row_major = indices.len() == n
            && indices.iter().enumerate().all(|(k, ix)| {
                let mut rest = k;
                let mut expected = vec![0; dims.len()];
                for d in (0..dims.len()).rev() {
                    expected[d] = rest % dims[d] + 1;
                    rest /= dims[d];
                }
                *ix == expected
            });
        if row_major && uniform && !elsewhere && n >= 2 {
            out.push(Fmi3Array {
                name: base.to_string(),
                vr: 0,
                first: i,
                dims,
            });
        }
        i = j.max(i + 1);
    }
    out
}

/// The FMI 3.0 variables that are not in the model's table, by value reference.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Fmi3Extras {
    /// Value reference of `time` (causality independent).
    pub time: u32,
    /// Value reference and length of the Float64 array `event_indicators`, if the model has
    /// event indicators.
    pub event_indicators: Option<(u32, usize)>,
    /// The arrays FMI 3.0 declares instead of their scalar elements.
    pub arrays: Vec<Fmi3Array>,
}

/// Name of the independent variable.
pub const TIME_NAME: &str = "time";
/// Name of the event indicator array.
pub const EVENT_INDICATORS_NAME: &str = "event_indicators";

impl Fmi3Extras {
    /// The extras of a model with the table `vars` and `n_event_indicators` event indicators:
    /// `time` right after the table, then `event_indicators`, then the arrays.
    pub fn new(vars: &[Variable], n_event_indicators: usize) -> Self {
        let time = vars.len() as u32;
        let mut next = time + 1;
        let event_indicators = (n_event_indicators > 0).then(|| {
            next += 1;
            (time + 1, n_event_indicators)
        });
        let mut arrays = find_arrays(vars);
        for a in &mut arrays {
            a.vr = next;
            next += 1;
        }
        Fmi3Extras {
            time,
            event_indicators,
            arrays,
        }
    }

    /// The extras of a description (what its FMI 3.0 modelDescription.xml declares).
    pub fn of(desc: &crate::Description) -> Self {
        Self::new(&desc.variables, desc.capabilities.event_indicators)
    }

    /// The array with FMI 3.0 value reference `vr`.
    pub fn array(&self, vr: u32) -> Option<&Fmi3Array> {
        self.arrays.iter().find(|a| a.vr == vr)
    }

    /// The array table variable `vr` is an element of.
    pub fn array_of(&self, vr: usize) -> Option<&Fmi3Array> {
        self.arrays.iter().find(|a| a.contains(vr))
    }

    /// The number of values FMI 3.0 value reference `vr` holds (1 for a table scalar).
    pub fn size(&self, vr: u32) -> usize {
        match (self.event_indicators, self.array(vr)) {
            (Some((ei, n)), _) if ei == vr => n,
            (_, Some(a)) => a.len(),
            _ => 1,
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn arrays_are_full_row_major_runs() {
        use super::{Fmi3Extras, Variable};
        let v = |n: &str| Variable::parameter(n.to_string(), 0.0, None, "");
        let vars: Vec<Variable> = [
            "a", "K[1,1]", "K[1,2]", "K[2,1]", "K[2,2]", "p[1]", "p[2]", "q[2]", "q[1]", "r[1]",
        ]
        .into_iter()
        .map(v)
        .collect();
        let extras = Fmi3Extras::new(&vars, 2);
        assert_eq!(extras.time, 10);
        assert_eq!(extras.event_indicators, Some((11, 2)));
        let names: Vec<(&str, u32, usize, &[usize])> = extras
            .arrays
            .iter()
            .map(|a| (a.name.as_str(), a.vr, a.first, a.dims.as_slice()))
            .collect();
        // q is out of order and r has one element: both stay scalars; so does a run whose
        // elements differ (units per column).
        let mut mixed = vars.clone();
        mixed[2].unit = Some("m");
        assert!(Fmi3Extras::new(&mixed, 0)
            .arrays
            .iter()
            .all(|a| a.name != "K"));
        assert_eq!(names, [("K", 12, 1, &[2, 2][..]), ("p", 13, 5, &[2][..])]);
        assert_eq!(extras.size(12), 4);
        assert_eq!(extras.size(11), 2);
        assert_eq!(extras.size(0), 1);
        assert_eq!(extras.array_of(4).map(|a| a.vr), Some(12));
    }
}
