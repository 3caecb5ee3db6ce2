//! Checks the Linux shared libraries inside packaged `.fmu` archives, the way a user on an old
//! Linux host would find out the hard way:
//!
//! - **glibc**: the highest `GLIBC_x.y` symbol version a library needs is at most
//!   [`MAX_GLIBC`] (2.17, the manylinux2014 baseline: RHEL/CentOS 7 and every later distribution);
//! - **needed**: `DT_NEEDED` names only the C runtime ([`ALLOWED_NEEDED`]: libc, libm,
//!   libpthread, libdl, librt, libgcc_s, the dynamic loader), no libstdc++ or anything else;
//! - **rpath**: no `DT_RPATH` / `DT_RUNPATH`;
//! - **exports**: the defined public dynamic symbols are exactly the FMI functions of the
//!   interfaces the archive's `modelDescription.xml` declares ([`expected_exports`]: the FMI 2.0
//!   25 common functions plus the 9 Co-Simulation and/or the 10 Model Exchange ones, and the 75
//!   of FMI 3.0, since one library serves the FMI 2.0 and the FMI 3.0 archive), no more and no
//!   fewer.
//!
//! The Windows DLLs and macOS dylibs of the archive get their own rules ([`foreign`]: system-only
//! imports, the same exact export set, install names, minimum macOS, arm64 code signature, no
//! build path).
//!
//! [`check_fmu`] reads one archive and returns a [`FmuReport`]; a violation names the FMU, the
//! library, the rule and the offending symbol or library. The `fmu-elf-check` binary prints the
//! report of a folder of archives (scripts/test.sh runs it on build/fmus), and the crate's
//! integration test fails on any violation.

pub mod foreign;

use std::collections::BTreeSet;
use std::fmt;
use std::io::Read as _;
use std::path::Path;

use object::elf;
use object::read::elf::{Dyn as _, FileHeader, Sym as _};
use object::Endianness;

/// The highest glibc symbol version a shipped library may need (major, minor).
pub const MAX_GLIBC: (u32, u32) = (2, 17);

/// Library name stems a shipped library may name in `DT_NEEDED` (`<stem>.so.<n>`), besides the
/// dynamic loader (`ld-linux*.so.*`).
pub const ALLOWED_NEEDED: &[&str] = &["libc", "libm", "libpthread", "libdl", "librt", "libgcc_s"];

/// FMI 2.0 functions every FMU exports (fmi2Functions.h, common part).
pub const FMI2_COMMON: &[&str] = &[
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
];

/// FMI 2.0 Co-Simulation functions.
pub const FMI2_CS: &[&str] = &[
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// FMI 2.0 Model Exchange functions.
pub const FMI2_ME: &[&str] = &[
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];

/// The 75 functions of FMI 3.0's fmi3Functions.h (3.0.x). A seatvib library exports every one
/// (importers such as fmpy load them all; the unsupported ones refuse with a reason).
pub const FMI3_ALL: &[&str] = &[
    "fmi3ActivateModelPartition",
    "fmi3CompletedIntegratorStep",
    "fmi3DeserializeFMUState",
    "fmi3DoStep",
    "fmi3EnterConfigurationMode",
    "fmi3EnterContinuousTimeMode",
    "fmi3EnterEventMode",
    "fmi3EnterInitializationMode",
    "fmi3EnterStepMode",
    "fmi3EvaluateDiscreteStates",
    "fmi3ExitConfigurationMode",
    "fmi3ExitInitializationMode",
    "fmi3FreeFMUState",
    "fmi3FreeInstance",
    "fmi3GetAdjointDerivative",
    "fmi3GetBinary",
    "fmi3GetBoolean",
    "fmi3GetClock",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetContinuousStates",
    "fmi3GetDirectionalDerivative",
    "fmi3GetEventIndicators",
    "fmi3GetFMUState",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt16",
    "fmi3GetInt32",
    "fmi3GetInt64",
    "fmi3GetInt8",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetOutputDerivatives",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3GetString",
    "fmi3GetUInt16",
    "fmi3GetUInt32",
    "fmi3GetUInt64",
    "fmi3GetUInt8",
    "fmi3GetVariableDependencies",
    "fmi3GetVersion",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateScheduledExecution",
    "fmi3Reset",
    "fmi3SerializeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SetBinary",
    "fmi3SetBoolean",
    "fmi3SetClock",
    "fmi3SetContinuousStates",
    "fmi3SetDebugLogging",
    "fmi3SetFMUState",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt16",
    "fmi3SetInt32",
    "fmi3SetInt64",
    "fmi3SetInt8",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3SetString",
    "fmi3SetTime",
    "fmi3SetUInt16",
    "fmi3SetUInt32",
    "fmi3SetUInt64",
    "fmi3SetUInt8",
    "fmi3Terminate",
    "fmi3UpdateDiscreteStates",
];

/// What a modelDescription.xml declares, as far as the exported functions depend on it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Interfaces {
    /// The `fmiVersion` attribute.
    pub fmi_version: String,
    /// A `<CoSimulation>` element is present.
    pub co_simulation: bool,
    /// A `<ModelExchange>` element is present.
    pub model_exchange: bool,
}

