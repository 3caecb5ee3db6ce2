//! Generates the FMU table of `src/fmus.rs` from `fmus.txt`, the one list of FMUs.

use std::fmt::Write as _;
use std::path::PathBuf;

fn main() {
    let manifest = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets it"));
    let list = manifest.join("fmus.txt");
    println!("cargo:rerun-if-changed={}", list.display());
    let text = std::fs::read_to_string(&list)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", list.display()));

    let mut table =
        String::from("/// Generated from fmus.txt by build.rs.\npub const FMUS: &[Fmu] = &[\n");
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = line.split_whitespace().collect();
        let [id, package, role, kind] = fields[..] else {
            panic!(
                "{}:{}: expected `<ModelIdentifier> <cargo package> <role> <shipped|test>`, got \
                 {line:?}",
                list.display(),
                n + 1
            );
        };
        let shipped = match kind {
            "shipped" => true,
            "test" => false,
            other => panic!(
                "{}:{}: the fourth field must be `shipped` or `test`, got {other:?}",
                list.display(),
                n + 1
            ),
        };
        writeln!(
            table,
            "    Fmu {{ id: {id:?}, package: {package:?}, role: {role:?}, shipped: {shipped} }},"
        )
        .unwrap();
    }
    table.push_str("];\n");
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets it")).join("fmus.rs");
    std::fs::write(&out, table).unwrap_or_else(|e| panic!("cannot write {}: {e}", out.display()));
}
