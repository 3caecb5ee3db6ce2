//! `seatvib-fmu`: renders and packages the workspace's FMUs (FMI 2.0 and FMI 3.0, Co-Simulation and
//! Model Exchange) and their OSP model descriptions.
//!
//! ```text
//! seatvib-fmu xml <ID> [--fmi 3]                       print modelDescription.xml (committed form)
//! seatvib-fmu osp-xml <ID>                             print <ID>_OspModelDescription.xml (OSP-IS)
//! seatvib-fmu update-xml                               rewrite modelDescription/<ID>.xml,
//!                                                      modelDescription/fmi3/<ID>.xml and
//!                                                      modelDescription/<ID>_OspModelDescription.xml
//!                                                      for every FMU
//! seatvib-fmu package <ID> --lib <lib.so> --out <dir> [--add-binary <platform>=<path>]...
//!                                                      write <dir>/<ID>.fmu and, next to it,
//!                                                      <dir>/<ID>_OspModelDescription.xml
//! seatvib-fmu package <ID> --fmi 3 --lib <lib.so> --out <dir> [--add-binary <platform>=<path>]...
//!                                                      write the FMI 3.0 archive <dir>/<ID>.fmu
//! seatvib-fmu list [--crates]                          print the model identifiers
//!                                                      (with --crates: `<ID> <cargo package>`)
//! ```
//!
//! `--add-binary` (repeatable) adds a binary built elsewhere for another FMI 2.0 platform
//! (win64, win32, darwin64) as `binaries/<platform>/<ID>.<dll|dylib>`; the file must be a PE
//! (Windows) or Mach-O (macOS) library of that platform.
//!
//! `package` stamps the XML and the zip entries with `SOURCE_DATE_EPOCH` when set, otherwise
//! with the current time. Usually run through `scripts/build_fmus.sh`.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use seatvib_model_description::{
    fmus, package, render_committed, render_committed3, render_osp_committed,
};

const USAGE: &str = "usage:
  seatvib-fmu xml <ID> [--fmi 3]
  seatvib-fmu osp-xml <ID>
  seatvib-fmu update-xml
  seatvib-fmu package <ID> --fmi 3 --lib <path to lib<crate>.so> --out <dir> [--add-binary <platform>=<path>]...
      (platform: x86_64-windows, x86_64-darwin or aarch64-darwin; repeatable)
  seatvib-fmu package <ID> --lib <path to lib<crate>.so> --out <dir> [--add-binary <platform>=<path>]...
      (platform: win64, win32 or darwin64; repeatable)
  seatvib-fmu list [--crates]";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("seatvib-fmu: {e}");
            ExitCode::FAILURE
        }
    }
}

fn lookup(id: &str) -> Result<(seatvib_fmi::Description, String), String> {
    fmus::lookup(id).ok_or_else(|| format!("unknown FMU {id:?}; known: {}", fmus::IDS.join(", ")))
}

/// The OSP-IS model description of an FMU (its variable groups, checked against its table).
fn osp_xml(desc: &seatvib_fmi::Description) -> Result<String, String> {
    let id = desc.info.model_identifier;
    let groups = fmus::osp_groups(id).ok_or_else(|| format!("{id}: no OSP-IS variable groups"))?;
    render_osp_committed(desc, groups)
        .map_err(|e| format!("invalid OSP-IS variable groups of {id}:\n{e}"))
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

/// Folder of the committed XML copies (this package's folder).
fn committed_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn run(args: &[String]) -> Result<(), String> {
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    match args.as_slice() {
        ["xml", id] => {
            let (desc, _) = lookup(id)?;
            print!("{}", render_committed(&desc)?);
            Ok(())
        }
        ["osp-xml", id] => {
            let (desc, _) = lookup(id)?;
            print!("{}", osp_xml(&desc)?);
            Ok(())
        }
        ["xml", id, "--fmi", "3"] => {
            let (desc, _) = lookup(id)?;
            print!("{}", render_committed3(&desc)?);
            Ok(())
        }
        ["update-xml"] => {
            std::fs::create_dir_all(committed_dir().join("fmi3"))
                .map_err(|e| format!("cannot create modelDescription/fmi3: {e}"))?;
            for id in fmus::IDS {
                let (desc, _) = lookup(id)?;
                let xml = render_committed(&desc)?;
                update_file(&committed_dir().join(format!("{id}.xml")), &xml)?;
                let xml3 = render_committed3(&desc)?;
                update_file(
                    &committed_dir().join("fmi3").join(format!("{id}.xml")),
                    &xml3,
                )?;
                let osp = osp_xml(&desc)?;
                let name = format!("{id}_OspModelDescription.xml");
                update_file(&committed_dir().join(name), &osp)?;
            }
            Ok(())
        }
        ["package", id, "--fmi", "3", rest @ ..] => {
            let (desc, extra) = lookup(id)?;
            let (lib, out, added) = package_options(rest)?;
            let time = package::packaging_time()?;
            let path = package::write_fmu3_with(&desc, &extra, &lib, &added, &out, time)?;
            println!("{}", path.display());
            Ok(())
        }
        ["package", id, rest @ ..] => {
            let (desc, extra) = lookup(id)?;
            let (lib, out, added) = package_options(rest)?;
            let time = package::packaging_time()?;
            // checked before anything is written
            let osp = osp_xml(&desc)?;
            let path = package::write_fmu_with(&desc, &extra, &lib, &added, &out, time)?;
            println!("{}", path.display());
            // where OSP masters (libcosim) look for it: next to the .fmu, named after modelName
            let osp_path = out.join(format!("{id}_OspModelDescription.xml"));
            std::fs::write(&osp_path, osp)
                .map_err(|e| format!("cannot write {}: {e}", osp_path.display()))?;
            println!("{}", osp_path.display());
            Ok(())
        }
        ["list"] => {
            for id in fmus::IDS {
                println!("{id}");
            }
            Ok(())
        }
        ["list", "--crates"] => {
            for f in fmus::FMUS {
                println!("{} {}", f.id, f.package);
            }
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