impl Interfaces {
    /// Reads the root attributes and interface elements of a modelDescription.xml.
    pub fn parse(xml: &str) -> Result<Self, String> {
        let doc =
            roxmltree::Document::parse(xml).map_err(|e| format!("modelDescription.xml: {e}"))?;
        let root = doc.root_element();
        if root.tag_name().name() != "fmiModelDescription" {
            return Err(format!(
                "modelDescription.xml: root element is <{}>, not <fmiModelDescription>",
                root.tag_name().name()
            ));
        }
        let fmi_version = root
            .attribute("fmiVersion")
            .ok_or("modelDescription.xml: no fmiVersion attribute")?
            .to_string();
        let has = |name: &str| root.children().any(|c| c.has_tag_name(name));
        Ok(Self {
            fmi_version,
            co_simulation: has("CoSimulation"),
            model_exchange: has("ModelExchange"),
        })
    }
}

/// The functions an FMU declaring `interfaces` must export, and nothing else.
///
/// One seatvib library serves the FMI 2.0 and the FMI 3.0 archive of an FMU (one build, one
/// check), so for either `fmiVersion` the set is: the FMI 2.0 functions of the declared
/// interfaces ([`FMI2_COMMON`], plus [`FMI2_CS`] for Co-Simulation and [`FMI2_ME`] for Model
/// Exchange) and all of FMI 3.0 ([`FMI3_ALL`]). Another `fmiVersion` is refused.
pub fn expected_exports(interfaces: &Interfaces) -> Result<BTreeSet<String>, String> {
    if interfaces.fmi_version != "2.0" && interfaces.fmi_version != "3.0" {
        return Err(format!(
            "fmiVersion {:?}: the exported-function lists of this FMI version are not in \
             tests/elf-check (only 2.0 and 3.0); add them to expected_exports",
            interfaces.fmi_version
        ));
    }
    if !interfaces.co_simulation && !interfaces.model_exchange {
        return Err("modelDescription.xml declares neither CoSimulation nor ModelExchange".into());
    }
    let mut set: BTreeSet<String> = FMI2_COMMON.iter().map(|s| s.to_string()).collect();
    if interfaces.co_simulation {
        set.extend(FMI2_CS.iter().map(|s| s.to_string()));
    }
    if interfaces.model_exchange {
        set.extend(FMI2_ME.iter().map(|s| s.to_string()));
    }
    set.extend(FMI3_ALL.iter().map(|s| s.to_string()));
    Ok(set)
}

/// What the rules look at in one shared library.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ElfFacts {
    /// Every `GLIBC_*` version name the library needs (from `.gnu.version_r`), sorted.
    pub glibc_versions: Vec<String>,
    /// `DT_NEEDED` entries, in file order.
    pub needed: Vec<String>,
    /// `DT_RPATH` entries.
    pub rpath: Vec<String>,
    /// `DT_RUNPATH` entries.
    pub runpath: Vec<String>,
    /// Defined dynamic symbols of global or weak binding with default or protected visibility.
    pub exports: BTreeSet<String>,
}

