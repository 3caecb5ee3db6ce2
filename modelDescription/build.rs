//! Generates the FMU table of `src/fmus.rs` from `fmus.txt`, the one list of shipped FMUs.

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
    let mut arms = String::new();
    let mut osp_arms = String::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = line.split_whitespace().collect();
        let [id, package, role] = fields[..] else {
            panic!(
                "{}:{}: expected `<ModelIdentifier> <cargo package> <role>`, got {line:?}",
                list.display(),
                n + 1
            );
        };
        let krate = package.replace('-', "_");
        writeln!(
            table,
            "    Fmu {{ id: {id:?}, package: {package:?}, role: {role:?} }},"
        )
        .unwrap();
        writeln!(
            arms,
            "        {id:?} => Some(({krate}::description(), {krate}::documentation_html())),"
        )
        .unwrap();
        writeln!(
            osp_arms,
            "        {id:?} => Some({krate}::osp::VARIABLE_GROUPS),"
        )
        .unwrap();
    }
    table.push_str("];\n");
    let lookup = format!(
        "/// Generated from fmus.txt by build.rs.\nfn generated_lookup(id: &str) -> Option<(Description, String)> {{\n    match id {{\n{arms}        _ => None,\n    }}\n}}\n"
    );
    let osp_lookup = format!(
        "/// Generated from fmus.txt by build.rs.\nfn generated_osp_groups(id: &str) -> Option<&'static [crate::osp::GroupDecl]> {{\n    match id {{\n{osp_arms}        _ => None,\n    }}\n}}\n"
    );
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets it")).join("fmus.rs");
    std::fs::write(&out, table + &lookup + &osp_lookup)
        .unwrap_or_else(|e| panic!("cannot write {}: {e}", out.display()));
}
