//! A minimal native FMI 2.0 Co-Simulation master over packaged `.fmu` archives.
//!
//! It does what a C master does and nothing more: unzips the archive to a temporary directory,
//! reads the GUID, the model identifier and the scalar variables from `modelDescription.xml`,
//! `dlopen`s `binaries/linux64/<modelIdentifier>.so` and calls the FMI functions through the
//! C function types declared here (independent of `seatvib-fmi`, as an importer would be).
//! The hot calls ([`Instance::set_real`], [`Instance::get_real`], [`Instance::do_step`]) are
//! one indirect call each plus a status check.

use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::fmt;
use std::path::{Path, PathBuf};
use std::ptr;

use libloading::Library;

/// `fmi2Component`.
pub type Component = *mut c_void;
/// `fmi2Status` (0 = OK, 1 = Warning, 2 = Discard, 3 = Error, 4 = Fatal).
pub type Status = c_int;

/// `fmi2OK`.
pub const OK: Status = 0;
/// `fmi2CoSimulation`.
const CO_SIMULATION: c_int = 1;
const MODEL_EXCHANGE: c_int = 0;

/// `fmi2CallbackLogger`: variadic in C; seatvib FMUs always call it with the format `"%s"`.
pub type Logger =
    unsafe extern "C" fn(*mut c_void, *const c_char, Status, *const c_char, *const c_char, ...);

/// `fmi2CallbackFunctions`.
#[repr(C)]
pub struct CallbackFunctions {
    /// `logger` (may be NULL: the seatvib FMUs then log nothing).
    pub logger: Option<Logger>,
    /// `allocateMemory` (unused: `canNotUseMemoryManagementFunctions`).
    pub allocate_memory: *const c_void,
    /// `freeMemory` (unused).
    pub free_memory: *const c_void,
    /// `stepFinished` (unused: synchronous steps).
    pub step_finished: *const c_void,
    /// `componentEnvironment`, passed back to the logger.
    pub component_environment: *mut c_void,
}

/// `fmi2Instantiate`.
pub type InstantiateFn = unsafe extern "C" fn(
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const CallbackFunctions,
    c_int,
    c_int,
) -> Component;
/// `fmi2FreeInstance`.
pub type FreeInstanceFn = unsafe extern "C" fn(Component);
/// `fmi2SetupExperiment`.
pub type SetupExperimentFn = unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> Status;
/// `fmi2EnterInitializationMode`, `fmi2ExitInitializationMode`, `fmi2Terminate`.
pub type ComponentFn = unsafe extern "C" fn(Component) -> Status;
/// `fmi2SetReal`.
pub type SetRealFn = unsafe extern "C" fn(Component, *const c_uint, usize, *const f64) -> Status;
/// `fmi2GetReal`.
pub type GetRealFn = unsafe extern "C" fn(Component, *const c_uint, usize, *mut f64) -> Status;
/// `fmi2SetInteger` and `fmi2SetBoolean` (both `int` arrays).
pub type SetIntFn = unsafe extern "C" fn(Component, *const c_uint, usize, *const c_int) -> Status;
/// `fmi2DoStep`.
pub type DoStepFn = unsafe extern "C" fn(Component, f64, f64, c_int) -> Status;

/// `fmi2SetContinuousStates`.
pub type SetStatesFn = unsafe extern "C" fn(Component, *const f64, usize) -> Status;
/// `fmi2GetDerivatives`.
pub type GetStateArrayFn = unsafe extern "C" fn(Component, *mut f64, usize) -> Status;
/// `fmi2NewDiscreteStates` (the event info as 6 ints, FMI 2.0's `fmi2EventInfo`).
pub type NewDiscreteStatesFn = unsafe extern "C" fn(Component, *mut EventInfo) -> Status;

/// FMI 2.0 `fmi2EventInfo`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct EventInfo {
    /// `newDiscreteStatesNeeded`.
    pub new_discrete_states_needed: c_int,
    /// `terminateSimulation`.
    pub terminate_simulation: c_int,
    /// `nominalsOfContinuousStatesChanged`.
    pub nominals_changed: c_int,
    /// `valuesOfContinuousStatesChanged`.
    pub values_changed: c_int,
    /// `nextEventTimeDefined`.
    pub next_event_time_defined: c_int,
    /// `nextEventTime`.
    pub next_event_time: f64,
}