fn utf8(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// Reads the [`ElfFacts`] of a 64-bit ELF file.
pub fn read_elf(data: &[u8]) -> Result<ElfFacts, String> {
    let err = |e: object::read::Error| format!("ELF: {e}");
    let header = elf::FileHeader64::<Endianness>::parse(data).map_err(err)?;
    let endian = header.endian().map_err(err)?;
    let sections = header.sections(endian, data).map_err(err)?;
    let mut facts = ElfFacts::default();

    if let Some((dynamic, link)) = sections.dynamic(endian, data).map_err(err)? {
        let strings = sections.strings(endian, data, link).map_err(err)?;
        for d in dynamic {
            let tag = d.d_tag(endian);
            let list = if tag == elf::DT_NEEDED {
                &mut facts.needed
            } else if tag == elf::DT_RPATH {
                &mut facts.rpath
            } else if tag == elf::DT_RUNPATH {
                &mut facts.runpath
            } else {
                continue;
            };
            let offset = u32::try_from(d.d_val(endian)).map_err(|_| "ELF: bad string offset")?;
            list.push(utf8(
                strings
                    .get(offset)
                    .map_err(|()| "ELF: bad dynamic string")?,
            ));
        }
    }

    if let Some((mut needs, link)) = sections.gnu_verneed(endian, data).map_err(err)? {
        let strings = sections.strings(endian, data, link).map_err(err)?;
        let mut versions = BTreeSet::new();
        while let Some((_need, mut aux)) = needs.next().map_err(err)? {
            while let Some(a) = aux.next().map_err(err)? {
                let name = utf8(a.name(endian, strings).map_err(err)?);
                if name.starts_with("GLIBC_") {
                    versions.insert(name);
                }
            }
        }
        facts.glibc_versions = versions.into_iter().collect();
    }

    let symbols = sections
        .symbols(endian, data, elf::SHT_DYNSYM)
        .map_err(err)?;
    for sym in symbols.iter() {
        if sym.is_undefined(endian) {
            continue;
        }
        let bind = sym.st_bind();
        let public_bind =
            bind == elf::STB_GLOBAL || bind == elf::STB_WEAK || bind == elf::STB_GNU_UNIQUE;
        let vis = sym.st_visibility();
        let public_vis = vis == elf::STV_DEFAULT || vis == elf::STV_PROTECTED;
        let ty = sym.st_type();
        if !public_bind || !public_vis || ty == elf::STT_SECTION || ty == elf::STT_FILE {
            continue;
        }
        let name = utf8(sym.name(endian, symbols.strings()).map_err(err)?);
        if !name.is_empty() {
            facts.exports.insert(name);
        }
    }
    Ok(facts)
}

/// `(major, minor)` of a `GLIBC_<major>.<minor>[.<patch>]` version name.
pub fn glibc_version(name: &str) -> Option<(u32, u32)> {
    let rest = name.strip_prefix("GLIBC_")?;
    let mut parts = rest.split('.');
    let major = parts.next()?.parse().ok()?;
    let minor = parts.next().map_or(Some(0), |m| m.parse().ok())?;
    Some((major, minor))
}

/// Whether a `DT_NEEDED` name is one of the C runtime's libraries.
pub fn needed_allowed(name: &str) -> bool {
    if name.starts_with("ld-linux") {
        return true;
    }
    let stem = name.split(".so").next().unwrap_or(name);
    name.contains(".so") && ALLOWED_NEEDED.contains(&stem)
}

/// One broken rule.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Violation {
    /// Short name of the rule: `glibc`, `needed`, `rpath`, `runpath`, `exports`.
    pub rule: &'static str,
    /// What broke it (a version, a library, a symbol) and why.
    pub detail: String,
}

