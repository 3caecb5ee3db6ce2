//! Packages the test vehicle as `<out>/PowerBondVehicle.fmu` with the workspace's packager, and
//! its OSP-IS variable groups next to it as `<out>/PowerBondVehicle_OspModelDescription.xml`:
//! `cargo run -p power-bond-vehicle --example package -- --lib <libpower_bond_vehicle.so>
//! --out <dir>` (scripts/build_fmus.sh runs it into build/test-fmus/). Not a shipped FMU: it
//! is not in modelDescription/fmus.txt.

use std::path::PathBuf;
use std::process::ExitCode;

use seatvib_model_description::{package, render_osp_committed};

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
    let desc = power_bond_vehicle::description();
    let result = render_osp_committed(&desc, power_bond_vehicle::osp::VARIABLE_GROUPS)
        .map_err(|e| format!("invalid OSP-IS variable groups:\n{e}"))
        .and_then(|osp| {
            let time = package::packaging_time()?;
            let fmu = package::write_fmu(
                &desc,
                &power_bond_vehicle::documentation_html(),
                &lib,
                &out,
                time,
            )?;
            let osp_path = out.join(format!(
                "{}_OspModelDescription.xml",
                desc.info.model_identifier
            ));
            std::fs::write(&osp_path, osp)
                .map_err(|e| format!("cannot write {}: {e}", osp_path.display()))?;
            Ok((fmu, osp_path))
        });
    match result {
        Ok((fmu, osp_path)) => {
            println!("{}\n{}", fmu.display(), osp_path.display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("package: {e}");
            ExitCode::FAILURE
        }
    }
}