/// The Model Exchange functions of a continuous-time loop (present when the binary exports
/// them).
#[derive(Clone, Copy)]
pub struct MeApi {
    /// `fmi2NewDiscreteStates`.
    pub new_discrete_states: NewDiscreteStatesFn,
    /// `fmi2EnterContinuousTimeMode`.
    pub enter_continuous_time_mode: ComponentFn,
    /// `fmi2SetContinuousStates`.
    pub set_continuous_states: SetStatesFn,
    /// `fmi2GetDerivatives`.
    pub get_derivatives: GetStateArrayFn,
}

/// The FMI functions the master calls, resolved once per loaded binary.
#[derive(Clone, Copy)]
pub struct Api {
    /// `fmi2Instantiate`.
    pub instantiate: InstantiateFn,
    /// `fmi2FreeInstance`.
    pub free_instance: FreeInstanceFn,
    /// `fmi2SetupExperiment`.
    pub setup_experiment: SetupExperimentFn,
    /// `fmi2EnterInitializationMode`.
    pub enter_initialization_mode: ComponentFn,
    /// `fmi2ExitInitializationMode`.
    pub exit_initialization_mode: ComponentFn,
    /// `fmi2Terminate`.
    pub terminate: ComponentFn,
    /// `fmi2SetReal`.
    pub set_real: SetRealFn,
    /// `fmi2GetReal`.
    pub get_real: GetRealFn,
    /// `fmi2SetInteger`.
    pub set_integer: SetIntFn,
    /// `fmi2SetBoolean`.
    pub set_boolean: SetIntFn,
    /// `fmi2DoStep`.
    pub do_step: DoStepFn,
    /// The Model Exchange functions, if the binary exports them.
    pub me: Option<MeApi>,
}

/// A failure of the master: a missing file, a bad archive, a refused call.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FmuError(pub String);

impl fmt::Display for FmuError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for FmuError {}

fn err(message: impl Into<String>) -> FmuError {
    FmuError(message.into())
}

/// The type of a scalar variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    /// `<Real>`.
    Real,
    /// `<Integer>`.
    Integer,
    /// `<Boolean>`.
    Boolean,
    /// `<Enumeration>`.
    Enumeration,
}

/// One `<ScalarVariable>` of `modelDescription.xml`.
#[derive(Clone, Debug, PartialEq)]
pub struct ScalarVariable {
    /// `name`.
    pub name: String,
    /// `valueReference`.
    pub vr: u32,
    /// `causality` ("parameter", "calculatedParameter", "input", "output", "local", ...).
    pub causality: String,
    /// The type element.
    pub var_type: VarType,
}

/// An unzipped, loaded FMU: the binary stays loaded while this lives.
pub struct Fmu {
    /// `modelIdentifier` of the CoSimulation element.
    pub model_identifier: String,
    /// `guid`.
    pub guid: String,
    /// The scalar variables in file order.
    pub variables: Vec<ScalarVariable>,
    /// The resolved functions.
    pub api: Api,
    resource_uri: CString,
    guid_c: CString,
    callbacks: Box<CallbackFunctions>,
    // Field order: the library is unloaded before the directory is removed.
    _library: Library,
    /// The unzip directory; `None` when kept for profiling (`SEATVIB_BENCH_KEEP_DIR`).
    _dir: Option<tempfile::TempDir>,
}

/// The value of attribute `name` in the start tag `tag` (no entity decoding: names and
/// identifiers of seatvib FMUs have none).
fn attribute<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let start = tag.find(&key)? + key.len();
    let len = tag[start..].find('"')?;
    Some(&tag[start..start + len])
}

/// The scalar variables, GUID and model identifier of a modelDescription.xml text.
pub fn parse_model_description(
    xml: &str,
) -> Result<(String, String, Vec<ScalarVariable>), FmuError> {
    let root_at = xml
        .find("<fmiModelDescription")
        .ok_or_else(|| err("no <fmiModelDescription> element"))?;
    let root = &xml[root_at..root_at + xml[root_at..].find('>').unwrap_or(0)];
    let guid = attribute(root, "guid").ok_or_else(|| err("no guid attribute"))?;
    let cs_at = xml
        .find("<CoSimulation")
        .ok_or_else(|| err("not a Co-Simulation FMU (no <CoSimulation>)"))?;
    let cs = &xml[cs_at..cs_at + xml[cs_at..].find('>').unwrap_or(0)];
    let id = attribute(cs, "modelIdentifier").ok_or_else(|| err("no modelIdentifier"))?;
    let mut variables = Vec::new();
    let mut rest = xml;
    while let Some(at) = rest.find("<ScalarVariable ") {
        rest = &rest[at..];
        let end = rest.find("</ScalarVariable>").unwrap_or(rest.len());
        let element = &rest[..end];
        let tag = &element[..element.find('>').unwrap_or(element.len())];
        let name = attribute(tag, "name").ok_or_else(|| err("a ScalarVariable has no name"))?;
        let vr = attribute(tag, "valueReference")
            .and_then(|v| v.parse().ok())
            .ok_or_else(|| err(format!("{name}: no valueReference")))?;
        let causality = attribute(tag, "causality").unwrap_or("local");
        let var_type = if element.contains("<Real") {
            VarType::Real
        } else if element.contains("<Integer") {
            VarType::Integer
        } else if element.contains("<Boolean") {
            VarType::Boolean
        } else if element.contains("<Enumeration") {
            VarType::Enumeration
        } else {
            return Err(err(format!("{name}: unsupported type")));
        };
        variables.push(ScalarVariable {
            name: name.to_string(),
            vr,
            causality: causality.to_string(),
            var_type,
        });
        rest = &rest[end..];
    }
    Ok((guid.to_string(), id.to_string(), variables))
}

