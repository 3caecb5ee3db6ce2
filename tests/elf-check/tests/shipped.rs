//! The shipped archives (`build/fmus`, or `$SEATVIB_FMU_DIR`): every FMU of
//! modelDescription/fmus.txt is there and every library in it passes the rules.

use std::path::PathBuf;

use seatvib_elf_check::check_fmu;

#[test]
fn shipped_fmus_pass_the_elf_rules() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let dir = std::env::var_os("SEATVIB_FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("build/fmus"));
    let list = std::fs::read_to_string(root.join("modelDescription/fmus.txt"))
        .expect("modelDescription/fmus.txt");
    let ids: Vec<&str> = list
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    assert!(!ids.is_empty());
    let mut failures = Vec::new();
    for id in ids {
        let path = dir.join(format!("{id}.fmu"));
        assert!(
            path.is_file(),
            "{} missing: run scripts/build_fmus.sh first",
            path.display()
        );
        let report = check_fmu(&path).unwrap_or_else(|e| panic!("{e}"));
        print!("{report}");
        failures.extend(report.failures());
    }
    assert!(
        failures.is_empty(),
        "ELF rules broken:\n{}",
        failures.join("\n")
    );
}
