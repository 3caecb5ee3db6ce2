//! The packaging entry of one FMU crate: what its `examples/package.rs` runs and what its
//! `tests/package.rs` checks, so the FMU crates depend on this writer and never the reverse
//! (the writer links no FMU library).
//!
//! Every FMU crate follows one pattern: `src/lib.rs` (the variable table and the model,
//! `description()` and `documentation_html()`), `src/osp.rs` (`VARIABLE_GROUPS`), and
//!
//! ```text
//! examples/package.rs   seatvib_model_description::fmu_entry!(my_fmu_crate);
//! tests/package.rs      seatvib_model_description::fmu_tests!(my_fmu_crate);
//! ```
//!
//! plus its line in `modelDescription/fmus.txt` (the one list). The entry's commands
//! (`cargo run -p <crate> --example package -- <command>`):
//!
//! ```text
//! xml [--fmi 3]                                print modelDescription.xml (committed form)
//! osp-xml                                      print <ID>_OspModelDescription.xml (OSP-IS)
//! update-xml                                   rewrite the committed copies (shipped FMUs):
//!                                              modelDescription/<ID>.xml, fmi3/<ID>.xml and
//!                                              <ID>_OspModelDescription.xml
//! package --lib <lib.so> --out <dir> [--add-binary <platform>=<path>]...
//!                                              write <dir>/<ID>.fmu (FMI 2.0) and, next to
//!                                              it, <dir>/<ID>_OspModelDescription.xml
//! package --fmi 3 --lib <lib.so> --out <dir> [--add-binary <platform>=<path>]...
//!                                              write the FMI 3.0 archive <dir>/<ID>.fmu
//! ```
//!
//! `--add-binary` (repeatable) adds a binary built elsewhere for another platform (FMI 2.0:
//! win64, win32, darwin64; FMI 3.0: x86_64-windows, x86_64-darwin, aarch64-darwin) as
//! `binaries/<platform>/<ID>.<dll|dylib>`. `package` stamps the
//! XML and the zip entries with `SOURCE_DATE_EPOCH` when set, otherwise with the current time.
//! Usually run through `scripts/build_fmus.sh`.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use seatvib_fmi::fmi3::Fmi3Extras;
use seatvib_fmi::Description;

use crate::{
    check, fmus, generation_tool, osp, package, render_committed, render_committed3,
    render_osp_committed, render_terminals, terminals::ports_of, GroupDecl, COMMITTED_DATE,
};

/// What the packager needs of one FMU, handed over by its crate ([`fmu!`](crate::fmu)).
#[derive(Clone, Debug)]
pub struct Fmu {
    /// The variable table and model information.
    pub description: Description,
    /// The model-specific section of `documentation/index.html`.
    pub documentation_html: String,
    /// The OSP-IS variable groups (the crate's `osp::VARIABLE_GROUPS`).
    pub osp_groups: &'static [GroupDecl],
}

/// The [`Fmu`] of an FMU crate: `fmu!(plant_fmu)`.
#[macro_export]
macro_rules! fmu {
    ($krate:ident) => {
        $crate::entry::Fmu {
            description: $krate::description(),
            documentation_html: $krate::documentation_html(),
            osp_groups: $krate::osp::VARIABLE_GROUPS,
        }
    };
}

/// The `main` of an FMU crate's `examples/package.rs`: `fmu_entry!(plant_fmu);`.
#[macro_export]
macro_rules! fmu_entry {
    ($krate:ident) => {
        fn main() -> ::std::process::ExitCode {
            $crate::entry::main(&$crate::fmu!($krate))
        }
    };
}

