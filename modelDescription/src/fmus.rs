//! The FMUs this workspace ships, generated from `modelDescription/fmus.txt` (the one list,
//! which `scripts/build_fmus.sh` reads through `seatvib-fmu list --crates` and the Python front
//! reads directly).
//!
//! To add an FMU: add its line to `fmus.txt` and its crate as a dependency of this package (the
//! crate exports `description()`, `documentation_html()` and `osp::VARIABLE_GROUPS`).

use seatvib_fmi::Description;

/// One shipped FMU.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Fmu {
    /// Model identifier (also the `.fmu` and binary file name).
    pub id: &'static str,
    /// Cargo package of the FMU's cdylib (`lib<package with _>.so`).
    pub package: &'static str,
    /// `plant`, `controller` or `vehicle:<name>`.
    pub role: &'static str,
}

include!(concat!(env!("OUT_DIR"), "/fmus.rs"));

const fn ids<const N: usize>(fmus: &[Fmu]) -> [&'static str; N] {
    let mut out = [""; N];
    let mut i = 0;
    while i < N {
        out[i] = fmus[i].id;
        i += 1;
    }
    out
}

/// Model identifiers of all shipped FMUs, in the order of `fmus.txt`.
pub const IDS: &[&str] = &ids::<{ FMUS.len() }>(FMUS);

/// An FMU's description and its model-specific documentation HTML, by model identifier.
pub fn lookup(id: &str) -> Option<(Description, String)> {
    generated_lookup(id)
}

/// An FMU's OSP-IS variable groups (its crate's `osp::VARIABLE_GROUPS`), by model identifier.
pub fn osp_groups(id: &str) -> Option<&'static [crate::osp::GroupDecl]> {
    generated_osp_groups(id)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_is_consistent() {
        assert_eq!(IDS.len(), FMUS.len());
        assert!(!IDS.is_empty());
        for f in FMUS {
            let (desc, _) = lookup(f.id).expect("every listed FMU has a description");
            assert_eq!(desc.info.model_identifier, f.id);
            assert!(
                f.role == "plant" || f.role == "controller" || f.role.starts_with("vehicle:"),
                "{}: unknown role {:?}",
                f.id,
                f.role
            );
        }
    }
}
