//! The package entry of `plant-fmu` (see `seatvib_model_description::entry`):
//! `cargo run -p plant-fmu --example package -- help`; scripts/build_fmus.sh packages the FMU
//! with it.

seatvib_model_description::fmu_entry!(plant_fmu);
