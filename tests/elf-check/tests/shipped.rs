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
        // the shipped ones (the fourth field; `test` FMUs are not in build/fmus)
        .filter(|l| l.split_whitespace().nth(3) == Some("shipped"))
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

/// The FMI 3.0 archives (`<dir>/fmi3`) pass the same rules, and each holds the very library of
/// its FMI 2.0 archive (one build serves both).
#[test]
fn shipped_fmi3_fmus_pass_and_share_the_library() {
    use std::io::Read as _;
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
        // the shipped ones (the fourth field; `test` FMUs are not in build/fmus)
        .filter(|l| l.split_whitespace().nth(3) == Some("shipped"))
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    let library = |path: &PathBuf, entry: &str| -> Vec<u8> {
        let file = std::fs::File::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let mut zip = zip::ZipArchive::new(file).unwrap();
        let mut bytes = Vec::new();
        zip.by_name(entry)
            .unwrap_or_else(|e| panic!("{}: {entry}: {e}", path.display()))
            .read_to_end(&mut bytes)
            .unwrap();
        bytes
    };
    let mut failures = Vec::new();
    for id in ids {
        let path3 = dir.join("fmi3").join(format!("{id}.fmu"));
        assert!(
            path3.is_file(),
            "{} missing: run scripts/build_fmus.sh first",
            path3.display()
        );
        let report = check_fmu(&path3).unwrap_or_else(|e| panic!("{e}"));
        print!("{report}");
        failures.extend(report.failures());
        let so2 = library(
            &dir.join(format!("{id}.fmu")),
            &format!("binaries/linux64/{id}.so"),
        );
        let so3 = library(&path3, &format!("binaries/x86_64-linux/{id}.so"));
        assert!(
            so2 == so3,
            "{id}: the FMI 2.0 and FMI 3.0 archives hold different libraries"
        );
    }
    assert!(
        failures.is_empty(),
        "ELF rules broken:\n{}",
        failures.join("\n")
    );
}
