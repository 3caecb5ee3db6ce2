//! The checks of the Windows DLLs and the macOS dylibs in an archive (`binaries/win64`,
//! `x86_64-windows`, `darwin64`, `x86_64-darwin`, `aarch64-darwin`), beside the ELF check:
//!
//! - **PE**: an x86-64 DLL importing only Windows system DLLs ([`ALLOWED_PE_IMPORTS`], plus the
//!   `api-ms-win-*` API sets), exporting exactly the FMI functions of the declared interfaces;
//! - **Mach-O** (every slice of a universal file): links only `/usr/lib/libSystem.B.dylib`,
//!   exports (the dyld export trie, what `dlsym` finds) exactly the FMI functions, an install
//!   name without `@rpath` or a directory, a minimum macOS no newer than [`MAX_MACOS_ARM64`] /
//!   [`MAX_MACOS_X86_64`], and on arm64 a code signature whose CodeDirectory page hashes match
//!   the bytes (arm64 macOS refuses to map unsigned or altered code);
//! - **paths**: no path of the build machine ([`build_paths`]) anywhere in the bytes.

use std::collections::BTreeSet;

use object::macho;
use object::read::macho::{FatArch as _, MachHeader as _, MachOFatFile32};
use object::{Endianness, Object as _, ObjectSection as _};
use sha2::{Digest as _, Sha256};

use crate::Violation;

/// DLLs a shipped Windows library may import (compared case-insensitively): the kernel, the C
/// runtime every Windows has (msvcrt), and what Rust's standard library links.
pub const ALLOWED_PE_IMPORTS: &[&str] = &[
    "kernel32.dll",
    "ntdll.dll",
    "msvcrt.dll",
    "userenv.dll",
    "ws2_32.dll",
    "advapi32.dll",
    "bcrypt.dll",
    "bcryptprimitives.dll",
];

/// The one library a shipped macOS dylib may link.
pub const ALLOWED_MACHO_DYLIB: &str = "/usr/lib/libSystem.B.dylib";

/// The newest minimum macOS an arm64 slice may declare (Big Sur, the first on Apple Silicon).
pub const MAX_MACOS_ARM64: (u32, u32) = (11, 0);
/// The newest minimum macOS an x86_64 slice may declare (High Sierra).
pub const MAX_MACOS_X86_64: (u32, u32) = (10, 13);

/// What was read from one foreign binary (one line of the report).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ForeignFacts {
    /// `PE x86-64` or `Mach-O arm64` / `Mach-O x86_64` (one per slice, universal: both).
    pub kinds: Vec<String>,
    /// Imported DLLs (PE) or linked dylibs (Mach-O, every slice).
    pub libraries: BTreeSet<String>,
    /// Exported symbols of every slice (Mach-O without the leading underscore).
    pub exports: Vec<BTreeSet<String>>,
    /// Minimum macOS of each slice, `major.minor`.
    pub min_os: Vec<String>,
    /// Install name of each slice (`LC_ID_DYLIB`).
    pub install_names: Vec<String>,
    /// The arm64 slices whose code signature verified.
    pub signed_slices: usize,
}

/// Paths of this machine that must not appear in a shipped binary: the checkout, the cargo
/// home, the home folder.
pub fn build_paths() -> Vec<String> {
    let checkout = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
    let checkout = std::fs::canonicalize(checkout)
        .map(|p| p.display().to_string())
        .unwrap_or_else(|_| checkout.to_string());
    let home = std::env::var("HOME").unwrap_or_default();
    let cargo_home = std::env::var("CARGO_HOME").unwrap_or_else(|_| format!("{home}/.cargo"));
    let mut paths = vec![checkout, cargo_home];
    if home.len() > 1 {
        paths.push(format!("{home}/"));
    }
    paths
}

