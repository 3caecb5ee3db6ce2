//! The package entry of `quarter-car-fmu` (see `seatvib_model_description::entry`):
//! `cargo run -p quarter-car-fmu --example package -- help`; scripts/build_fmus.sh packages the FMU
//! with it.

seatvib_model_description::fmu_entry!(quarter_car_fmu);
