//! Benchmarks of the seatvib FMUs (issue 6): what each FMU costs a master, measured the way a
//! master calls it, and compared with what a user would otherwise run on the same work.
//!
//! For:
//! - [`fmu`]: a minimal native FMI 2.0 Co-Simulation master over the packaged `.fmu` files
//!   (unzip to a temporary directory, `dlopen` the binary, the few C function types it calls),
//!   used by the `native-master` binary and by the smoke test;
//! - [`master`]: the master loops (each FMU alone, plant + controller, vehicle + plant +
//!   controller) that the binary times and the smoke test runs;
//! - [`stats`]: median and min-max of repeated timing runs, and the one-line result rows
//!   (`ROW\t...`) that `scripts/bench.sh` gathers into its table;
//! - [`rk4`]: the RK4 peer, the same linear plant integrated with classical fixed-step RK4 at
//!   the same h instead of the exact zero-order hold;
//! - [`mem`]: the resident set size of this process, for the memory per instance.
//!
//! Not for: correctness of the FMUs (their own tests check that) or timed tests: nothing here
//! fails on a slow machine; the benches print numbers and `scripts/bench.sh` compares them with
//! the targets of issue 6. The Criterion benches are in `benches/`, the master loops in
//! `src/bin/native-master.rs`.

#![warn(missing_docs)]

pub mod fmu;
pub mod fmu3;
pub mod master;
pub mod mem;
pub mod rk4;
pub mod stats;

use std::path::PathBuf;

/// The directory holding the packaged FMUs: `$SEATVIB_FMU_DIR`, else `build/fmus` of the
/// workspace (where `scripts/build_fmus.sh` writes them).
pub fn fmu_dir() -> PathBuf {
    match std::env::var_os("SEATVIB_FMU_DIR") {
        Some(dir) => PathBuf::from(dir),
        None => PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../build/fmus"),
    }
}

/// The seat motion used by every benchmark loop at step `k` of size `h`: a 2 Hz vertical and a
/// 1.3 Hz fore-and-aft sine of 5 mm and a 0.7 Hz pitch of 5 mrad, as the nine plant inputs'
/// first six [xs, zs, thetas, xs', zs', thetas'].
pub fn seat_motion(k: usize, h: f64) -> [f64; 6] {
    let t = k as f64 * h;
    let (wx, wz, wp) = (
        2.0 * std::f64::consts::PI * 1.3,
        2.0 * std::f64::consts::PI * 2.0,
        2.0 * std::f64::consts::PI * 0.7,
    );
    let a = 5e-3;
    [
        a * (wx * t).sin(),
        a * (wz * t).sin(),
        a * (wp * t).sin(),
        a * wx * (wx * t).cos(),
        a * wz * (wz * t).cos(),
        a * wp * (wp * t).cos(),
    ]
}