unsafe extern "C" fn log_message(
    _env: *mut c_void,
    instance: *const c_char,
    status: Status,
    category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    let text = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            // SAFETY: the FMU passes NUL-terminated strings.
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    // seatvib FMUs log with the format "%s" and one string argument; print any other format
    // as it stands rather than guess its arguments.
    let body = if text(format) == "%s" {
        text(message)
    } else {
        text(format)
    };
    eprintln!(
        "[{}] status {status} {}: {body}",
        text(instance),
        text(category)
    );
}

fn callbacks() -> Box<CallbackFunctions> {
    // SAFETY: on x86-64 and aarch64 Linux a non-variadic function with these fixed arguments is
    // called correctly through the variadic pointer type, and seatvib FMUs always pass exactly
    // one argument after the format (stable Rust cannot define a C-variadic function).
    let logger = unsafe {
        std::mem::transmute::<
            unsafe extern "C" fn(
                *mut c_void,
                *const c_char,
                Status,
                *const c_char,
                *const c_char,
                *const c_char,
            ),
            Logger,
        >(log_message)
    };
    Box::new(CallbackFunctions {
        logger: Some(logger),
        allocate_memory: ptr::null(),
        free_memory: ptr::null(),
        step_finished: ptr::null(),
        component_environment: ptr::null_mut(),
    })
}

impl Fmu {
    /// Unzips and loads `path` (a `.fmu` archive).
    pub fn load(path: &Path) -> Result<Fmu, FmuError> {
        let file = std::fs::File::open(path)
            .map_err(|e| err(format!("cannot open {}: {e}", path.display())))?;
        let mut archive = zip::ZipArchive::new(file)
            .map_err(|e| err(format!("{} is not a zip archive: {e}", path.display())))?;
        let dir = tempfile::Builder::new()
            .prefix("seatvib-bench-")
            .tempdir()
            .map_err(|e| err(format!("cannot create a temporary directory: {e}")))?;
        archive
            .extract(dir.path())
            .map_err(|e| err(format!("cannot unzip {}: {e}", path.display())))?;
        let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml"))
            .map_err(|e| err(format!("{}: no modelDescription.xml: {e}", path.display())))?;
        let (guid, model_identifier, variables) = parse_model_description(&xml)?;
        let binary = dir
            .path()
            .join("binaries/linux64")
            .join(format!("{model_identifier}.so"));
        // SAFETY: loading a shared library runs its initialisers; an FMU binary is trusted
        // code by the FMI contract.
        let library = unsafe { Library::new(&binary) }
            .map_err(|e| err(format!("cannot load {}: {e}", binary.display())))?;
        let api = unsafe { resolve(&library) }?;
        let resource_uri = CString::new(format!("file://{}/resources", dir.path().display()))
            .map_err(|_| err("temporary path contains a NUL"))?;
        let guid_c = CString::new(guid.clone()).map_err(|_| err("GUID contains a NUL"))?;
        // A profiler resolves the FMU's symbols only while its binary exists: keep the
        // directory when asked to.
        let dir = if std::env::var_os("SEATVIB_BENCH_KEEP_DIR").is_some() {
            eprintln!("keeping {}", dir.keep().display());
            None
        } else {
            Some(dir)
        };
        Ok(Fmu {
            model_identifier,
            guid,
            variables,
            api,
            resource_uri,
            guid_c,
            callbacks: callbacks(),
            _library: library,
            _dir: dir,
        })
    }

