//! The FMUs of this workspace, generated from `modelDescription/fmus.txt` (the one list, which
//! `scripts/build_fmus.sh` reads through `seatvib-fmu list --crates [--test]` and the Python
//! front through the generated `python/src/seatvib/data/fmus.json`).
//!
//! This crate links no FMU: each FMU crate hands its description to the writer through its
//! own package entry ([`crate::entry`]), and the entry finds the FMU's role here by model
//! identifier. To add an FMU: its crate and its line in `fmus.txt`.

/// One FMU of the list.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Fmu {
    /// Model identifier (also the `.fmu` and binary file name).
    pub id: &'static str,
    /// Cargo package of the FMU's cdylib (`lib<package with _>.so`).
    pub package: &'static str,
    /// `plant`, `controller`, `vehicle:<name>` or the kind of a test FMU.
    pub role: &'static str,
    /// Shipped (build/fmus, committed XML copies) or test-only (build/test-fmus).
    pub shipped: bool,
}

include!(concat!(env!("OUT_DIR"), "/fmus.rs"));

const fn shipped_ids<const N: usize>(fmus: &[Fmu]) -> [&'static str; N] {
    let mut out = [""; N];
    let (mut i, mut k) = (0, 0);
    while i < fmus.len() {
        if fmus[i].shipped {
            out[k] = fmus[i].id;
            k += 1;
        }
        i += 1;
    }
    out
}

const fn count_shipped(fmus: &[Fmu]) -> usize {
    let (mut i, mut n) = (0, 0);
    while i < fmus.len() {
        if fmus[i].shipped {
            n += 1;
        }
        i += 1;
    }
    n
}

/// Model identifiers of the shipped FMUs, in the order of `fmus.txt`.
pub const IDS: &[&str] = &shipped_ids::<{ count_shipped(FMUS) }>(FMUS);

/// Path of the Python front's copy of the list, relative to the workspace root.
pub const FMUS_JSON_PATH: &str = "python/src/seatvib/data/fmus.json";

/// The list as the Python front reads it (`python/src/seatvib/data/fmus.json`).
pub fn fmus_json() -> String {
    let mut s = String::from(
        "{\n  \"generated_by\": \"cargo run -p seatvib-model-description --bin seatvib-fmu -- \
         fmus-json > python/src/seatvib/data/fmus.json (from modelDescription/fmus.txt)\",\n  \
         \"fmus\": [\n",
    );
    for (i, f) in FMUS.iter().enumerate() {
        s.push_str(&format!(
            "    {{\"id\": \"{}\", \"crate\": \"{}\", \"role\": \"{}\", \"shipped\": {}}}{}\n",
            f.id,
            f.package,
            f.role,
            f.shipped,
            if i + 1 == FMUS.len() { "" } else { "," }
        ));
    }
    s.push_str("  ]\n}\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_is_consistent() {
        assert!(!IDS.is_empty());
        for f in FMUS {
            assert!(
                f.role == "plant"
                    || f.role == "controller"
                    || f.role.starts_with("vehicle:")
                    || !f.shipped,
                "{}: a shipped FMU's role is plant, controller or vehicle:<name>, got {:?}",
                f.id,
                f.role
            );
            assert_eq!(
                FMUS.iter().filter(|g| g.id == f.id).count(),
                1,
                "{} twice",
                f.id
            );
        }
        assert_eq!(IDS.len(), FMUS.iter().filter(|f| f.shipped).count());
    }

    #[test]
    fn committed_python_copy_is_current() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("..")
            .join(FMUS_JSON_PATH);
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            committed == fmus_json(),
            "{FMUS_JSON_PATH} is stale (or missing): regenerate it with `cargo run -p \
             seatvib-model-description --bin seatvib-fmu -- fmus-json > {FMUS_JSON_PATH}`"
        );
    }

    #[test]
    fn committed_copies_belong_to_shipped_fmus() {
        // every committed XML copy in modelDescription/ is of a shipped FMU (a removed or
        // renamed FMU leaves none behind), and every shipped FMU has its three
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        let mut orphans = Vec::new();
        for sub in [dir.to_path_buf(), dir.join("fmi3")] {
            for entry in std::fs::read_dir(&sub).expect("modelDescription/ is readable") {
                let name = entry.expect("a directory entry").file_name();
                let name = name.to_string_lossy();
                let Some(stem) = name.strip_suffix(".xml") else {
                    continue;
                };
                let id = stem.strip_suffix("_OspModelDescription").unwrap_or(stem);
                if !IDS.contains(&id) {
                    orphans.push(sub.join(&*name).display().to_string());
                }
            }
        }
        assert!(
            orphans.is_empty(),
            "committed copies of no shipped FMU: {orphans:?}"
        );
        for id in IDS {
            for path in [
                dir.join(format!("{id}.xml")),
                dir.join("fmi3").join(format!("{id}.xml")),
                dir.join(format!("{id}_OspModelDescription.xml")),
            ] {
                assert!(path.is_file(), "{} missing", path.display());
            }
        }
    }
}
