//! The seated-body 5-DOF model of seatvib: parameters, matrices, exact discretisation.
//!
//! For: the parameter table with defaults, units and provenance ([`PARAMETERS`], [`Params`],
//! validation with readable messages), the linearised plant of docs/model.md section 3
//! ([`LinearModel`]: M, C, K, Kb, Cb, S and the state space A, B), its undamped natural
//! frequencies and open-loop poles, head accelerations (at G2 or at a head measurement point,
//! [`HeadPoint`]) and seat interface loads, and the exact
//! zero-order-hold time stepping ([`Zoh`], [`ZohCache`], [`PlantSimulator`]) that the plant
//! FMU wraps, with the seat displacements either given or integrated from held seat
//! velocities ([`SeatInput`]), and the occupant's supported mass and static seat loads
//! ([`Params::seated_mass`], [`Params::static_seat_loads`]).
//!
//! Not for: anything FMI (no FFI, no `unsafe`, see `seatvib-fmi`), controller design (see
//! `seatvib-control`), the nonlinear model, excitation sources or ISO 2631 evaluation.
//! Plain Rust over fixed-size nalgebra matrices: nothing in the step path allocates.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

mod head_point;
mod linear;
mod params;
mod simulator;
mod zoh;

pub use head_point::{HeadPoint, HEAD_POINT_PARAMETERS};
pub use linear::{
    rigid_seat_map, InputVec, LinearModel, Mat10, Mat10x3, Mat10x9, Mat5, Mat5x3, Vec10, Vec5,
    N_ACTUATORS, N_DOF, N_INPUTS, N_SEAT_INPUTS, N_STATES,
};
pub use nalgebra::Complex;
pub use params::{
    parameter_index, Origin, ParamError, ParamInfo, Params, MIN_INERTIA, N_PARAMS, PARAMETERS,
};
pub use simulator::{PlantSimulator, SeatInput, N_SEAT_DISPLACEMENTS};
pub use zoh::{SharedZohs, Zoh, ZohCache};
