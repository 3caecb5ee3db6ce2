//! `seatvib-fmu`: the list of the workspace's FMUs (`modelDescription/fmus.txt`).
//!
//! ```text
//! seatvib-fmu list [--crates] [--test]     print the model identifiers of the shipped FMUs
//!                                          (--test: of the test-only ones; --crates:
//!                                          `<ID> <cargo package>` a line)
//! seatvib-fmu fmus-json                    print python/src/seatvib/data/fmus.json
//! ```
//!
//! Rendering and packaging are each FMU crate's own entry (this crate links no FMU):
//! `cargo run -p <fmu crate> --example package -- <xml|osp-xml|update-xml|package ...>`, see
//! `seatvib_model_description::entry`.

use std::process::ExitCode;

use seatvib_model_description::fmus;

const USAGE: &str = "usage:
  seatvib-fmu list [--crates] [--test]
  seatvib-fmu fmus-json
(rendering and packaging: cargo run -p <fmu crate> --example package -- help)";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let (crates, test) = match args.as_slice() {
        ["fmus-json"] => {
            print!("{}", fmus::fmus_json());
            return ExitCode::SUCCESS;
        }
        ["-h" | "--help" | "help"] => {
            println!("{USAGE}");
            return ExitCode::SUCCESS;
        }
        ["list", flags @ ..] if flags.iter().all(|f| *f == "--crates" || *f == "--test") => {
            (flags.contains(&"--crates"), flags.contains(&"--test"))
        }
        _ => {
            eprintln!("seatvib-fmu: bad arguments {args:?}\n{USAGE}");
            return ExitCode::FAILURE;
        }
    };
    for f in fmus::FMUS.iter().filter(|f| f.shipped != test) {
        if crates {
            println!("{} {}", f.id, f.package);
        } else {
            println!("{}", f.id);
        }
    }
    ExitCode::SUCCESS
}
