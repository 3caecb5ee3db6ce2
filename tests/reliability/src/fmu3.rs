//! The FMI 3.0 archives (`build/fmus/fmi3/<ID>.fmu`) as the FMI 3.0 tests open them: unzipped
//! to a temporary directory, `modelDescription.xml` read, `binaries/x86_64-linux/<ID>.so`
//! `dlopen`ed; and fmi3InstantiateCoSimulation called as a plain master does (no logger, no
//! event mode, no intermediate variables). Each test resolves the symbols it calls itself.

use std::ffi::{c_char, c_void, CStr, CString};
use std::io::Read as _;
use std::path::{Path, PathBuf};
use std::ptr;

use libloading::Library;

/// An `fmi3Instance`.
pub type Instance = *mut c_void;

/// The signature of `fmi3InstantiateCoSimulation` (fmi3FunctionTypes.h; fmi3Boolean as u8, the
/// callbacks as pointers).
pub type InstantiateCoSimulation = unsafe extern "C" fn(
    *const c_char,
    *const c_char,
    *const c_char,
    u8,
    u8,
    u8,
    u8,
    *const u32,
    usize,
    *mut c_void,
    *mut c_void,
    *mut c_void,
) -> Instance;

/// The path of the built FMI 3.0 archive of `id`.
pub fn path(id: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join("build/fmus/fmi3")
        .join(format!("{id}.fmu"))
}

/// One unzipped FMI 3.0 archive with its library loaded. Panics on any failure: the callers are
/// tests.
pub struct Archive {
    /// The model identifier (the archive's file stem).
    pub id: String,
    /// The text of `modelDescription.xml`.
    pub xml: String,
    /// The `instantiationToken`.
    pub token: CString,
    /// The loaded library (declared before the directory, so it is unloaded first).
    pub lib: Library,
    _dir: tempfile::TempDir,
}

impl Archive {
    /// Unzips `path`, reads its modelDescription.xml and token, and loads its library.
    pub fn open(path: &Path) -> Archive {
        let id = path.file_stem().unwrap().to_string_lossy().into_owned();
        let file = std::fs::File::open(path)
            .unwrap_or_else(|e| panic!("{}: {e} (run scripts/build_fmus.sh)", path.display()));
        let dir = tempfile::tempdir().unwrap();
        zip::ZipArchive::new(file)
            .unwrap()
            .extract(dir.path())
            .unwrap();
        let mut xml = String::new();
        std::fs::File::open(dir.path().join("modelDescription.xml"))
            .unwrap()
            .read_to_string(&mut xml)
            .unwrap();
        let token = roxmltree::Document::parse(&xml)
            .unwrap()
            .root_element()
            .attribute("instantiationToken")
            .map(|t| CString::new(t).unwrap())
            .unwrap();
        let so = dir.path().join(format!("binaries/x86_64-linux/{id}.so"));
        // SAFETY: an FMU binary is trusted code by the FMI contract.
        let lib = unsafe { Library::new(&so) }.unwrap();
        Archive {
            id,
            xml,
            token,
            lib,
            _dir: dir,
        }
    }

    /// The symbol `name` of the library, as `T`; panics (naming the FMU) when it is missing.
    ///
    /// # Safety
    ///
    /// `T` must be the symbol's type (a function pointer of its C signature), and the value
    /// must not be used after the archive is dropped.
    pub unsafe fn symbol<T: Copy>(&self, name: &[u8]) -> T {
        // SAFETY: the caller's contract.
        unsafe {
            *self
                .lib
                .get::<T>(name)
                .unwrap_or_else(|e| panic!("{}: {e}", self.id))
        }
    }
}

/// Calls `instantiate` (the FMU's `fmi3InstantiateCoSimulation`) for an instance `name` with
/// `token`: no resource location, not visible, logging off, no event mode, no intermediate
/// variables, no callbacks. Returns what it returns (NULL when it refuses: the caller asserts).
pub fn instantiate_co_simulation(
    instantiate: InstantiateCoSimulation,
    name: &str,
    token: &CStr,
) -> Instance {
    let name = CString::new(name).unwrap();
    // SAFETY: valid strings for the duration of the call (the FMU copies the name); no
    // callbacks (a NULL logger is allowed); no intermediate variables.
    unsafe {
        instantiate(
            name.as_ptr(),
            token.as_ptr(),
            ptr::null(),
            0,
            0,
            0,
            0,
            ptr::null(),
            0,
            ptr::null_mut(),
            ptr::null_mut(),
            ptr::null_mut(),
        )
    }
}
