//! What every seatvib FMU crate shares, defined once:
//! - [`ports`]: the seat port (vehicle to occupant: seat motion; occupant to vehicle: seat
//!   loads) and the actuator port (controller to occupant): member names and units, the OSP-IS
//!   variable groups over them, and the FMI 3.0 terminals. The FMU crates' variable tables and
//!   `osp.rs`, the description writer's OSP and terminals rendering and (through the generated
//!   `python/src/seatvib/data/ports.json`, [`ports::ports_json`]) the Python front all take
//!   them from here, so a port member is renamed in one line.
//! - [`state`]: the FMU state as little-endian f64s (`fmi2GetFMUstate` / serialization).
//! - [`model_info`]: the `ModelInfo` fields every FMU has alike (version, author, licence).
//!
//! Plain data and small functions; no FFI, no model math.

pub mod ports;
pub mod state;

use seatvib_fmi::{DefaultExperiment, EnumType, ModelInfo};

/// Author and copyright holder of every seatvib FMU.
pub const AUTHOR: &str = "seatvib developers";

/// Licence of every seatvib FMU (the workspace's).
pub const LICENSE: &str = "MIT OR Apache-2.0";

/// A `ModelInfo` with the fields every seatvib FMU has alike: the workspace version,
/// [`AUTHOR`] as author and copyright, [`LICENSE`].
pub const fn model_info(
    model_identifier: &'static str,
    description: &'static str,
    default_experiment: DefaultExperiment,
    enum_types: &'static [&'static EnumType],
) -> ModelInfo {
    ModelInfo {
        model_identifier,
        description,
        version: env!("CARGO_PKG_VERSION"),
        author: AUTHOR,
        license: LICENSE,
        copyright: AUTHOR,
        default_experiment,
        enum_types,
    }
}
