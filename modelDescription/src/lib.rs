//! Turns an FMU's variable table into the files of an FMI 2.0 Co-Simulation `.fmu`.
//!
//! What this crate is for:
//! - [`check`]: validates a [`Description`] against the FMI 2.0.5 rules a schema cannot express
//!   (unique, well-formed names; legal causality/variability/initial combinations; start values,
//!   ranges, units, display units, enumeration types, dependencies; the GUID matches the table).
//! - [`render`]: writes a complete, schema-valid `modelDescription.xml` for a Co-Simulation-only
//!   FMU from a checked description. It refuses an invalid one.
//! - [`render3`]: the same for FMI 3.0 (Co-Simulation and Model Exchange);
//!   [`render_terminals`]: its `terminalsAndIcons.xml` (seat port, actuator port).
//! - [`documentation`]: writes the self-contained `documentation/index.html`.
//! - [`package`]: assembles the `.fmu` zip archive (model description, shared library,
//!   documentation).
//! - [`fmus`]: the list of this workspace's FMUs, shipped and test-only (`fmus.txt`, the one
//!   place to register a new FMU).
//! - [`entry`]: the package entry of one FMU crate (its `examples/package.rs` and
//!   `tests/package.rs`): rendering, packaging and the committed-copy checks. The FMU crates
//!   depend on this crate, never the reverse.
//! - [`osp`]: writes the OSP-IS `<ID>_OspModelDescription.xml` (variable groups: ports,
//!   forces, velocities, displacements) from an FMU crate's `osp::VARIABLE_GROUPS`, checked
//!   against its variable table.
//!
//! The `seatvib-fmu` binary prints the list (`list`, `fmus-json`).
//!
//! What it is not for: it never reads XML (masters and checkers do that), knows nothing of the
//! C API or the model math (see `seatvib-fmi` and the FMU crates).

use seatvib_fmi::Description;

pub mod check;
mod doc;
pub mod entry;
pub mod fmus;
pub mod osp;
pub mod package;
pub mod terminals;
mod xml;
mod xml3;

pub use check::check;
pub use doc::documentation;
pub use osp::{render_osp, GroupDecl};
pub use terminals::render_terminals;
pub use xml::{format_f64, render};
pub use xml3::render3;

/// The `generationDateAndTime` of the committed copies `modelDescription/<ID>.xml`: fixed, so
/// regenerating them is reproducible and a test can compare byte for byte.
pub const COMMITTED_DATE: &str = "2026-01-01T00:00:00Z";

/// The log categories, as (name, description): the FMI layer's own list, so the XML declares
/// exactly the categories the binary logs under.
pub use seatvib_fmi::LOG_CATEGORIES;

/// `generationTool` attribute: `"seatvib <version>"`.
pub fn generation_tool() -> String {
    format!("seatvib {}", env!("CARGO_PKG_VERSION"))
}

/// Renders the committed copy of a description's FMI 3.0 modelDescription.xml (with
/// [`COMMITTED_DATE`]): `modelDescription/fmi3/<ID>.xml`.
pub fn render_committed3(desc: &Description) -> Result<String, String> {
    render3(desc, COMMITTED_DATE)
}

/// Renders the committed copy of a description (with [`COMMITTED_DATE`]).
pub fn render_committed(desc: &Description) -> Result<String, String> {
    render(desc, COMMITTED_DATE)
}

/// Renders the committed copy of an FMU's `OspModelDescription.xml` (the same text `package`
/// writes next to the `.fmu`: it carries no date).
pub fn render_osp_committed(desc: &Description, groups: &[GroupDecl]) -> Result<String, String> {
    render_osp(desc, groups, &generation_tool())
}
