//! `fmu-elf-check [DIR | FILE.fmu]...`: checks the Linux binaries of packaged FMUs (see the
//! `seatvib_elf_check` crate) and prints one line per library: the highest glibc version, the
//! NEEDED list, the number of exported symbols. Default: `build/fmus` of the workspace. Exits
//! non-zero, listing each violation, if any rule is broken.

use std::path::PathBuf;
use std::process::ExitCode;

use seatvib_elf_check::check_fmu;

fn main() -> ExitCode {
    let mut args: Vec<PathBuf> = std::env::args_os().skip(1).map(PathBuf::from).collect();
    if args.is_empty() {
        args.push(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../build/fmus"));
    }
    let mut files = Vec::new();
    for a in &args {
        if a.is_dir() {
            let mut found: Vec<PathBuf> = match std::fs::read_dir(a) {
                Ok(rd) => rd
                    .filter_map(|e| e.ok().map(|e| e.path()))
                    .filter(|p| p.extension().is_some_and(|x| x == "fmu"))
                    .collect(),
                Err(e) => {
                    eprintln!("fmu-elf-check: {}: {e}", a.display());
                    return ExitCode::FAILURE;
                }
            };
            if found.is_empty() {
                eprintln!(
                    "fmu-elf-check: no .fmu in {} (run scripts/build_fmus.sh)",
                    a.display()
                );
                return ExitCode::FAILURE;
            }
            found.sort();
            files.extend(found);
        } else {
            files.push(a.clone());
        }
    }
    let mut failures = Vec::new();
    for f in &files {
        match check_fmu(f) {
            Ok(report) => {
                print!("{report}");
                failures.extend(report.failures());
            }
            Err(e) => failures.push(e),
        }
    }
    if failures.is_empty() {
        println!("fmu-elf-check: {} FMUs ok", files.len());
        ExitCode::SUCCESS
    } else {
        for line in &failures {
            eprintln!("FAIL {line}");
        }
        eprintln!("fmu-elf-check: {} violations", failures.len());
        ExitCode::FAILURE
    }
}
