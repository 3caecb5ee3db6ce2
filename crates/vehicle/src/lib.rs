//! Vehicle models for seatvib's seat port: an ISO 8608 road generator and two linear
//! vehicles (a quarter car with a suspended seat frame, a pitch-plane half car with the seat
//! on the body), each stepped exactly over a communication step.
//!
//! For: the parameter tables with defaults, units and sources ([`QUARTER_CAR_PARAMETERS`],
//! [`HALF_CAR_PARAMETERS`], [`ROAD_PARAMETERS`]) and their validation with messages naming the
//! parameter ([`ParamError`]); the road ([`Road`]: ISO 8608 classes A-H as a deterministic
//! sum of cosines per seed, sine, half-cosine bump, external); the vehicles' state spaces and
//! simulators ([`QuarterCarSimulator`], [`HalfCarSimulator`]) giving the seat motion
//! ([`SeatMotion`]) for the occupant's load ([`SeatLoads`]); the generic exact discretisation
//! with zero- and first-order hold ([`HoldDiscretisation`], [`LinearSystem`]).
//!
//! Not for: anything FMI (see the `quarter-car-fmu` and `half-car-fmu` crates, which wrap the
//! simulators), the seated body (see `seatvib-model`) or ISO 2631 evaluation.
//!
//! Conventions (docs/model.md section 1): X forward, Z up, pitch about +Y positive for a forward
//! lean (nose down); states are perturbations from static equilibrium with the occupant's
//! weight carried; loads are the occupant's dynamic load on the seat. Plain Rust over
//! fixed-size nalgebra matrices: nothing allocates after construction.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

mod cosine;
mod discretise;
pub mod doc;
mod half_car;
mod params;
mod prng;
mod quarter_car;
mod road;
mod seat;
#[cfg(test)]
mod spectrum;

pub use discretise::{
    state_space_from_second_order, HoldDiscretisation, LinearSystem, CACHE_CAPACITY,
};
pub use half_car::{
    HalfCarA, HalfCarB, HalfCarInput, HalfCarParams, HalfCarSimulator, HalfCarState,
    HALF_CAR_INPUTS, HALF_CAR_PARAMETERS, HALF_CAR_STATES, N_HALF_CAR_PARAMS,
};
pub use params::{ParamError, ParamKind, ParamSpec};
pub use prng::SplitMix64;
pub use quarter_car::{
    QuarterCarA, QuarterCarB, QuarterCarParams, QuarterCarSimulator, QuarterCarState,
    N_QUARTER_CAR_PARAMS, QUARTER_CAR_INPUTS, QUARTER_CAR_PARAMETERS, QUARTER_CAR_STATES,
};
pub use road::{
    fade_in, half_cosine_bump, iso8608_band_variance, iso8608_psd, Iso8608Profile, ProfileLine,
    Road, RoadClass, RoadMode, RoadParams, ISO8608_GD_CLASS_A, ISO8608_N0, ISO8608_N_MAX,
    ISO8608_N_MIN, MAX_PROFILE_LINES, N_ROAD_PARAMS, ROAD_CLASS_ITEMS, ROAD_CLASS_TYPE,
    ROAD_MODE_ITEMS, ROAD_MODE_TYPE, ROAD_PARAMETERS,
};
pub use seat::{SeatLoads, SeatMotion};