/// The rules applied to one library's facts against the exports its FMU must have.
pub fn violations(facts: &ElfFacts, expected: &BTreeSet<String>) -> Vec<Violation> {
    let mut out = Vec::new();
    let v = |rule, detail: String| Violation { rule, detail };
    for name in &facts.glibc_versions {
        match glibc_version(name) {
            Some(ver) if ver <= MAX_GLIBC => {}
            Some(_) => out.push(v(
                "glibc",
                format!(
                    "needs symbol version {name} > GLIBC_{}.{}",
                    MAX_GLIBC.0, MAX_GLIBC.1
                ),
            )),
            None => out.push(v(
                "glibc",
                format!("needs non-numeric symbol version {name}"),
            )),
        }
    }
    for lib in &facts.needed {
        if !needed_allowed(lib) {
            out.push(v(
                "needed",
                format!(
                    "DT_NEEDED {lib} is not one of {}, ld-linux",
                    ALLOWED_NEEDED.join(", ")
                ),
            ));
        }
    }
    for p in &facts.rpath {
        out.push(v("rpath", format!("has DT_RPATH {p:?}")));
    }
    for p in &facts.runpath {
        out.push(v("runpath", format!("has DT_RUNPATH {p:?}")));
    }
    for sym in facts.exports.difference(expected) {
        out.push(v(
            "exports",
            format!("exports {sym}, which is not an FMI function of the declared interfaces"),
        ));
    }
    for sym in expected.difference(&facts.exports) {
        out.push(v(
            "exports",
            format!("does not export {sym} (required by the declared interfaces)"),
        ));
    }
    out
}

/// The check of one library inside an archive.
#[derive(Clone, Debug)]
pub struct BinaryReport {
    /// Entry name in the archive (`binaries/linux64/<id>.so`).
    pub entry: String,
    /// Highest `GLIBC_` version needed (`GLIBC_2.14`), or `none`.
    pub max_glibc: String,
    /// What was read.
    pub facts: ElfFacts,
    /// The rules it breaks (empty: all good).
    pub violations: Vec<Violation>,
}

/// The check of one `.fmu`.
#[derive(Clone, Debug)]
pub struct FmuReport {
    /// The archive's file name.
    pub fmu: String,
    /// The declared interfaces.
    pub interfaces: Interfaces,
    /// One per `.so` in the archive.
    pub binaries: Vec<BinaryReport>,
    /// One per `.dll` / `.dylib` in the archive.
    pub foreign: Vec<ForeignReport>,
}

/// The check of one Windows or macOS library inside an archive ([`foreign`]).
#[derive(Clone, Debug)]
pub struct ForeignReport {
    /// Entry name in the archive (`binaries/win64/<id>.dll`).
    pub entry: String,
    /// What was read.
    pub facts: foreign::ForeignFacts,
    /// The rules it breaks (empty: all good).
    pub violations: Vec<Violation>,
}

impl FmuReport {
    /// Every violation as one line: `<fmu> <entry>: [<rule>] <detail>`.
    pub fn failures(&self) -> Vec<String> {
        let elf = self.binaries.iter().map(|b| (&b.entry, &b.violations));
        let other = self.foreign.iter().map(|b| (&b.entry, &b.violations));
        elf.chain(other)
            .flat_map(|(entry, violations)| {
                violations
                    .iter()
                    .map(move |v| format!("{} {}: [{}] {}", self.fmu, entry, v.rule, v.detail))
            })
            .collect()
    }
}

impl fmt::Display for FmuReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let kinds: Vec<&str> = [
            (self.interfaces.co_simulation, "CS"),
            (self.interfaces.model_exchange, "ME"),
        ]
        .iter()
        .filter(|(on, _)| *on)
        .map(|(_, k)| *k)
        .collect();
        for b in &self.binaries {
            writeln!(
                f,
                "{} {} (FMI {} {}): max {}; NEEDED {}; {} exported symbols; {}",
                self.fmu,
                b.entry,
                self.interfaces.fmi_version,
                kinds.join("+"),
                b.max_glibc,
                b.facts.needed.join(" "),
                b.facts.exports.len(),
                if b.violations.is_empty() {
                    "ok".to_string()
                } else {
                    format!("{} VIOLATIONS", b.violations.len())
                }
            )?;
        }
        for b in &self.foreign {
            writeln!(
                f,
                "{} {}: {}; links {}; exported {}; min macOS {}; install name {}; {} signed \
                 arm64; {}",
                self.fmu,
                b.entry,
                b.facts.kinds.join("+"),
                b.facts
                    .libraries
                    .iter()
                    .cloned()
                    .collect::<Vec<_>>()
                    .join(" "),
                b.facts
                    .exports
                    .iter()
                    .map(|e| e.len().to_string())
                    .collect::<Vec<_>>()
                    .join("/"),
                if b.facts.min_os.is_empty() {
                    "-".to_string()
                } else {
                    b.facts.min_os.join("/")
                },
                if b.facts.install_names.is_empty() {
                    "-".to_string()
                } else {
                    b.facts.install_names.join("/")
                },
                b.facts.signed_slices,
                if b.violations.is_empty() {
                    "ok".to_string()
                } else {
                    format!("{} VIOLATIONS", b.violations.len())
                }
            )?;
        }
        Ok(())
    }
}

