//! Integration tests that load the packaged `.fmu` archives the way a co-simulation master
//! does: through an independent FMI 2.0 importer (rust-fmi's `fmi` crate), which unzips the
//! archive, parses `modelDescription.xml`, loads `binaries/linux64/<ID>.so` and calls the C API.
//!
//! What it is for: catching what unit tests of the Rust crates cannot see (packaging, symbol
//! export, the XML as an importer parses it, the C calling convention, GUID checks). Not for
//! model accuracy; that is tested in the model crates.
//!
//! The archives are built by `scripts/build_fmus.sh` into `build/fmus/`; the tests fail (never
//! skip) when they are missing.

use std::path::{Path, PathBuf};

/// Path of the packaged FMU `<workspace>/build/fmus/<id>.fmu`, or an error that says how to
/// build it.
pub fn fmu_path(id: &str) -> Result<PathBuf, String> {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    let root = manifest.ancestors().nth(2).unwrap_or(manifest);
    let path = root.join("build/fmus").join(format!("{id}.fmu"));
    if path.is_file() {
        Ok(path)
    } else {
        Err(format!(
            "{} is missing: run scripts/build_fmus.sh first (it builds the FMU crates and \
             packages build/fmus/*.fmu)",
            path.display()
        ))
    }
}

/// Path of the packaged FMI 3.0 FMU `<workspace>/build/fmus/fmi3/<id>.fmu`, or an error that
/// says how to build it.
pub fn fmu3_path(id: &str) -> Result<PathBuf, String> {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    let root = manifest.ancestors().nth(2).unwrap_or(manifest);
    let path = root.join("build/fmus/fmi3").join(format!("{id}.fmu"));
    if path.is_file() {
        Ok(path)
    } else {
        Err(format!(
            "{} is missing: run scripts/build_fmus.sh first (it packages build/fmus/fmi3/*.fmu \
             beside the FMI 2.0 archives)",
            path.display()
        ))
    }
}
