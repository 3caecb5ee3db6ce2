//! Reliability tests of the packaged seatvib FMUs, through their C API only.
//!
//! Everything here treats an FMU as a master does: it unzips `build/fmus/<ID>.fmu`, reads
//! `modelDescription.xml`, `dlopen`s `binaries/linux64/<ID>.so` and calls the 34 FMI 2.0
//! functions. Nothing links the FMU crates or the FMI layer crate, so the tests check the
//! shipped binaries, and the [`oracle`] is an independent model of the FMI 2.0 Co-Simulation
//! state machine (written from the standard's calling-sequence table), not a copy of the FMUs'
//! own masks.
//!
//! - [`fmu`]: loading an archive (unzip, parse, `dlopen`, the 34 symbols) and the FMU list
//!   from `build/fmus/*.fmu`.
//! - [`fmu3`]: opening an FMI 3.0 archive (`build/fmus/fmi3`) and instantiating it as
//!   Co-Simulation, for the FMI 3.0 tests.
//! - [`md`]: the small part of `modelDescription.xml` the tests need.
//! - [`logger`]: a capturing `fmi2CallbackLogger`.
//! - [`oracle`]: which statuses each call may return, and what it changes.
//! - [`fuzz`]: the seeded call-sequence generator and executor behind the `fmi-fuzz` binary.
//! - [`prng`]: a small seeded PRNG, so every run is reproducible from its seed.
//!
//! What this crate is not for: model accuracy (the model crates and the Python tests) and
//! modelDescription conformance (the modelDescription crate and fmpy's validator).

pub mod ffi;
pub mod fmu;
pub mod fmu3;
pub mod fuzz;
pub mod logger;
pub mod md;
pub mod oracle;
pub mod prng;

/// Serialises the tests of one test binary that measure [`rss_bytes`]: RSS is the whole
/// process's, and the test harness runs a binary's tests on parallel threads, so a test that
/// measures it and every test beside it hold this guard (otherwise a neighbour's allocations
/// count as the measuring test's growth).
pub fn rss_exclusive() -> std::sync::MutexGuard<'static, ()> {
    static LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());
    // A test that failed while holding it poisons it; the next test still runs alone.
    LOCK.lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// Resident set size of this process in bytes, from `/proc/self/statm` (Linux).
pub fn rss_bytes() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/self/statm").ok()?;
    let pages: u64 = text.split_whitespace().nth(1)?.parse().ok()?;
    Some(pages * 4096)
}