/// The bytes of the entry `name` of the archive `zip` (the file `fmu`, for the messages).
fn read_entry(
    zip: &mut zip::ZipArchive<std::fs::File>,
    fmu: &str,
    name: &str,
) -> Result<Vec<u8>, String> {
    let mut entry = zip
        .by_name(name)
        .map_err(|e| format!("{fmu}: entry {name}: {e}"))?;
    let mut bytes = Vec::new();
    entry
        .read_to_end(&mut bytes)
        .map_err(|e| format!("{fmu}: entry {name}: {e}"))?;
    Ok(bytes)
}

/// Reads one `.fmu` and checks every `.so` under `binaries/`.
pub fn check_fmu(path: &Path) -> Result<FmuReport, String> {
    let fmu = path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    );
    let file = std::fs::File::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("{fmu}: not a zip: {e}"))?;
    let xml = String::from_utf8(read_entry(&mut zip, &fmu, "modelDescription.xml")?)
        .map_err(|_| format!("{fmu}: modelDescription.xml is not UTF-8"))?;
    let interfaces = Interfaces::parse(&xml).map_err(|e| format!("{fmu}: {e}"))?;
    let expected = expected_exports(&interfaces).map_err(|e| format!("{fmu}: {e}"))?;

    let mut entries: Vec<String> = zip
        .file_names()
        .filter(|n| n.starts_with("binaries/") && n.ends_with(".so"))
        .map(str::to_string)
        .collect();
    entries.sort();
    if entries.is_empty() {
        return Err(format!("{fmu}: no binaries/*/*.so in the archive"));
    }
    let mut binaries = Vec::new();
    for entry in entries {
        let bytes = read_entry(&mut zip, &fmu, &entry)?;
        let facts = read_elf(&bytes).map_err(|e| format!("{fmu} {entry}: {e}"))?;
        let max_glibc = facts
            .glibc_versions
            .iter()
            .filter_map(|n| glibc_version(n).map(|v| (v, n)))
            .max()
            .map_or_else(|| "none".to_string(), |(_, n)| n.clone());
        let violations = violations(&facts, &expected);
        binaries.push(BinaryReport {
            entry,
            max_glibc,
            facts,
            violations,
        });
    }
    let mut others: Vec<String> = zip
        .file_names()
        .filter(|n| n.starts_with("binaries/") && (n.ends_with(".dll") || n.ends_with(".dylib")))
        .map(str::to_string)
        .collect();
    others.sort();
    let mut foreign = Vec::new();
    for entry in others {
        let bytes = read_entry(&mut zip, &fmu, &entry)?;
        let (facts, violations) = if entry.ends_with(".dll") {
            foreign::check_pe(&bytes, &expected)
        } else {
            foreign::check_macho(&bytes, &expected)
        };
        foreign.push(ForeignReport {
            entry,
            facts,
            violations,
        });
    }
    Ok(FmuReport {
        fmu,
        interfaces,
        binaries,
        foreign,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cs() -> Interfaces {
        Interfaces {
            fmi_version: "2.0".into(),
            co_simulation: true,
            model_exchange: false,
        }
    }

    fn good() -> ElfFacts {
        ElfFacts {
            glibc_versions: vec!["GLIBC_2.14".into(), "GLIBC_2.2.5".into()],
            needed: vec![
                "libc.so.6".into(),
                "libm.so.6".into(),
                "ld-linux-x86-64.so.2".into(),
            ],
            rpath: vec![],
            runpath: vec![],
            exports: expected_exports(&cs()).unwrap(),
        }
    }

    #[test]
    fn expected_sets_follow_the_declared_interfaces() {
        let n3 = FMI3_ALL.len();
        assert_eq!(n3, 75);
        assert_eq!(expected_exports(&cs()).unwrap().len(), 34 + n3);
        let both = Interfaces {
            model_exchange: true,
            ..cs()
        };
        assert_eq!(expected_exports(&both).unwrap().len(), 44 + n3);
        let me = Interfaces {
            co_simulation: false,
            ..both.clone()
        };
        let me_set = expected_exports(&me).unwrap();
        assert_eq!(me_set.len(), 35 + n3);
        assert!(me_set.contains("fmi2GetDerivatives") && !me_set.contains("fmi2DoStep"));
        // The FMI 3.0 archive of the same library: the same set.
        let three = Interfaces {
            fmi_version: "3.0".into(),
            ..both.clone()
        };
        assert_eq!(
            expected_exports(&three).unwrap(),
            expected_exports(&both).unwrap()
        );
        let four = Interfaces {
            fmi_version: "4.0".into(),
            ..both
        };
        assert!(expected_exports(&four).unwrap_err().contains("4.0"));
    }

    #[test]
    fn parses_interfaces() {
        let xml = r#"<?xml version="1.0"?><fmiModelDescription fmiVersion="2.0" modelName="x" guid="g">
            <ModelExchange modelIdentifier="x"/><CoSimulation modelIdentifier="x"/></fmiModelDescription>"#;
        let i = Interfaces::parse(xml).unwrap();
        assert!(i.co_simulation && i.model_exchange && i.fmi_version == "2.0");
        assert!(Interfaces::parse("<a/>").is_err());
    }

    #[test]
    fn a_good_library_passes() {
        assert_eq!(violations(&good(), &expected_exports(&cs()).unwrap()), []);
    }

    #[test]
    fn each_rule_names_the_offender() {
        let expected = expected_exports(&cs()).unwrap();
        let mut f = good();
        f.glibc_versions.push("GLIBC_2.35".into());
        f.needed.push("libstdc++.so.6".into());
        f.runpath.push("$ORIGIN".into());
        f.rpath.push("/opt/lib".into());
        f.exports.remove("fmi2DoStep");
        f.exports.insert("rust_eh_personality".into());
        let got = violations(&f, &expected);
        let lines: Vec<String> = got
            .iter()
            .map(|v| format!("[{}] {}", v.rule, v.detail))
            .collect();
        let has = |needle: &str| lines.iter().any(|l| l.contains(needle));
        assert!(has("[glibc] needs symbol version GLIBC_2.35"), "{lines:?}");
        assert!(has("[needed] DT_NEEDED libstdc++.so.6"), "{lines:?}");
        assert!(has("[runpath] has DT_RUNPATH \"$ORIGIN\""), "{lines:?}");
        assert!(has("[rpath] has DT_RPATH \"/opt/lib\""), "{lines:?}");
        assert!(has("[exports] exports rust_eh_personality"), "{lines:?}");
        assert!(has("[exports] does not export fmi2DoStep"), "{lines:?}");
        assert_eq!(got.len(), 6, "{lines:?}");
    }

    #[test]
    fn version_and_library_names() {
        assert_eq!(glibc_version("GLIBC_2.17"), Some((2, 17)));
        assert_eq!(glibc_version("GLIBC_2.2.5"), Some((2, 2)));
        assert_eq!(glibc_version("GLIBC_PRIVATE"), None);
        assert!((2, 2) < MAX_GLIBC && (2, 18) > MAX_GLIBC);
        assert!(needed_allowed("libgcc_s.so.1") && needed_allowed("ld-linux-x86-64.so.2"));
        assert!(!needed_allowed("libstdc++.so.6") && !needed_allowed("libcrypto.so.3"));
        assert!(!needed_allowed("libc"));
    }

    #[test]
    fn reads_a_real_elf_file() {
        // This test executable is a dynamically linked ELF file built against the host glibc.
        let me = std::fs::read(std::env::current_exe().unwrap()).unwrap();
        let facts = read_elf(&me).unwrap();
        assert!(
            facts.needed.iter().any(|n| n == "libc.so.6"),
            "{:?}",
            facts.needed
        );
        assert!(!facts.glibc_versions.is_empty());
        assert!(read_elf(b"not an elf file at all").is_err());
    }
}