    /// Loads `<dir>/<model_identifier>.fmu`.
    pub fn load_from(dir: &Path, model_identifier: &str) -> Result<Fmu, FmuError> {
        let path: PathBuf = dir.join(format!("{model_identifier}.fmu"));
        if !path.is_file() {
            return Err(err(format!(
                "{} is missing: run `bash scripts/build_fmus.sh` first",
                path.display()
            )));
        }
        Fmu::load(&path)
    }

    /// The variable called `name`.
    pub fn variable(&self, name: &str) -> Result<&ScalarVariable, FmuError> {
        self.variables
            .iter()
            .find(|v| v.name == name)
            .ok_or_else(|| err(format!("{}: no variable '{name}'", self.model_identifier)))
    }

    /// The value references of `names`, in order.
    pub fn vrs(&self, names: &[&str]) -> Result<Vec<u32>, FmuError> {
        names
            .iter()
            .map(|n| self.variable(n).map(|v| v.vr))
            .collect()
    }

    /// The names of the variables of causality `causality`, in file order.
    pub fn names_with_causality(&self, causality: &str) -> Vec<String> {
        self.variables
            .iter()
            .filter(|v| v.causality == causality)
            .map(|v| v.name.clone())
            .collect()
    }

    /// Instantiates (Co-Simulation, logging off, logger given), sets up the experiment from
    /// t = 0 without stop time, sets `params` (Reals) in initialization mode and leaves it.
    pub fn start(&self, name: &str, params: &[(&str, f64)]) -> Result<Instance<'_>, FmuError> {
        self.start_as(name, params, CO_SIMULATION)
    }

    /// As [`Fmu::start`], instantiated as Model Exchange and put into continuous-time mode
    /// (fmi2NewDiscreteStates, fmi2EnterContinuousTimeMode) at t = 0.
    pub fn start_me(&self, name: &str) -> Result<Instance<'_>, FmuError> {
        let me = self.api.me.ok_or_else(|| {
            err(format!(
                "{}: the binary exports no Model Exchange functions",
                self.model_identifier
            ))
        })?;
        let inst = self.start_as(name, &[], MODEL_EXCHANGE)?;
        let mut info = EventInfo::default();
        // SAFETY: live component, a valid event-info struct.
        inst.check("fmi2NewDiscreteStates", unsafe {
            (me.new_discrete_states)(inst.c, &mut info)
        })?;
        inst.check("fmi2EnterContinuousTimeMode", unsafe {
            (me.enter_continuous_time_mode)(inst.c)
        })?;
        Ok(inst)
    }

    fn start_as(
        &self,
        name: &str,
        params: &[(&str, f64)],
        kind: c_int,
    ) -> Result<Instance<'_>, FmuError> {
        let name_c = CString::new(name).map_err(|_| err("instance name contains a NUL"))?;
        // SAFETY: every string is NUL-terminated and outlives the call; the callbacks are
        // boxed in `self` and outlive every instance (which borrows `self`).
        let c = unsafe {
            (self.api.instantiate)(
                name_c.as_ptr(),
                kind,
                self.guid_c.as_ptr(),
                self.resource_uri.as_ptr(),
                &*self.callbacks,
                0,
                0,
            )
        };
        if c.is_null() {
            return Err(err(format!(
                "{}: fmi2Instantiate failed",
                self.model_identifier
            )));
        }
        let mut inst = Instance {
            fmu: self,
            c,
            time: 0.0,
        };
        inst.check("fmi2SetupExperiment", unsafe {
            (self.api.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0)
        })?;
        inst.check("fmi2EnterInitializationMode", unsafe {
            (self.api.enter_initialization_mode)(c)
        })?;
        for &(param, value) in params {
            let vr = self.variable(param)?.vr;
            inst.set_real(&[vr], &[value])?;
        }
        inst.check("fmi2ExitInitializationMode", unsafe {
            (self.api.exit_initialization_mode)(c)
        })?;
        inst.time = 0.0;
        Ok(inst)
    }
}

