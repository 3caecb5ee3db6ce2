//! Assembles a `.fmu` archive: a zip (deflate, `/` separators, no top folder, entries sorted by
//! name, every entry stamped with one given time) holding `modelDescription.xml`,
//! `binaries/linux64/<modelIdentifier>.so`, optionally binaries of other platforms built
//! elsewhere (`binaries/<platform>/<modelIdentifier>.<dll|dylib|so>`, see [`AddedBinary`]) and
//! `documentation/index.html`. The same inputs give the same bytes.

use std::fs;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::time::{SystemTime, UNIX_EPOCH};

use seatvib_fmi::Description;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// The platform folder the shared library goes into (FMI 2.0: 64-bit Linux).
pub const PLATFORM: &str = "linux64";

/// Formats seconds since the Unix epoch as an FMI `generationDateAndTime`
/// (`YYYY-MM-DDThh:mm:ssZ`, UTC). Negative times clamp to the epoch.
pub fn date_time_from_unix(seconds: i64) -> String {
    let (y, mo, d, h, mi, s) = civil(seconds.max(0));
    format!("{y:04}-{mo:02}-{d:02}T{h:02}:{mi:02}:{s:02}Z")
}

/// UTC calendar fields of a Unix time (days-to-civil after H. Hinnant's algorithm).
fn civil(seconds: i64) -> (i64, u32, u32, u32, u32, u32) {
    let days = seconds.div_euclid(86_400);
    let secs = seconds.rem_euclid(86_400);
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let month = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    let year = yoe + era * 400 + i64::from(month <= 2);
    (
        year,
        month,
        day,
        (secs / 3600) as u32,
        (secs / 60 % 60) as u32,
        (secs % 60) as u32,
    )
}

/// The packaging time in Unix seconds: `SOURCE_DATE_EPOCH` when set (reproducible builds),
/// otherwise the current time.
pub fn packaging_time() -> Result<i64, String> {
    match std::env::var("SOURCE_DATE_EPOCH") {
        Ok(s) => s.trim().parse::<i64>().map_err(|_| {
            format!("SOURCE_DATE_EPOCH={s:?} is not a whole number of seconds since 1970")
        }),
        Err(_) => SystemTime::now()
            .duration_since(UNIX_EPOCH)
            .map(|d| d.as_secs() as i64)
            .map_err(|e| format!("system clock is before 1970: {e}")),
    }
}

/// Checks that `bytes` look like a 64-bit ELF shared object (what `cargo build` writes for a
/// `cdylib` on Linux).
fn check_shared_object(path: &Path, bytes: &[u8]) -> Result<(), String> {
    let is_elf = bytes.len() > 18 && bytes.starts_with(b"\x7fELF");
    if !is_elf {
        return Err(format!(
            "{} is not an ELF shared library (expected the lib<crate>.so that `cargo build \
             --release -p <fmu crate>` writes)",
            path.display()
        ));
    }
    if bytes[4] != 2 {
        return Err(format!(
            "{} is a 32-bit ELF file; linux64 needs 64-bit",
            path.display()
        ));
    }
    // e_type (little-endian, offset 16): 3 = ET_DYN (shared object).
    if bytes[5] == 1 && u16::from_le_bytes([bytes[16], bytes[17]]) != 3 {
        return Err(format!(
            "{} is an ELF file but not a shared object",
            path.display()
        ));
    }
    Ok(())
}

/// The FMI 2.0 platform folders `binaries/<platform>/` a binary built elsewhere may go into,
/// with the file extension of the binary there. linux64 is the `--lib` of the package itself.
pub const OTHER_PLATFORMS: &[(&str, &str)] =
    &[("win64", "dll"), ("win32", "dll"), ("darwin64", "dylib")];