fn find_paths(bytes: &[u8], out: &mut Vec<Violation>) {
    for p in build_paths() {
        if !p.is_empty() && bytes.windows(p.len()).any(|w| w == p.as_bytes()) {
            out.push(Violation {
                rule: "path",
                detail: format!("contains the build path {p:?}"),
            });
        }
    }
}

fn exports_violations(
    exports: &BTreeSet<String>,
    expected: &BTreeSet<String>,
    what: &str,
    out: &mut Vec<Violation>,
) {
    let extra: Vec<&String> = exports.difference(expected).collect();
    if !extra.is_empty() {
        let shown: Vec<&str> = extra.iter().take(5).map(|s| s.as_str()).collect();
        out.push(Violation {
            rule: "exports",
            detail: format!(
                "{what} exports {} symbols that are not FMI functions of the declared \
                 interfaces (first: {})",
                extra.len(),
                shown.join(", ")
            ),
        });
    }
    for sym in expected.difference(exports) {
        out.push(Violation {
            rule: "exports",
            detail: format!("{what} does not export {sym}"),
        });
    }
}

/// Checks a Windows DLL: x86-64, system imports only, the exact export set, no build path.
pub fn check_pe(bytes: &[u8], expected: &BTreeSet<String>) -> (ForeignFacts, Vec<Violation>) {
    let mut facts = ForeignFacts::default();
    let mut out = Vec::new();
    let file = match object::read::pe::PeFile64::parse(bytes) {
        Ok(f) => f,
        Err(e) => {
            out.push(Violation {
                rule: "pe",
                detail: format!("not a 64-bit PE image: {e}"),
            });
            return (facts, out);
        }
    };
    if file.architecture() != object::Architecture::X86_64 {
        out.push(Violation {
            rule: "pe",
            detail: format!("machine {:?}, not x86-64", file.architecture()),
        });
    }
    facts.kinds.push("PE x86-64".into());
    match file.imports() {
        Ok(imports) => {
            for i in imports {
                match i {
                    Ok(i) => {
                        facts
                            .libraries
                            .insert(String::from_utf8_lossy(i.library()).into_owned());
                    }
                    Err(e) => out.push(Violation {
                        rule: "imports",
                        detail: format!("bad import entry: {e}"),
                    }),
                }
            }
        }
        Err(e) => out.push(Violation {
            rule: "imports",
            detail: format!("cannot read the import table: {e}"),
        }),
    }
    for lib in &facts.libraries {
        let lower = lib.to_ascii_lowercase();
        if !ALLOWED_PE_IMPORTS.contains(&lower.as_str()) && !lower.starts_with("api-ms-win-") {
            out.push(Violation {
                rule: "imports",
                detail: format!("imports {lib}, which is not a Windows system DLL"),
            });
        }
    }
    let exports: BTreeSet<String> = match file.exports() {
        Ok(e) => e
            .filter_map(Result::ok)
            .map(|x| match x.name().name() {
                Some(n) => String::from_utf8_lossy(n).into_owned(),
                None => format!("{:?}", x.name()),
            })
            .collect(),
        Err(e) => {
            out.push(Violation {
                rule: "exports",
                detail: format!("cannot read the export table: {e}"),
            });
            BTreeSet::new()
        }
    };
    exports_violations(&exports, expected, "the DLL", &mut out);
    facts.exports.push(exports);
    find_paths(bytes, &mut out);
    (facts, out)
}

/// Checks a Mach-O dylib, thin or universal: every slice as [`check_macho_slice`].
pub fn check_macho(bytes: &[u8], expected: &BTreeSet<String>) -> (ForeignFacts, Vec<Violation>) {
    let mut facts = ForeignFacts::default();
    let mut out = Vec::new();
    if bytes.starts_with(&[0xca, 0xfe, 0xba, 0xbe]) {
        match MachOFatFile32::parse(bytes) {
            Ok(fat) => {
                for arch in fat.arches() {
                    match arch.data(bytes) {
                        Ok(slice) => check_macho_slice(slice, expected, &mut facts, &mut out),
                        Err(e) => out.push(Violation {
                            rule: "macho",
                            detail: format!("universal file: bad slice: {e}"),
                        }),
                    }
                }
            }
            Err(e) => out.push(Violation {
                rule: "macho",
                detail: format!("bad universal header: {e}"),
            }),
        }
    } else {
        check_macho_slice(bytes, expected, &mut facts, &mut out);
    }
    find_paths(bytes, &mut out);
    (facts, out)
}

