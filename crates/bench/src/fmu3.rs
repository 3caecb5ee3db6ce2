//! A minimal FMI 3.0 Co-Simulation master for the benchmark: unzips an FMI 3.0 `.fmu`,
//! `dlopen`s `binaries/x86_64-linux/<modelIdentifier>.so` and calls `fmi3DoStep`, as
//! [`crate::fmu`] does for FMI 2.0 (the FMI 3.0 archives hold the same library).

use std::ffi::{c_char, c_void, CString};
use std::path::Path;
use std::ptr;

use libloading::Library;

use crate::fmu::FmuError;

type Instance = *mut c_void;
type InstantiateCs = unsafe extern "C" fn(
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
    Option<unsafe extern "C" fn(*mut c_void, i32, *const c_char, *const c_char)>,
    *mut c_void,
) -> Instance;
type EnterInit = unsafe extern "C" fn(Instance, u8, f64, f64, u8, f64) -> i32;
type Simple = unsafe extern "C" fn(Instance) -> i32;
type DoStep =
    unsafe extern "C" fn(Instance, f64, f64, u8, *mut u8, *mut u8, *mut u8, *mut f64) -> i32;
type Free = unsafe extern "C" fn(Instance);

fn err(s: impl Into<String>) -> FmuError {
    FmuError(s.into())
}

/// One initialised FMI 3.0 Co-Simulation instance of an unzipped, loaded archive.
pub struct Fmu3Slave {
    instance: Instance,
    do_step: DoStep,
    free: Free,
    time: f64,
    h: f64,
    // Field order: the library is unloaded before the directory is removed.
    _library: Library,
    _dir: tempfile::TempDir,
}

/// The value of attribute `name` in `xml` (first occurrence).
fn attribute<'a>(xml: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let start = xml.find(&key)? + key.len();
    let len = xml[start..].find('"')?;
    Some(&xml[start..start + len])
}

impl Fmu3Slave {
    /// Loads `<dir>/fmi3/<model_identifier>.fmu`, instantiates it as Co-Simulation and
    /// initialises it with the default parameters, to be stepped by `h`.
    pub fn start(dir: &Path, model_identifier: &str, h: f64) -> Result<Self, FmuError> {
        let path = dir.join("fmi3").join(format!("{model_identifier}.fmu"));
        let file = std::fs::File::open(&path)
            .map_err(|e| err(format!("cannot open {}: {e}", path.display())))?;
        let mut archive =
            zip::ZipArchive::new(file).map_err(|e| err(format!("{}: {e}", path.display())))?;
        let tmp = tempfile::Builder::new()
            .prefix("seatvib-bench3-")
            .tempdir()
            .map_err(|e| err(format!("temporary directory: {e}")))?;
        archive
            .extract(tmp.path())
            .map_err(|e| err(format!("cannot unzip {}: {e}", path.display())))?;
        let xml = std::fs::read_to_string(tmp.path().join("modelDescription.xml"))
            .map_err(|e| err(format!("{}: {e}", path.display())))?;
        let token = attribute(&xml, "instantiationToken")
            .ok_or_else(|| err(format!("{}: no instantiationToken", path.display())))?;
        let binary = tmp
            .path()
            .join("binaries/x86_64-linux")
            .join(format!("{model_identifier}.so"));
        // SAFETY: an FMU binary is trusted code by the FMI contract.
        let library = unsafe { Library::new(&binary) }
            .map_err(|e| err(format!("cannot load {}: {e}", binary.display())))?;
        // SAFETY: the symbols have the fmi3Functions.h signatures declared above.
        unsafe {
            let get = |name: &str| -> Result<*const c_void, FmuError> {
                library
                    .get::<*const c_void>(name.as_bytes())
                    .map(|s| *s)
                    .map_err(|e| err(format!("{name}: {e}")))
            };
            let instantiate: InstantiateCs =
                std::mem::transmute(get("fmi3InstantiateCoSimulation")?);
            let enter: EnterInit = std::mem::transmute(get("fmi3EnterInitializationMode")?);
            let exit: Simple = std::mem::transmute(get("fmi3ExitInitializationMode")?);
            let do_step: DoStep = std::mem::transmute(get("fmi3DoStep")?);
            let free: Free = std::mem::transmute(get("fmi3FreeInstance")?);
            let name = CString::new("bench3").unwrap();
            let token = CString::new(token).map_err(|_| err("token contains a NUL"))?;
            let instance = instantiate(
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
                None,
                ptr::null_mut(),
            );
            if instance.is_null() {
                return Err(err(format!(
                    "{model_identifier}: fmi3InstantiateCoSimulation failed"
                )));
            }
            if enter(instance, 0, 0.0, 0.0, 0, 0.0) != 0 || exit(instance) != 0 {
                free(instance);
                return Err(err(format!(
                    "{model_identifier}: FMI 3.0 initialisation failed"
                )));
            }
            Ok(Fmu3Slave {
                instance,
                do_step,
                free,
                time: 0.0,
                h,
                _library: library,
                _dir: tmp,
            })
        }
    }

    /// `fmi3DoStep` from the current time by `h`; advances the time.
    pub fn do_step(&mut self) -> Result<(), FmuError> {
        let (mut event, mut term, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
        // SAFETY: a live instance; valid out-pointers.
        let s = unsafe {
            (self.do_step)(
                self.instance,
                self.time,
                self.h,
                1,
                &mut event,
                &mut term,
                &mut early,
                &mut last,
            )
        };
        if s != 0 {
            return Err(err(format!("fmi3DoStep returned {s}")));
        }
        self.time = last;
        Ok(())
    }
}

impl Drop for Fmu3Slave {
    fn drop(&mut self) {
        // SAFETY: the live instance, freed once.
        unsafe { (self.free)(self.instance) };
    }
}
