//! `cargo run -p plant-fmu --example package -- package --add-binary` (the package entry of
//! `seatvib_model_description::entry`, run in-process here on the plant): binaries of other platforms, built elsewhere, land in
//! `binaries/<platform>/<modelIdentifier>.<ext>` of the same archive, and nothing else changes
//! (the modelDescription.xml keeps its bytes). Unknown platforms and files that are not a
//! library of the platform are refused with a message.

use std::io::Read as _;
use std::path::{Path, PathBuf};

const ID: &str = "SeatedBody5DOF";

/// A minimal PE image header of the given machine (what the packager looks at).
fn pe(machine: u16) -> Vec<u8> {
    let mut b = vec![0u8; 0x200];
    b[..2].copy_from_slice(b"MZ");
    b[0x3c] = 0x80;
    b[0x80..0x84].copy_from_slice(b"PE\0\0");
    b[0x84..0x86].copy_from_slice(&machine.to_le_bytes());
    b
}

/// A minimal 64-bit Mach-O header.
fn macho64() -> Vec<u8> {
    let mut b = vec![0u8; 0x100];
    b[..4].copy_from_slice(&[0xcf, 0xfa, 0xed, 0xfe]);
    b
}

/// A stand-in for the FMU's library: a minimal 64-bit little-endian ELF shared-object header
/// (what the packager checks), written into `dir`.
fn elf_lib(dir: &Path) -> PathBuf {
    let path = dir.join("libstandin.so");
    if path.is_file() {
        return path;
    }
    let mut b = vec![0u8; 0x40];
    b[..4].copy_from_slice(b"\x7fELF");
    b[4] = 2; // ELFCLASS64
    b[5] = 1; // little-endian
    b[6] = 1; // EV_CURRENT
    b[16..18].copy_from_slice(&3u16.to_le_bytes()); // ET_DYN
    b[18..20].copy_from_slice(&62u16.to_le_bytes()); // EM_X86_64
    std::fs::write(&path, b).expect("write the stand-in library");
    path
}

/// The outcome of one `package` run: success, and the error message.
struct Run {
    ok: bool,
    stderr: String,
}

fn package(out: &Path, extra: &[String]) -> Run {
    let mut args = vec![
        "package".to_string(),
        "--lib".to_string(),
        elf_lib(out.parent().expect("out has a parent"))
            .display()
            .to_string(),
        "--out".to_string(),
        out.display().to_string(),
    ];
    args.extend_from_slice(extra);
    let fmu = seatvib_model_description::fmu!(plant_fmu);
    match seatvib_model_description::entry::run_at(&fmu, &args, Some(1767225600)) {
        Ok(()) => Run {
            ok: true,
            stderr: String::new(),
        },
        Err(e) => Run {
            ok: false,
            stderr: e,
        },
    }
}

/// (name, bytes) of every entry, in archive order.
fn entries(fmu: &Path) -> Vec<(String, Vec<u8>)> {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    (0..zip.len())
        .map(|i| {
            let mut f = zip.by_index(i).unwrap();
            let mut bytes = Vec::new();
            f.read_to_end(&mut bytes).unwrap();
            (f.name().to_string(), bytes)
        })
        .collect()
}

#[test]
fn other_platforms_go_into_their_folders_and_change_nothing_else() {
    let dir = tempfile::tempdir().unwrap();
    let plain = dir.path().join("plain");
    let multi = dir.path().join("multi");
    let win64 = dir.path().join("w64.dll");
    let win32 = dir.path().join("w32.dll");
    let mac = dir.path().join("m.dylib");
    std::fs::write(&win64, pe(0x8664)).unwrap();
    std::fs::write(&win32, pe(0x014c)).unwrap();
    std::fs::write(&mac, macho64()).unwrap();

    let out = package(&plain, &[]);
    assert!(out.ok, "{}", out.stderr);
    let args: Vec<String> = [("win64", &win64), ("darwin64", &mac), ("win32", &win32)]
        .iter()
        .flat_map(|(p, f)| ["--add-binary".to_string(), format!("{p}={}", f.display())])
        .collect();
    let out = package(&multi, &args);
    assert!(out.ok, "{}", out.stderr);

    let plain = entries(&plain.join(format!("{ID}.fmu")));
    let multi = entries(&multi.join(format!("{ID}.fmu")));
    let names: Vec<&str> = multi.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(
        names,
        [
            format!("binaries/darwin64/{ID}.dylib"),
            format!("binaries/linux64/{ID}.so"),
            format!("binaries/win32/{ID}.dll"),
            format!("binaries/win64/{ID}.dll"),
            "documentation/index.html".to_string(),
            "modelDescription.xml".to_string(),
        ],
        "entries (sorted by name)"
    );
    let get = |v: &[(String, Vec<u8>)], name: &str| {
        v.iter()
            .find(|(n, _)| n == name)
            .unwrap_or_else(|| panic!("{name} missing"))
            .1
            .clone()
    };
    assert_eq!(
        get(&multi, "modelDescription.xml"),
        get(&plain, "modelDescription.xml"),
        "modelDescription.xml must be byte-unchanged by --add-binary"
    );
    assert_eq!(get(&multi, &format!("binaries/win64/{ID}.dll")), pe(0x8664));
    assert_eq!(get(&multi, &format!("binaries/win32/{ID}.dll")), pe(0x014c));
    assert_eq!(
        get(&multi, &format!("binaries/darwin64/{ID}.dylib")),
        macho64()
    );
    assert_eq!(
        get(&multi, &format!("binaries/linux64/{ID}.so")),
        std::fs::read(elf_lib(dir.path())).unwrap()
    );
    // Everything the plain archive has is in the multi-platform one, unchanged.
    for (name, bytes) in &plain {
        assert_eq!(&get(&multi, name), bytes, "{name} changed");
    }
}

#[test]
fn refuses_unknown_platforms_and_wrong_files() {
    let dir = tempfile::tempdir().unwrap();
    let dll = dir.path().join("x.dll");
    std::fs::write(&dll, pe(0x8664)).unwrap();
    let text = dir.path().join("notes.txt");
    std::fs::write(&text, "not a library at all").unwrap();
    let elf = elf_lib(dir.path());
    let cases: [(String, &str); 5] = [
        (
            format!("win128={}", dll.display()),
            "unknown platform \"win128\"",
        ),
        (
            format!("linux64={}", elf.display()),
            "is the package's --lib",
        ),
        (
            format!("win64={}", text.display()),
            "not a PE, Mach-O or ELF binary",
        ),
        (
            format!("darwin64={}", dll.display()),
            "needs a Mach-O 64-bit library",
        ),
        (format!("win32={}", dll.display()), "the file is PE x86-64"),
    ];
    for (spec, message) in cases {
        let out = dir.path().join("out");
        let run = package(&out, &["--add-binary".to_string(), spec.clone()]);
        let stderr = &run.stderr;
        assert!(!run.ok, "{spec}: accepted");
        assert!(
            stderr.contains(message),
            "{spec}: message {stderr:?} lacks {message:?}"
        );
        assert!(
            !out.join(format!("{ID}.fmu")).exists(),
            "{spec}: an archive was written"
        );
    }
}