/// The tests of an FMU crate's `tests/package.rs`: `fmu_tests!(plant_fmu);` (the checks, the
/// committed copies, the ports of its role, the version, the FMI 3.0 description).
#[macro_export]
macro_rules! fmu_tests {
    ($krate:ident) => {
        #[test]
        fn is_listed_and_passes_the_checks() {
            $crate::entry::check_fmu(&$crate::fmu!($krate)).unwrap_or_else(|e| panic!("{e}"));
        }
        #[test]
        fn committed_copies_are_up_to_date() {
            $crate::entry::check_committed(&$crate::fmu!($krate)).unwrap_or_else(|e| panic!("{e}"));
        }
        #[test]
        fn declares_the_ports_of_its_role() {
            $crate::entry::check_ports(&$crate::fmu!($krate)).unwrap_or_else(|e| panic!("{e}"));
        }
        #[test]
        fn carries_the_workspace_version() {
            $crate::entry::check_version(&$crate::fmu!($krate)).unwrap_or_else(|e| panic!("{e}"));
        }
        #[test]
        fn fmi3_keeps_the_fmi2_value_references_and_token() {
            $crate::entry::check_fmi3(&$crate::fmu!($krate)).unwrap_or_else(|e| panic!("{e}"));
        }
    };
}

const USAGE: &str = "usage (cargo run -p <fmu crate> --example package -- ...):
  xml [--fmi 3]
  osp-xml
  update-xml
  package --fmi 3 --lib <path to lib<crate>.so> --out <dir> [--add-binary <platform>=<path>]...
      (platform: x86_64-windows, x86_64-darwin or aarch64-darwin; repeatable)
  package --lib <path to lib<crate>.so> --out <dir> [--add-binary <platform>=<path>]...
      (platform: win64, win32 or darwin64; repeatable)";

/// Runs the command line of `std::env::args()` for `fmu`; errors go to stderr.
pub fn main(fmu: &Fmu) -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(fmu, &args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("package {}: {e}", fmu.description.info.model_identifier);
            ExitCode::FAILURE
        }
    }
}

/// The list entry of `fmu` (by model identifier), or an error saying where to add it.
pub fn listed(fmu: &Fmu) -> Result<&'static fmus::Fmu, String> {
    let id = fmu.description.info.model_identifier;
    fmus::FMUS.iter().find(|f| f.id == id).ok_or_else(|| {
        format!(
            "{id} is not in modelDescription/fmus.txt: add its line there (the one list of FMUs)"
        )
    })
}

/// The OSP-IS model description of `fmu` (its variable groups, checked against its table).
pub fn osp_xml(fmu: &Fmu) -> Result<String, String> {
    let id = fmu.description.info.model_identifier;
    render_osp_committed(&fmu.description, fmu.osp_groups)
        .map_err(|e| format!("invalid OSP-IS variable groups of {id}:\n{e}"))
}

/// Folder of the committed XML copies (this package's folder, `modelDescription/`).
pub fn committed_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The committed copies of a shipped FMU: (path, rendered text).
fn committed_copies(fmu: &Fmu) -> Result<Vec<(PathBuf, String)>, String> {
    let id = fmu.description.info.model_identifier;
    let dir = committed_dir();
    Ok(vec![
        (
            dir.join(format!("{id}.xml")),
            render_committed(&fmu.description)?,
        ),
        (
            dir.join("fmi3").join(format!("{id}.xml")),
            render_committed3(&fmu.description)?,
        ),
        (
            dir.join(format!("{id}_OspModelDescription.xml")),
            osp_xml(fmu)?,
        ),
    ])
}