/// Resolves the FMI functions of a loaded binary.
///
/// # Safety
/// `library` must be an FMI 2.0 binary whose symbols have the C types of this module.
unsafe fn resolve(library: &Library) -> Result<Api, FmuError> {
    unsafe fn get<T: Copy>(library: &Library, name: &str) -> Result<T, FmuError> {
        // SAFETY: caller contract (the symbol has type T).
        unsafe { library.get::<T>(name.as_bytes()) }
            .map(|s| *s)
            .map_err(|e| err(format!("symbol {name} not found: {e}")))
    }
    unsafe {
        Ok(Api {
            instantiate: get(library, "fmi2Instantiate")?,
            free_instance: get(library, "fmi2FreeInstance")?,
            setup_experiment: get(library, "fmi2SetupExperiment")?,
            enter_initialization_mode: get(library, "fmi2EnterInitializationMode")?,
            exit_initialization_mode: get(library, "fmi2ExitInitializationMode")?,
            terminate: get(library, "fmi2Terminate")?,
            set_real: get(library, "fmi2SetReal")?,
            get_real: get(library, "fmi2GetReal")?,
            set_integer: get(library, "fmi2SetInteger")?,
            set_boolean: get(library, "fmi2SetBoolean")?,
            do_step: get(library, "fmi2DoStep")?,
            me: (|| {
                Ok::<_, FmuError>(MeApi {
                    new_discrete_states: get(library, "fmi2NewDiscreteStates")?,
                    enter_continuous_time_mode: get(library, "fmi2EnterContinuousTimeMode")?,
                    set_continuous_states: get(library, "fmi2SetContinuousStates")?,
                    get_derivatives: get(library, "fmi2GetDerivatives")?,
                })
            })()
            .ok(),
        })
    }
}

/// One initialised instance, stepping from its current time; freed on drop.
pub struct Instance<'a> {
    fmu: &'a Fmu,
    c: Component,
    /// The current communication time.
    pub time: f64,
}

impl Instance<'_> {
    #[cold]
    #[inline(never)]
    fn refused(&self, function: &str, status: Status) -> FmuError {
        err(format!(
            "{}: {function} returned status {status}",
            self.fmu.model_identifier
        ))
    }

    #[inline]
    fn check(&self, function: &str, status: Status) -> Result<(), FmuError> {
        if status == OK {
            Ok(())
        } else {
            Err(self.refused(function, status))
        }
    }

    /// The raw component pointer.
    pub fn component(&self) -> Component {
        self.c
    }

    /// The FMU this is an instance of.
    pub fn fmu(&self) -> &Fmu {
        self.fmu
    }

    /// `fmi2SetReal` of `values` (same length as `vrs`).
    #[inline]
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: live component; both arrays have vrs.len() elements.
        let s =
            unsafe { (self.fmu.api.set_real)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check("fmi2SetReal", s)
    }

    /// `fmi2SetInteger` (also for Enumerations).
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: as in set_real.
        let s =
            unsafe { (self.fmu.api.set_integer)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check("fmi2SetInteger", s)
    }

    /// `fmi2SetBoolean` (0 = false).
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: as in set_real.
        let s =
            unsafe { (self.fmu.api.set_boolean)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check("fmi2SetBoolean", s)
    }

    /// `fmi2GetReal` into `out` (same length as `vrs`).
    #[inline]
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), out.len());
        // SAFETY: live component; both arrays have vrs.len() elements.
        let s =
            unsafe { (self.fmu.api.get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check("fmi2GetReal", s)
    }

    /// `fmi2DoStep` from the current time by `h`; advances the time.
    #[inline]
    pub fn do_step(&mut self, h: f64) -> Result<(), FmuError> {
        // SAFETY: live component.
        let s = unsafe { (self.fmu.api.do_step)(self.c, self.time, h, 1) };
        self.check("fmi2DoStep", s)?;
        self.time += h;
        Ok(())
    }
}

impl Instance<'_> {
    /// `fmi2SetContinuousStates` (an instance of [`Fmu::start_me`]).
    #[inline]
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), FmuError> {
        let me = self
            .fmu
            .api
            .me
            .ok_or_else(|| err("no Model Exchange functions"))?;
        // SAFETY: live component; an array of x.len() elements.
        let s = unsafe { (me.set_continuous_states)(self.c, x.as_ptr(), x.len()) };
        self.check("fmi2SetContinuousStates", s)
    }

    /// `fmi2GetDerivatives` into `dx` (an instance of [`Fmu::start_me`]).
    #[inline]
    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<(), FmuError> {
        let me = self
            .fmu
            .api
            .me
            .ok_or_else(|| err("no Model Exchange functions"))?;
        // SAFETY: live component; an array of dx.len() elements.
        let s = unsafe { (me.get_derivatives)(self.c, dx.as_mut_ptr(), dx.len()) };
        self.check("fmi2GetDerivatives", s)
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: live component, freed exactly once.
        unsafe {
            (self.fmu.api.terminate)(self.c);
            (self.fmu.api.free_instance)(self.c);
        }
    }
}
