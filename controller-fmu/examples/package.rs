//! The package entry of `controller-fmu` (see `seatvib_model_description::entry`):
//! `cargo run -p controller-fmu --example package -- help`; scripts/build_fmus.sh packages the FMU
//! with it.

seatvib_model_description::fmu_entry!(controller_fmu);