/// Writes `text` to `path` unless it holds it already; prints what it did.
fn update_file(path: &Path, text: &str) -> Result<(), String> {
    let unchanged = std::fs::read_to_string(path).is_ok_and(|old| old == text);
    if !unchanged {
        std::fs::write(path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    println!(
        "{} {}",
        if unchanged { "unchanged" } else { "wrote" },
        path.display()
    );
    Ok(())
}

/// Runs one command (see the module doc) for `fmu`.
pub fn run(fmu: &Fmu, args: &[String]) -> Result<(), String> {
    run_at(fmu, args, None)
}

/// [`run`], with `package` stamping `unix_time` instead of `SOURCE_DATE_EPOCH` or the clock
/// when it is given (for tests, which must not set the environment of a threaded process).
pub fn run_at(fmu: &Fmu, args: &[String], unix_time: Option<i64>) -> Result<(), String> {
    let packaging_time = || unix_time.map_or_else(package::packaging_time, Ok);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let desc = &fmu.description;
    let id = desc.info.model_identifier;
    match args.as_slice() {
        ["xml"] => {
            print!("{}", render_committed(desc)?);
            Ok(())
        }
        ["xml", "--fmi", "3"] => {
            print!("{}", render_committed3(desc)?);
            Ok(())
        }
        ["osp-xml"] => {
            print!("{}", osp_xml(fmu)?);
            Ok(())
        }
        ["update-xml"] => {
            if !listed(fmu)?.shipped {
                return Err(format!(
                    "{id} is test-only (not shipped): it has no committed copies"
                ));
            }
            std::fs::create_dir_all(committed_dir().join("fmi3"))
                .map_err(|e| format!("cannot create modelDescription/fmi3: {e}"))?;
            for (path, text) in committed_copies(fmu)? {
                update_file(&path, &text)?;
            }
            Ok(())
        }
        ["package", "--fmi", "3", rest @ ..] => {
            let (lib, out, added) = package_options(rest)?;
            let time = packaging_time()?;
            let path =
                package::write_fmu3_with(desc, &fmu.documentation_html, &lib, &added, &out, time)?;
            println!("{}", path.display());
            Ok(())
        }
        ["package", rest @ ..] => {
            let (lib, out, added) = package_options(rest)?;
            let time = packaging_time()?;
            // checked before anything is written
            let osp = osp_xml(fmu)?;
            let path =
                package::write_fmu_with(desc, &fmu.documentation_html, &lib, &added, &out, time)?;
            println!("{}", path.display());
            // where OSP masters (libcosim) look for it: next to the .fmu, named after modelName
            let osp_path = out.join(format!("{id}_OspModelDescription.xml"));
            std::fs::write(&osp_path, osp)
                .map_err(|e| format!("cannot write {}: {e}", osp_path.display()))?;
            println!("{}", osp_path.display());
            Ok(())
        }
        ["-h" | "--help" | "help"] => {
            println!("{USAGE}");
            Ok(())
        }
        _ => Err(format!("bad arguments {args:?}\n{USAGE}")),
    }
}

type PackageOptions = (PathBuf, PathBuf, Vec<package::AddedBinary>);

fn package_options(rest: &[&str]) -> Result<PackageOptions, String> {
    let mut lib = None;
    let mut out = None;
    let mut added = Vec::new();
    let mut it = rest.iter();
    while let Some(&flag) = it.next() {
        let value = it
            .next()
            .ok_or_else(|| format!("{flag} needs a value\n{USAGE}"))?;
        let slot = match flag {
            "--lib" => &mut lib,
            "--out" => &mut out,
            "--add-binary" => {
                added.push(package::AddedBinary::parse(value)?);
                continue;
            }
            other => return Err(format!("unknown option {other:?}\n{USAGE}")),
        };
        *slot = Some(Path::new(value).to_path_buf());
    }
    let lib = lib.ok_or_else(|| format!("package needs --lib <path>\n{USAGE}"))?;
    let out = out.ok_or_else(|| format!("package needs --out <dir>\n{USAGE}"))?;
    if !lib.is_file() {
        return Err(format!(
            "library {} not found: build it first (cargo build --release -p <fmu crate>, or \
             scripts/build_fmus.sh)",
            lib.display()
        ));
    }
    for a in &added {
        if !a.path.is_file() {
            return Err(format!(
                "--add-binary {}={}: file not found",
                a.platform,
                a.path.display()
            ));
        }
    }
    Ok((lib, out, added))
}

/// The FMU is in the list under its crate's package name, its description passes the FMI 2.0
/// checks and its OSP-IS groups theirs, and its documentation section is not empty.
pub fn check_fmu(fmu: &Fmu) -> Result<(), String> {
    let id = fmu.description.info.model_identifier;
    listed(fmu)?;
    check(&fmu.description).map_err(|e| format!("{id}:\n{e}"))?;
    osp::check_groups(&fmu.description, fmu.osp_groups).map_err(|e| format!("{id}:\n{e}"))?;
    if fmu.documentation_html.trim().is_empty() {
        return Err(format!("{id}: documentation_html is empty"));
    }
    Ok(())
}

/// A shipped FMU's committed copies (`modelDescription/<ID>.xml`, `fmi3/<ID>.xml`,
/// `<ID>_OspModelDescription.xml`) are exactly what the writers produce from its crate (with
/// [`COMMITTED_DATE`]); a test-only FMU has none.
pub fn check_committed(fmu: &Fmu) -> Result<(), String> {
    let id = fmu.description.info.model_identifier;
    let copies = committed_copies(fmu)?;
    if !listed(fmu)?.shipped {
        let stray: Vec<String> = copies
            .iter()
            .filter(|(p, _)| p.exists())
            .map(|(p, _)| p.display().to_string())
            .collect();
        return if stray.is_empty() {
            Ok(())
        } else {
            Err(format!(
                "{id} is test-only but has committed copies: {}",
                stray.join(", ")
            ))
        };
    }
    let date = format!("generationDateAndTime=\"{COMMITTED_DATE}\"");
    let mut stale = Vec::new();
    for (path, text) in &copies {
        if path.extension().is_some_and(|e| e == "xml")
            && !path.ends_with(format!("{id}_OspModelDescription.xml"))
            && !text.contains(&date)
        {
            stale.push(format!("{}: rendered without {date}", path.display()));
        }
        match std::fs::read_to_string(path) {
            Ok(committed) if committed == *text => {}
            Ok(_) => stale.push(format!("{} differs", path.display())),
            Err(e) => stale.push(format!("{} unreadable: {e}", path.display())),
        }
    }
    if stale.is_empty() {
        Ok(())
    } else {
        let crate_name = listed(fmu)?.package;
        Err(format!(
            "{}\nregenerate with: cargo run -p {crate_name} --example package -- update-xml",
            stale.join("\n")
        ))
    }
}

/// The OSP-IS groups and FMI 3.0 terminals of the FMU's role: a plant has the seat port and
/// the actuator port, a controller the actuator port and the seat displacements, a vehicle
/// the seat port; another role (a test FMU of its own kind) declares neither.
pub fn check_ports(fmu: &Fmu) -> Result<(), String> {
    let desc = &fmu.description;
    let id = desc.info.model_identifier;
    let role = listed(fmu)?.role;
    let seat_groups: &[&str] = &[
        "seat_port_x",
        "seat_port_z",
        "seat_pitch_port",
        "seat_displacement_z",
    ];
    let (groups, terminals): (&[&str], &[&str]) = match role {
        "plant" => (seat_groups, &["seat", "actuator"]),
        "controller" => (
            &["actuator_force", "actuator_moment", "seat_displacement_z"],
            &["actuator"],
        ),
        r if r.starts_with("vehicle:") => (seat_groups, &["seat"]),
        _ => (&[], &[]),
    };
    let names: Vec<&str> = fmu.osp_groups.iter().map(|g| g.0).collect();
    for g in groups {
        if !names.contains(g) {
            return Err(format!("{id} ({role}) has no OSP-IS group {g}"));
        }
    }
    let have: Vec<&str> = ports_of(desc).iter().map(|p| p.name).collect();
    if have != terminals {
        return Err(format!(
            "{id} ({role}): terminals {have:?}, expected {terminals:?}"
        ));
    }
    if let Some(xml) = render_terminals(desc) {
        for p in ports_of(desc) {
            for m in p.members {
                if !xml.contains(&format!("variableName=\"{m}\" memberName=\"{m}\"")) {
                    return Err(format!("{id}: terminal {} lacks member {m}", p.name));
                }
            }
        }
    }
    Ok(())
}

/// `[workspace.package] version` read from the root Cargo.toml itself.
fn workspace_version() -> Result<String, String> {
    let path = committed_dir().join("../Cargo.toml");
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut in_section = false;
    for line in text.lines().map(str::trim) {
        if line.starts_with('[') {
            in_section = line == "[workspace.package]";
        } else if in_section {
            if let Some(v) = line.strip_prefix("version") {
                let v = v.trim_start().trim_start_matches('=').trim();
                return Ok(v.trim_matches('"').to_string());
            }
        }
    }
    Err(format!(
        "no [workspace.package] version in {}",
        path.display()
    ))
}

/// The FMU's `version` attribute and the `generationTool` carry the workspace version.
pub fn check_version(fmu: &Fmu) -> Result<(), String> {
    let desc = &fmu.description;
    let id = desc.info.model_identifier;
    let version = workspace_version()?;
    if generation_tool() != format!("seatvib {version}") {
        return Err(format!(
            "generationTool {} is not seatvib {version}",
            generation_tool()
        ));
    }
    if desc.info.version != version {
        return Err(format!(
            "{id}: version {} is not {version}",
            desc.info.version
        ));
    }
    let xml = render_committed(desc)?;
    if !xml.contains(&format!(" version=\"{version}\"")) {
        return Err(format!("{id}: no version attribute {version}"));
    }
    if !xml.contains(&format!("generationTool=\"seatvib {version}\"")) {
        return Err(format!("{id}: no generationTool seatvib {version}"));
    }
    Ok(())
}

/// The FMI 3.0 description keeps the FMI 2.0 value references (an array element is read
/// through its array) and the GUID as instantiation token, declares `time`, the event
/// indicator and one derivative per state, each naming its state.
pub fn check_fmi3(fmu: &Fmu) -> Result<(), String> {
    let desc = &fmu.description;
    let id = desc.info.model_identifier;
    let xml = render_committed3(desc)?;
    let mut missing = Vec::new();
    if !xml.contains(&format!("instantiationToken=\"{}\"", desc.guid)) {
        missing.push("the instantiationToken (the GUID)".to_string());
    }
    let extras = Fmi3Extras::of(desc);
    for (vr, v) in desc.variables.iter().enumerate() {
        let needle = match extras.array_of(vr) {
            Some(a) => format!("name=\"{}\" valueReference=\"{}\"", a.name, a.vr),
            None => format!(
                "name=\"{}\" valueReference=\"{vr}\"",
                v.name.replace('"', "&quot;")
            ),
        };
        if !xml.contains(&needle) {
            missing.push(needle);
        }
    }
    if !xml.contains(&format!("name=\"time\" valueReference=\"{}\"", extras.time)) {
        missing.push("time".to_string());
    }
    if xml.matches("<EventIndicator ").count()
        != usize::from(desc.capabilities.event_indicators > 0)
    {
        missing.push("the event indicator".to_string());
    }
    if xml.matches("<ContinuousStateDerivative ").count() != desc.derivatives.len() {
        missing.push("one ContinuousStateDerivative per state".to_string());
    }
    for (&d, &s) in desc.derivatives.iter().zip(&desc.states) {
        let name = &desc.variables[d].name;
        let ok = xml
            .lines()
            .find(|l| l.contains(&format!("name=\"{name}\" ")))
            .is_some_and(|line| line.contains(&format!("derivative=\"{s}\"")));
        if !ok {
            missing.push(format!("{name} derivative=\"{s}\""));
        }
    }
    if missing.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "{id}: FMI 3.0 description lacks {}",
            missing.join(", ")
        ))
    }
}
