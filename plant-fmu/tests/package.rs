//! The FMU's entry in the list, its checks and its committed copies (see
//! `seatvib_model_description::entry`).

seatvib_model_description::fmu_tests!(plant_fmu);
