//! The package entry of `power-bond-vehicle` (see `seatvib_model_description::entry`):
//! `cargo run -p power-bond-vehicle --example package -- help`; scripts/build_fmus.sh packages the FMU
//! with it.

seatvib_model_description::fmu_entry!(power_bond_vehicle);