/// The FMI 3.0 platform folders (`<architecture>-<operating system>`) a binary built elsewhere
/// may go into, with the file extension there. x86_64-linux is the `--lib` of the package.
pub const OTHER_PLATFORMS3: &[(&str, &str)] = &[
    ("x86_64-windows", "dll"),
    ("x86_64-darwin", "dylib"),
    ("aarch64-darwin", "dylib"),
];

/// A binary of another platform, built elsewhere, to add to the archive
/// (`cargo run -p <fmu crate> --example package -- package ... --add-binary <platform>=<path>`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AddedBinary {
    /// Platform folder: one of [`OTHER_PLATFORMS`] (FMI 2.0) or [`OTHER_PLATFORMS3`] (FMI 3.0).
    pub platform: String,
    /// The file to add (stored as `binaries/<platform>/<modelIdentifier>.<ext>`).
    pub path: PathBuf,
}

impl AddedBinary {
    /// Parses `<platform>=<path>`, refusing an unknown platform.
    pub fn parse(spec: &str) -> Result<Self, String> {
        let (platform, path) = spec.split_once('=').ok_or_else(|| {
            format!(
                "--add-binary {spec:?}: expected <platform>=<path>, e.g. win64=build/win64/X.dll"
            )
        })?;
        extension_of(platform)?;
        if path.is_empty() {
            return Err(format!("--add-binary {spec:?}: the path is empty"));
        }
        Ok(Self {
            platform: platform.to_string(),
            path: PathBuf::from(path),
        })
    }
}

/// The file extension of a binary in `binaries/<platform>/`, or a message naming the known
/// platforms.
fn extension_of(platform: &str) -> Result<&'static str, String> {
    if let Some((_, ext)) = OTHER_PLATFORMS3.iter().find(|(p, _)| *p == platform) {
        return Ok(ext);
    }
    if platform == PLATFORM || platform == PLATFORM3 {
        return Err(format!(
            "--add-binary {PLATFORM}: the {PLATFORM} binary is the package's --lib; \
             --add-binary takes another platform: {}",
            platform_names()
        ));
    }
    OTHER_PLATFORMS
        .iter()
        .find(|(p, _)| *p == platform)
        .map(|(_, ext)| *ext)
        .ok_or_else(|| {
            format!(
                "unknown platform {platform:?} for --add-binary; FMI 2.0 platform folders \
                 accepted: {}; FMI 3.0: {}",
                platform_names(),
                OTHER_PLATFORMS3
                    .iter()
                    .map(|(p, _)| *p)
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        })
}

fn platform_names() -> String {
    OTHER_PLATFORMS
        .iter()
        .map(|(p, _)| *p)
        .collect::<Vec<_>>()
        .join(", ")
}

/// Checks that `bytes` are a binary of `platform`: a PE image of the right machine (x86-64 for
/// win64, i386 for win32) or a 64-bit (or universal) Mach-O file for darwin64.
fn check_platform_binary(platform: &str, path: &Path, bytes: &[u8]) -> Result<(), String> {
    let kind = binary_kind(bytes);
    let want = match platform {
        "win64" | "x86_64-windows" => "PE x86-64",
        "win32" => "PE i386",
        "darwin64" | "x86_64-darwin" | "aarch64-darwin" => "Mach-O 64-bit",
        other => return Err(format!("unknown platform {other:?}")),
    };
    let ok = match platform {
        "darwin64" => kind == "Mach-O 64-bit" || kind == "Mach-O universal",
        _ => kind == want,
    };
    if ok {
        Ok(())
    } else {
        Err(format!(
            "--add-binary {platform}={}: the file is {kind}, but binaries/{platform}/ needs a {want} \
             library",
            path.display()
        ))
    }
}

