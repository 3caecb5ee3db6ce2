//! The package entry of `half-car-fmu` (see `seatvib_model_description::entry`):
//! `cargo run -p half-car-fmu --example package -- help`; scripts/build_fmus.sh packages the FMU
//! with it.

seatvib_model_description::fmu_entry!(half_car_fmu);