/// A Mach-O `xxxx.yy.zz` version as (major, minor).
fn unpack_version(v: macho::Version) -> (u32, u32) {
    (u32::from(v.major()), u32::from(v.minor()))
}

/// Checks one thin Mach-O dylib (see the module documentation).
pub fn check_macho_slice(
    bytes: &[u8],
    expected: &BTreeSet<String>,
    facts: &mut ForeignFacts,
    out: &mut Vec<Violation>,
) {
    let v = |rule, detail: String| Violation { rule, detail };
    let file = match object::read::macho::MachOFile64::<Endianness>::parse(bytes) {
        Ok(f) => f,
        Err(e) => {
            out.push(v("macho", format!("not a 64-bit Mach-O file: {e}")));
            return;
        }
    };
    let arm64 = match file.architecture() {
        object::Architecture::Aarch64 => true,
        object::Architecture::X86_64 => false,
        other => {
            out.push(v("macho", format!("architecture {other:?}")));
            return;
        }
    };
    let arch = if arm64 { "arm64" } else { "x86_64" };
    facts.kinds.push(format!("Mach-O {arch}"));
    let header = file.macho_header();
    let endian = file.endian();
    if header.filetype(endian) != macho::MH_DYLIB {
        out.push(v("macho", format!("{arch}: not a dylib (MH_DYLIB)")));
    }
    let mut min_os = None;
    let mut install_name = None;
    let mut signature = None;
    let mut commands = match header.load_commands(endian, bytes, 0) {
        Ok(c) => c,
        Err(e) => {
            out.push(v("macho", format!("{arch}: load commands: {e}")));
            return;
        }
    };
    while let Ok(Some(cmd)) = commands.next() {
        let dylib_name = |d: &macho::DylibCommand<Endianness>| {
            cmd.string(endian, d.dylib.name)
                .map(|s| String::from_utf8_lossy(s).into_owned())
                .unwrap_or_default()
        };
        match cmd.variant() {
            Ok(object::read::macho::LoadCommandVariant::Dylib(d)) => {
                facts.libraries.insert(dylib_name(d));
            }
            Ok(object::read::macho::LoadCommandVariant::IdDylib(d)) => {
                install_name = Some(dylib_name(d));
            }
            Ok(object::read::macho::LoadCommandVariant::BuildVersion(b, _)) => {
                min_os = Some(unpack_version(b.minos.get(endian)));
            }
            Ok(object::read::macho::LoadCommandVariant::VersionMin(m)) => {
                min_os = Some(unpack_version(m.version.get(endian)));
            }
            Ok(object::read::macho::LoadCommandVariant::LinkeditData(l))
                if cmd.cmd() == macho::LC_CODE_SIGNATURE =>
            {
                signature = Some((
                    l.dataoff.get(endian) as usize,
                    l.datasize.get(endian) as usize,
                ));
            }
            _ => {}
        }
    }
    for lib in &facts.libraries {
        if lib != ALLOWED_MACHO_DYLIB {
            out.push(v(
                "dylibs",
                format!("{arch}: links {lib}, not only {ALLOWED_MACHO_DYLIB}"),
            ));
        }
    }
    match &install_name {
        Some(n) if n.contains('@') || n.contains('/') => out.push(v(
            "install-name",
            format!("{arch}: install name {n:?} (wanted a bare <id>.dylib, no @rpath or folder)"),
        )),
        Some(n) => facts.install_names.push(n.clone()),
        None => out.push(v("install-name", format!("{arch}: no LC_ID_DYLIB"))),
    }
    let max = if arm64 {
        MAX_MACOS_ARM64
    } else {
        MAX_MACOS_X86_64
    };
    match min_os {
        Some(m) if m <= max => facts.min_os.push(format!("{}.{}", m.0, m.1)),
        Some(m) => out.push(v(
            "min-os",
            format!(
                "{arch}: minimum macOS {}.{} is newer than {}.{}",
                m.0, m.1, max.0, max.1
            ),
        )),
        None => out.push(v(
            "min-os",
            format!("{arch}: no LC_BUILD_VERSION / LC_VERSION_MIN"),
        )),
    }
    let exports: BTreeSet<String> = match file.exports() {
        Ok(e) => e
            .filter_map(Result::ok)
            .map(|x| {
                let n = match x.name().name() {
                    Some(n) => String::from_utf8_lossy(n).into_owned(),
                    None => format!("{:?}", x.name()),
                };
                n.strip_prefix('_').map_or(n.clone(), str::to_string)
            })
            .collect(),
        Err(e) => {
            out.push(v(
                "exports",
                format!("{arch}: cannot read the export trie: {e}"),
            ));
            BTreeSet::new()
        }
    };
    exports_violations(&exports, expected, arch, out);
    facts.exports.push(exports);
    // The text section must exist for a signature to cover anything.
    let has_text = file.section_by_name("__text").is_some_and(|s| s.size() > 0);
    match (arm64, signature) {
        (true, None) => out.push(v("signature", "arm64: no LC_CODE_SIGNATURE".into())),
        (_, Some((off, size))) => match verify_code_signature(bytes, off, size) {
            Ok(()) if has_text => {
                if arm64 {
                    facts.signed_slices += 1;
                }
            }
            Ok(()) => out.push(v("signature", format!("{arch}: no __text section"))),
            Err(e) => out.push(v("signature", format!("{arch}: {e}"))),
        },
        (false, None) => {}
    }
}