/// What kind of binary `bytes` are, by their header (for messages and the platform check).
fn binary_kind(bytes: &[u8]) -> &'static str {
    let u16_at = |o: usize| {
        bytes
            .get(o..o + 2)
            .map(|b| u16::from_le_bytes([b[0], b[1]]))
    };
    let u32_at = |o: usize| {
        bytes
            .get(o..o + 4)
            .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    };
    if bytes.starts_with(b"\x7fELF") {
        return "an ELF file";
    }
    if bytes.starts_with(b"MZ") {
        let Some(pe) = u32_at(0x3c).map(|o| o as usize) else {
            return "a truncated MZ file";
        };
        if bytes.get(pe..pe + 4) != Some(b"PE\0\0") {
            return "an MZ file without a PE header";
        }
        return match u16_at(pe + 4) {
            Some(0x8664) => "PE x86-64",
            Some(0x014c) => "PE i386",
            Some(0xaa64) => "PE arm64",
            _ => "a PE file of another machine",
        };
    }
    match bytes.get(0..4) {
        Some([0xcf, 0xfa, 0xed, 0xfe]) => "Mach-O 64-bit",
        Some([0xce, 0xfa, 0xed, 0xfe]) => "Mach-O 32-bit",
        Some([0xca, 0xfe, 0xba, 0xbe]) => "Mach-O universal",
        _ => "not a PE, Mach-O or ELF binary",
    }
}

/// Writes `<out_dir>/<modelIdentifier>.fmu` and returns its path (no binaries of other
/// platforms: [`write_fmu_with`] with none).
pub fn write_fmu(
    desc: &Description,
    extra_html: &str,
    lib: &Path,
    out_dir: &Path,
    unix_time: i64,
) -> Result<PathBuf, String> {
    write_fmu_with(desc, extra_html, lib, &[], out_dir, unix_time)
}

/// Writes `<out_dir>/<modelIdentifier>.fmu` and returns its path.
///
/// `lib` is the shared library cargo built for the FMU crate (`target/release/lib<crate>.so`);
/// it is stored as `binaries/linux64/<modelIdentifier>.so`. `added` are binaries of other
/// platforms built elsewhere, each checked to be a library of its platform and stored as
/// `binaries/<platform>/<modelIdentifier>.<ext>`; they change nothing else (the
/// modelDescription.xml is the same bytes). `unix_time` stamps both the XML's
/// `generationDateAndTime` and the zip entries. The archive is written to a temporary file
/// beside the target and renamed, so a failed run never leaves a truncated `.fmu`.
pub fn write_fmu_with(
    desc: &Description,
    extra_html: &str,
    lib: &Path,
    added: &[AddedBinary],
    out_dir: &Path,
    unix_time: i64,
) -> Result<PathBuf, String> {
    let mut entries = common_entries(desc, extra_html, lib, unix_time, crate::render, PLATFORM)?;
    let id = desc.info.model_identifier;
    add_binaries(&mut entries, added, OTHER_PLATFORMS, id)?;
    write_archive(entries, id, out_dir, unix_time)
}

/// The entries both FMI versions' archives start with: the modelDescription.xml (`render`, with
/// `generationDateAndTime` from `unix_time`), the checked shared library `lib` as
/// `binaries/<platform>/<modelIdentifier>.so`, and the documentation.
fn common_entries(
    desc: &Description,
    extra_html: &str,
    lib: &Path,
    unix_time: i64,
    render: fn(&Description, &str) -> Result<String, String>,
    platform: &str,
) -> Result<Vec<(String, Vec<u8>, u32)>, String> {
    let date = date_time_from_unix(unix_time);
    let xml = render(desc, &date).map_err(|e| {
        format!(
            "invalid description of {}:\n{e}",
            desc.info.model_identifier
        )
    })?;
    let html = crate::documentation(desc, extra_html);
    let so = fs::read(lib).map_err(|e| format!("cannot read library {}: {e}", lib.display()))?;
    check_shared_object(lib, &so)?;
    let id = desc.info.model_identifier;
    Ok(vec![
        ("modelDescription.xml".into(), xml.into_bytes(), 0o644),
        (format!("binaries/{platform}/{id}.so"), so, 0o755),
        ("documentation/index.html".into(), html.into_bytes(), 0o644),
    ])
}

