//! Packages the test vehicle as `<out>/PowerBondVehicle.fmu` with the workspace's packager:
//! `cargo run -p power-bond-vehicle --example package -- --lib <libpower_bond_vehicle.so>
//! --out <dir>` (scripts/build_fmus.sh runs it into build/test-fmus/). Not a shipped FMU: it
//! is not in modelDescription/fmus.txt.

use std::path::PathBuf;
use std::process::ExitCode;

use seatvib_model_description::package;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut lib = None;
    let mut out = None;
    let mut rest = args.iter();
    while let Some(flag) = rest.next() {
        match (flag.as_str(), rest.next()) {
            ("--lib", Some(value)) => lib = Some(PathBuf::from(value)),
            ("--out", Some(value)) => out = Some(PathBuf::from(value)),
            _ => {
                eprintln!("usage: package --lib <libpower_bond_vehicle.so> --out <dir>");
                return ExitCode::from(2);
            }
        }
    }
    let (Some(lib), Some(out)) = (lib, out) else {
        eprintln!("usage: package --lib <libpower_bond_vehicle.so> --out <dir>");
        return ExitCode::from(2);
    };
    let result = package::packaging_time().and_then(|time| {
        package::write_fmu(
            &power_bond_vehicle::description(),
            &power_bond_vehicle::documentation_html(),
            &lib,
            &out,
            time,
        )
    });
    match result {
        Ok(path) => {
            println!("{}", path.display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("package: {e}");
            ExitCode::FAILURE
        }
    }
}