fn be32(b: &[u8], at: usize) -> Result<u32, String> {
    b.get(at..at + 4)
        .map(|x| u32::from_be_bytes([x[0], x[1], x[2], x[3]]))
        .ok_or_else(|| format!("code signature truncated at {at}"))
}

/// Verifies the code signature blob at `[off, off + size)`: a SuperBlob holding a SHA-256
/// CodeDirectory whose code slots hash every page of the file up to its code limit (the check
/// the macOS kernel makes when it maps the pages).
pub fn verify_code_signature(bytes: &[u8], off: usize, size: usize) -> Result<(), String> {
    const SUPERBLOB: u32 = 0xfade_0cc0;
    const CODEDIRECTORY: u32 = 0xfade_0c02;
    let blob = bytes
        .get(off..off + size)
        .ok_or("LC_CODE_SIGNATURE points outside the file")?;
    if be32(blob, 0)? != SUPERBLOB {
        return Err("the signature is not a SuperBlob".into());
    }
    let count = be32(blob, 8)? as usize;
    let mut cd = None;
    for i in 0..count {
        let (slot, at) = (be32(blob, 12 + 8 * i)?, be32(blob, 16 + 8 * i)? as usize);
        if slot == 0 && be32(blob, at)? == CODEDIRECTORY {
            cd = Some(at);
        }
    }
    let cd = cd.ok_or("no CodeDirectory in the signature")?;
    let d = &blob[cd..];
    let hash_offset = be32(d, 16)? as usize;
    let n_code_slots = be32(d, 28)? as usize;
    let code_limit = be32(d, 32)? as usize;
    let (hash_size, hash_type, page_shift) = (
        *d.get(36).ok_or("truncated")? as usize,
        *d.get(37).ok_or("truncated")?,
        *d.get(39).ok_or("truncated")?,
    );
    if hash_type != 2 || hash_size != 32 {
        return Err(format!(
            "CodeDirectory hash type {hash_type} (expected SHA-256)"
        ));
    }
    if code_limit > off || code_limit > bytes.len() {
        return Err("the code limit reaches into the signature".into());
    }
    let page = 1usize << page_shift;
    if n_code_slots != code_limit.div_ceil(page) {
        return Err(format!(
            "{n_code_slots} code slots for a code limit of {code_limit} bytes"
        ));
    }
    for i in 0..n_code_slots {
        let start = i * page;
        let end = (start + page).min(code_limit);
        let want = d
            .get(hash_offset + i * 32..hash_offset + (i + 1) * 32)
            .ok_or("code slot outside the CodeDirectory")?;
        if Sha256::digest(&bytes[start..end]).as_slice() != want {
            return Err(format!(
                "page {i} (bytes {start}..{end}) does not match its hash: the binary was \
                 changed after signing"
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn versions_unpack() {
        assert_eq!(unpack_version(macho::Version::new(11, 0, 0)), (11, 0));
        assert_eq!(unpack_version(macho::Version::new(10, 13, 6)), (10, 13));
    }

    #[test]
    fn a_truncated_signature_is_refused() {
        let bytes = vec![0u8; 64];
        assert!(verify_code_signature(&bytes, 32, 64).is_err());
        let mut sb = vec![0u8; 64];
        sb[32..36].copy_from_slice(&0xfade_0cc0u32.to_be_bytes());
        assert!(verify_code_signature(&sb, 32, 32).is_err());
    }

    /// `code` followed by a SuperBlob with one SHA-256 CodeDirectory over it (4 KiB pages), as
    /// a linker writes it; returns the file and the blob's (offset, size).
    fn signed(code: &[u8]) -> (Vec<u8>, usize, usize) {
        let pages: Vec<&[u8]> = code.chunks(4096).collect();
        let hash_offset = 44usize;
        let cd_len = hash_offset + 32 * pages.len();
        let mut cd = Vec::new();
        for v in [
            0xfade_0c02u32,
            cd_len as u32,
            0x20400,
            0x2,
            hash_offset as u32,
            0,
            0,
            pages.len() as u32,
            code.len() as u32,
        ] {
            cd.extend_from_slice(&v.to_be_bytes());
        }
        cd.extend_from_slice(&[32, 2, 0, 12, 0, 0, 0, 0]);
        for page in &pages {
            cd.extend_from_slice(Sha256::digest(page).as_slice());
        }
        let mut blob = Vec::new();
        for v in [0xfade_0cc0u32, (20 + cd.len()) as u32, 1, 0, 20] {
            blob.extend_from_slice(&v.to_be_bytes());
        }
        blob.extend_from_slice(&cd);
        let mut file = code.to_vec();
        let off = file.len();
        file.extend_from_slice(&blob);
        (file, off, blob.len())
    }

    #[test]
    fn a_valid_signature_verifies_and_an_edit_after_signing_is_caught() {
        let code: Vec<u8> = (0..10_000u32).map(|i| (i * 7 % 251) as u8).collect();
        let (mut file, off, size) = signed(&code);
        verify_code_signature(&file, off, size).unwrap();
        file[5000] ^= 1; // an edit after signing (page 1)
        let e = verify_code_signature(&file, off, size).unwrap_err();
        assert!(e.contains("page 1"), "{e}");
    }

    #[test]
    fn garbage_is_not_a_dll() {
        let expected = BTreeSet::new();
        let (_, v) = check_pe(b"MZ nothing", &expected);
        assert!(v.iter().any(|v| v.rule == "pe"));
        let (_, v) = check_macho(&[0xcf, 0xfa, 0xed, 0xfe, 0, 0], &expected);
        assert!(v.iter().any(|v| v.rule == "macho"));
    }
}