/// Appends each of `added` as `binaries/<platform>/<id>.<ext>`, refusing a platform folder not in
/// `platforms` (the other FMI version's folders), a binary of the wrong kind, or a platform
/// given twice.
fn add_binaries(
    entries: &mut Vec<(String, Vec<u8>, u32)>,
    added: &[AddedBinary],
    platforms: &[(&str, &str)],
    id: &str,
) -> Result<(), String> {
    for a in added {
        let Some(&(_, ext)) = platforms.iter().find(|(p, _)| *p == a.platform) else {
            return Err(format!(
                "--add-binary {}: not a platform folder of this FMI version (accepted: {})",
                a.platform,
                platforms
                    .iter()
                    .map(|(p, _)| *p)
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
        };
        let bytes = fs::read(&a.path).map_err(|e| {
            format!(
                "--add-binary {}={}: cannot read: {e}",
                a.platform,
                a.path.display()
            )
        })?;
        check_platform_binary(&a.platform, &a.path, &bytes)?;
        let name = format!("binaries/{}/{id}.{ext}", a.platform);
        if entries.iter().any(|(n, _, _)| *n == name) {
            return Err(format!("--add-binary {}: given twice", a.platform));
        }
        entries.push((name, bytes, 0o755));
    }
    Ok(())
}

/// The platform folder of the shared library in an FMI 3.0 archive (FMI 3.0 section 2.5.1.1:
/// `<architecture>-<operating system>`).
pub const PLATFORM3: &str = "x86_64-linux";

/// Writes the FMI 3.0 archive `<out_dir>/<modelIdentifier>.fmu` and returns its path: the FMI
/// 3.0 modelDescription.xml ([`crate::render3`]), the same shared library as the FMI 2.0
/// archive (it exports the fmi2 and the fmi3 functions) as
/// `binaries/x86_64-linux/<modelIdentifier>.so`, the documentation, and
/// `terminalsAndIcons/terminalsAndIcons.xml` when the FMU has a port ([`crate::terminals`]). Same stamping and
/// atomic write as [`write_fmu_with`].
pub fn write_fmu3(
    desc: &Description,
    extra_html: &str,
    lib: &Path,
    out_dir: &Path,
    unix_time: i64,
) -> Result<PathBuf, String> {
    write_fmu3_with(desc, extra_html, lib, &[], out_dir, unix_time)
}

/// [`write_fmu3`] plus binaries of other platforms built elsewhere ([`OTHER_PLATFORMS3`]),
/// each checked to be a library of its platform and stored as
/// `binaries/<platform>/<modelIdentifier>.<ext>`.
pub fn write_fmu3_with(
    desc: &Description,
    extra_html: &str,
    lib: &Path,
    added: &[AddedBinary],
    out_dir: &Path,
    unix_time: i64,
) -> Result<PathBuf, String> {
    let mut entries = common_entries(desc, extra_html, lib, unix_time, crate::render3, PLATFORM3)?;
    let id = desc.info.model_identifier;
    if let Some(terminals) = crate::render_terminals(desc) {
        entries.push((
            "terminalsAndIcons/terminalsAndIcons.xml".into(),
            terminals.into_bytes(),
            0o644,
        ));
    }
    add_binaries(&mut entries, added, OTHER_PLATFORMS3, id)?;
    write_archive(entries, id, out_dir, unix_time)
}

/// Zips `entries` (name, bytes, unix mode), sorted by name and stamped with `unix_time`, to
/// `<out_dir>/<id>.fmu` through a temporary file.
fn write_archive(
    mut entries: Vec<(String, Vec<u8>, u32)>,
    id: &str,
    out_dir: &Path,
    unix_time: i64,
) -> Result<PathBuf, String> {
    entries.sort_by(|a, b| a.0.cmp(&b.0));

    fs::create_dir_all(out_dir)
        .map_err(|e| format!("cannot create output folder {}: {e}", out_dir.display()))?;
    let target = out_dir.join(format!("{id}.fmu"));
    let tmp = out_dir.join(format!(".{id}.fmu.tmp"));

    let (y, mo, d, h, mi, s) = civil(unix_time.max(0));
    let stamp = DateTime::from_date_and_time(
        y.clamp(1980, 2107) as u16,
        mo as u8,
        d as u8,
        h as u8,
        mi as u8,
        s as u8,
    )
    .unwrap_or_default();
    let opts = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(stamp);

    let result = (|| -> Result<(), String> {
        let file =
            fs::File::create(&tmp).map_err(|e| format!("cannot create {}: {e}", tmp.display()))?;
        let mut zip = ZipWriter::new(file);
        for (name, bytes, mode) in entries {
            zip.start_file(name.as_str(), opts.unix_permissions(mode))
                .map_err(|e| format!("zip entry {name}: {e}"))?;
            zip.write_all(&bytes)
                .map_err(|e| format!("zip entry {name}: {e}"))?;
        }
        let file = zip
            .finish()
            .map_err(|e| format!("cannot finish {}: {e}", tmp.display()))?;
        file.sync_all()
            .map_err(|e| format!("cannot write {}: {e}", tmp.display()))?;
        fs::rename(&tmp, &target)
            .map_err(|e| format!("cannot move {} to {}: {e}", tmp.display(), target.display()))
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result.map(|()| target)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unix_to_date_time() {
        assert_eq!(date_time_from_unix(0), "1970-01-01T00:00:00Z");
        assert_eq!(date_time_from_unix(951_782_400), "2000-02-29T00:00:00Z");
        assert_eq!(date_time_from_unix(1_767_225_600), "2026-01-01T00:00:00Z");
        assert_eq!(date_time_from_unix(1_709_251_199), "2024-02-29T23:59:59Z");
        assert_eq!(date_time_from_unix(-5), "1970-01-01T00:00:00Z");
    }

    #[test]
    fn binary_kinds() {
        let mut pe = vec![0u8; 0x90];
        pe[..2].copy_from_slice(b"MZ");
        pe[0x3c] = 0x80;
        pe[0x80..0x84].copy_from_slice(b"PE\0\0");
        pe[0x84..0x86].copy_from_slice(&0x8664u16.to_le_bytes());
        assert_eq!(binary_kind(&pe), "PE x86-64");
        pe[0x84..0x86].copy_from_slice(&0x014cu16.to_le_bytes());
        assert_eq!(binary_kind(&pe), "PE i386");
        assert_eq!(
            binary_kind(&[0xcf, 0xfa, 0xed, 0xfe, 7, 0, 0, 1]),
            "Mach-O 64-bit"
        );
        assert_eq!(binary_kind(b"\x7fELF\x02\x01\x01"), "an ELF file");
        assert_eq!(binary_kind(b"MZ"), "a truncated MZ file");
        assert_eq!(binary_kind(b"hello"), "not a PE, Mach-O or ELF binary");
        assert!(check_platform_binary("win32", Path::new("x"), &pe).is_ok());
        assert!(check_platform_binary("win64", Path::new("x"), &pe).is_err());
    }

    #[test]
    fn parses_added_binaries() {
        let a = AddedBinary::parse("win64=some/dir/x=y.dll").unwrap();
        assert_eq!(a.platform, "win64");
        assert_eq!(a.path, PathBuf::from("some/dir/x=y.dll"));
        assert!(AddedBinary::parse("win128=x.dll")
            .unwrap_err()
            .contains("unknown platform \"win128\""));
        assert!(AddedBinary::parse("linux64=x.so").is_err());
        assert!(AddedBinary::parse("win64").is_err());
        assert!(AddedBinary::parse("win64=").is_err());
    }

    #[test]
    fn refuses_non_elf() {
        assert!(check_shared_object(Path::new("x"), b"#!/bin/sh\necho hello world").is_err());
    }
}
