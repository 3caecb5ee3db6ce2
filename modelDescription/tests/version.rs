//! Every FMU's `version` attribute and the `generationTool` carry the workspace version
//! (`[workspace.package] version` of the root Cargo.toml), in the rendered and the committed XML.

use seatvib_model_description::{fmus, generation_tool, render_committed};

/// `[workspace.package] version` read from the root Cargo.toml itself.
fn workspace_version() -> String {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../Cargo.toml");
    let text = std::fs::read_to_string(&path).expect("root Cargo.toml");
    let mut in_section = false;
    for line in text.lines().map(str::trim) {
        if line.starts_with('[') {
            in_section = line == "[workspace.package]";
        } else if in_section {
            if let Some(v) = line.strip_prefix("version") {
                let v = v.trim_start().trim_start_matches('=').trim();
                return v.trim_matches('"').to_string();
            }
        }
    }
    panic!("no [workspace.package] version in {}", path.display());
}

#[test]
fn fmus_carry_the_workspace_version() {
    let version = workspace_version();
    assert_eq!(generation_tool(), format!("seatvib {version}"));
    for id in fmus::IDS {
        let (desc, _) = fmus::lookup(id).unwrap();
        assert_eq!(desc.info.version, version, "{id}: version");
        let xml = render_committed(&desc).unwrap();
        assert!(
            xml.contains(&format!(" version=\"{version}\"")),
            "{id}: version attribute"
        );
        assert!(
            xml.contains(&format!("generationTool=\"seatvib {version}\"")),
            "{id}: generationTool"
        );
    }
}
