//! Loading a packaged FMU the way a master does, and a thin helper for well-behaved use.

use std::ffi::CString;
use std::os::raw::c_int;
use std::path::{Path, PathBuf};
use std::ptr;

use crate::ffi::*;
use crate::md::{ModelDescription, Ty};

/// The 44 function pointers of one loaded binary (Co-Simulation and Model Exchange).
#[allow(missing_docs)]
#[derive(Clone, Copy)]
pub struct Api {
    pub get_types_platform: GetStringFn,
    pub get_version: GetStringFn,
    pub set_debug_logging: SetDebugLoggingFn,
    pub instantiate: InstantiateFn,
    pub free_instance: FreeInstanceFn,
    pub setup_experiment: SetupExperimentFn,
    pub enter_initialization_mode: ComponentFn,
    pub exit_initialization_mode: ComponentFn,
    pub terminate: ComponentFn,
    pub reset: ComponentFn,
    pub get_real: GetRealFn,
    pub get_integer: GetIntFn,
    pub get_boolean: GetIntFn,
    pub get_string: GetStrFn,
    pub set_real: SetRealFn,
    pub set_integer: SetIntFn,
    pub set_boolean: SetIntFn,
    pub set_string: SetStrFn,
    pub get_fmu_state: StatePtrFn,
    pub set_fmu_state: SetStateFn,
    pub free_fmu_state: StatePtrFn,
    pub serialized_fmu_state_size: StateSizeFn,
    pub serialize_fmu_state: SerializeFn,
    pub de_serialize_fmu_state: DeserializeFn,
    pub get_directional_derivative: DirDerivFn,
    pub set_real_input_derivatives: SetInputDerivFn,
    pub get_real_output_derivatives: GetOutputDerivFn,
    pub do_step: DoStepFn,
    pub cancel_step: ComponentFn,
    pub get_status: GetStatusFn,
    pub get_real_status: GetRealStatusFn,
    pub get_integer_status: GetIntStatusFn,
    pub get_boolean_status: GetIntStatusFn,
    pub get_string_status: GetStrStatusFn,
    pub set_time: SetTimeFn,
    pub set_continuous_states: SetStatesFn,
    pub get_derivatives: GetVectorFn,
    pub get_event_indicators: GetVectorFn,
    pub get_continuous_states: GetVectorFn,
    pub get_nominals_of_continuous_states: GetVectorFn,
    pub enter_event_mode: ComponentFn,
    pub new_discrete_states: NewDiscreteStatesFn,
    pub enter_continuous_time_mode: ComponentFn,
    pub completed_integrator_step: CompletedStepFn,
}

/// A loaded FMU: its unpacked directory, description and binary.
pub struct Fmu {
    /// The `.fmu` archive.
    pub path: PathBuf,
    /// Parsed `modelDescription.xml`.
    pub md: ModelDescription,
    /// The functions.
    pub api: Api,
    /// `file://` URI of the unpacked `resources/` folder.
    pub resource_uri: String,
    _lib: libloading::Library,
    _dir: tempfile::TempDir,
}

/// The workspace's `build/fmus` (or `$SEATVIB_FMU_DIR`).
pub fn fmu_dir() -> PathBuf {
    if let Some(dir) = std::env::var_os("SEATVIB_FMU_DIR") {
        return PathBuf::from(dir);
    }
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    manifest
        .ancestors()
        .nth(2)
        .unwrap_or(manifest)
        .join("build/fmus")
}

/// Every `*.fmu` in `dir`, sorted by name.
pub fn discover(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let entries = std::fs::read_dir(dir).map_err(|e| {
        format!(
            "{}: {e} (run scripts/build_fmus.sh first: it packages build/fmus/*.fmu)",
            dir.display()
        )
    })?;
    let mut out: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "fmu") && p.is_file())
        .collect();
    out.sort();
    if out.is_empty() {
        return Err(format!(
            "no .fmu in {} (run scripts/build_fmus.sh first)",
            dir.display()
        ));
    }
    Ok(out)
}

macro_rules! sym {
    ($lib:expr, $name:literal) => {{
        // SAFETY: the symbol is declared with the FMI 2.0 signature of the same name.
        let s = unsafe { $lib.get(concat!($name, "\0").as_bytes()) }
            .map_err(|e| format!("missing symbol {}: {e}", $name))?;
        *s
    }};
}

impl Fmu {
    /// Unzips `path` to a temporary directory, parses the description and loads the binary.
    pub fn load(path: &Path) -> Result<Fmu, String> {
        let dir = tempfile::Builder::new()
            .prefix("seatvib-rel-")
            .tempdir()
            .map_err(|e| e.to_string())?;
        let file = std::fs::File::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("{}: {e}", path.display()))?;
        zip.extract(dir.path())
            .map_err(|e| format!("{}: {e}", path.display()))?;
        let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml"))
            .map_err(|e| format!("{}: modelDescription.xml: {e}", path.display()))?;
        let md = ModelDescription::parse(&xml).map_err(|e| format!("{}: {e}", path.display()))?;
        let so = dir
            .path()
            .join("binaries/linux64")
            .join(format!("{}.so", md.model_identifier));
        // SAFETY: loading an FMU binary runs its initialisers; the FMUs under test are ours.
        let lib = unsafe { libloading::Library::new(&so) }
            .map_err(|e| format!("{}: {e}", so.display()))?;
        let api = Api {
            get_types_platform: sym!(lib, "fmi2GetTypesPlatform"),
            get_version: sym!(lib, "fmi2GetVersion"),
            set_debug_logging: sym!(lib, "fmi2SetDebugLogging"),
            instantiate: sym!(lib, "fmi2Instantiate"),
            free_instance: sym!(lib, "fmi2FreeInstance"),
            setup_experiment: sym!(lib, "fmi2SetupExperiment"),
            enter_initialization_mode: sym!(lib, "fmi2EnterInitializationMode"),
            exit_initialization_mode: sym!(lib, "fmi2ExitInitializationMode"),
            terminate: sym!(lib, "fmi2Terminate"),
            reset: sym!(lib, "fmi2Reset"),
            get_real: sym!(lib, "fmi2GetReal"),
            get_integer: sym!(lib, "fmi2GetInteger"),
            get_boolean: sym!(lib, "fmi2GetBoolean"),
            get_string: sym!(lib, "fmi2GetString"),
            set_real: sym!(lib, "fmi2SetReal"),
            set_integer: sym!(lib, "fmi2SetInteger"),
            set_boolean: sym!(lib, "fmi2SetBoolean"),
            set_string: sym!(lib, "fmi2SetString"),
            get_fmu_state: sym!(lib, "fmi2GetFMUstate"),
            set_fmu_state: sym!(lib, "fmi2SetFMUstate"),
            free_fmu_state: sym!(lib, "fmi2FreeFMUstate"),
            serialized_fmu_state_size: sym!(lib, "fmi2SerializedFMUstateSize"),
            serialize_fmu_state: sym!(lib, "fmi2SerializeFMUstate"),
            de_serialize_fmu_state: sym!(lib, "fmi2DeSerializeFMUstate"),
            get_directional_derivative: sym!(lib, "fmi2GetDirectionalDerivative"),
            set_real_input_derivatives: sym!(lib, "fmi2SetRealInputDerivatives"),
            get_real_output_derivatives: sym!(lib, "fmi2GetRealOutputDerivatives"),
            do_step: sym!(lib, "fmi2DoStep"),
            cancel_step: sym!(lib, "fmi2CancelStep"),
            get_status: sym!(lib, "fmi2GetStatus"),
            get_real_status: sym!(lib, "fmi2GetRealStatus"),
            get_integer_status: sym!(lib, "fmi2GetIntegerStatus"),
            get_boolean_status: sym!(lib, "fmi2GetBooleanStatus"),
            get_string_status: sym!(lib, "fmi2GetStringStatus"),
            set_time: sym!(lib, "fmi2SetTime"),
            set_continuous_states: sym!(lib, "fmi2SetContinuousStates"),
            get_derivatives: sym!(lib, "fmi2GetDerivatives"),
            get_event_indicators: sym!(lib, "fmi2GetEventIndicators"),
            get_continuous_states: sym!(lib, "fmi2GetContinuousStates"),
            get_nominals_of_continuous_states: sym!(lib, "fmi2GetNominalsOfContinuousStates"),
            enter_event_mode: sym!(lib, "fmi2EnterEventMode"),
            new_discrete_states: sym!(lib, "fmi2NewDiscreteStates"),
            enter_continuous_time_mode: sym!(lib, "fmi2EnterContinuousTimeMode"),
            completed_integrator_step: sym!(lib, "fmi2CompletedIntegratorStep"),
        };
        let resource_uri = format!("file://{}/resources", dir.path().display());
        Ok(Fmu {
            path: path.to_path_buf(),
            md,
            api,
            resource_uri,
            _lib: lib,
            _dir: dir,
        })
    }

    /// Loads every `build/fmus/*.fmu`.
    pub fn load_all() -> Result<Vec<Fmu>, String> {
        discover(&fmu_dir())?.iter().map(|p| Fmu::load(p)).collect()
    }

    /// The model identifier.
    pub fn id(&self) -> &str {
        &self.md.model_identifier
    }

    /// Instantiates as Co-Simulation with the capturing logger (logging off) and environment
    /// `env`; `None` if the FMU returned NULL.
    pub fn instantiate(&self, name: &str, env: usize) -> Option<Instance<'_>> {
        self.instantiate_as(CO_SIMULATION, name, env)
    }

    /// As [`Fmu::instantiate`], for `kind` (`CO_SIMULATION` or `MODEL_EXCHANGE`).
    pub fn instantiate_as(&self, kind: c_int, name: &str, env: usize) -> Option<Instance<'_>> {
        let name = CString::new(name).ok()?;
        let guid = CString::new(self.md.guid.as_str()).ok()?;
        let res = CString::new(self.resource_uri.as_str()).ok()?;
        let cb = crate::logger::callbacks(env);
        // SAFETY: valid NUL-terminated strings and callbacks that outlive the call.
        let c = unsafe {
            (self.api.instantiate)(name.as_ptr(), kind, guid.as_ptr(), res.as_ptr(), &cb, 0, 0)
        };
        (!c.is_null()).then_some(Instance { fmu: self, c })
    }
}

/// A live instance, freed on drop (for the well-behaved integration tests).
pub struct Instance<'a> {
    /// The FMU.
    pub fmu: &'a Fmu,
    /// The component.
    pub c: Component,
}

// SAFETY: the FMUs keep all state in the instance (no globals); an Instance is used by one
// thread at a time.
unsafe impl Send for Instance<'_> {}

impl Instance<'_> {
    /// `fmi2SetupExperiment(start, no stop)`, enter and exit initialisation mode.
    pub fn initialize(&mut self, start: f64) -> Result<(), String> {
        let api = &self.fmu.api;
        // SAFETY: live component.
        unsafe {
            check(
                "setupExperiment",
                (api.setup_experiment)(self.c, 0, 0.0, start, 0, 0.0),
            )?;
            check("enter", (api.enter_initialization_mode)(self.c))?;
            check("exit", (api.exit_initialization_mode)(self.c))
        }
    }

    /// Sets a variable by name (Real, Integer/Enumeration or Boolean).
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), String> {
        let v = self
            .fmu
            .md
            .by_name(name)
            .ok_or(format!("no variable {name}"))?;
        let vr = [v.vr];
        let api = &self.fmu.api;
        // SAFETY: arrays of length 1.
        let status = unsafe {
            match v.ty.access() {
                Ty::Real => (api.set_real)(self.c, vr.as_ptr(), 1, &value),
                Ty::Integer => (api.set_integer)(self.c, vr.as_ptr(), 1, &(value as c_int)),
                Ty::Boolean => {
                    (api.set_boolean)(self.c, vr.as_ptr(), 1, &c_int::from(value != 0.0))
                }
                _ => return Err(format!("{name}: unsupported type")),
            }
        };
        check(name, status)
    }

    /// Reads Real variables by value reference.
    pub fn get_reals(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        // SAFETY: `out` has `vrs.len()` elements.
        check("getReal", unsafe {
            (self.fmu.api.get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        })
    }

    /// Sets Real variables by value reference.
    pub fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        // SAFETY: `values` has `vrs.len()` elements.
        check("setReal", unsafe {
            (self.fmu.api.set_real)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr())
        })
    }

    /// `fmi2DoStep(t, h, fmi2True)`.
    pub fn step(&mut self, t: f64, h: f64) -> Result<(), String> {
        // SAFETY: live component.
        check("doStep", unsafe { (self.fmu.api.do_step)(self.c, t, h, 1) })
    }

    /// Gets, serializes and frees the current FMU state.
    pub fn serialized_state(&mut self) -> Result<Vec<u8>, String> {
        let api = &self.fmu.api;
        let mut s: FmuState = ptr::null_mut();
        // SAFETY: live component; the state is freed before returning.
        unsafe {
            check("getFMUstate", (api.get_fmu_state)(self.c, &mut s))?;
            let mut size = 0usize;
            let r = check(
                "serializedFMUstateSize",
                (api.serialized_fmu_state_size)(self.c, s, &mut size),
            );
            let mut bytes = vec![0u8; size];
            let r = r.and_then(|_| {
                check(
                    "serializeFMUstate",
                    (api.serialize_fmu_state)(self.c, s, bytes.as_mut_ptr().cast(), size),
                )
            });
            check("freeFMUstate", (api.free_fmu_state)(self.c, &mut s))?;
            r.map(|_| bytes)
        }
    }

    /// `fmi2DeSerializeFMUstate`; on success frees the new state again. Returns the status.
    pub fn try_deserialize(&mut self, bytes: &[u8]) -> Status {
        let api = &self.fmu.api;
        let mut s: FmuState = ptr::null_mut();
        // SAFETY: `bytes` is valid for its length (NULL when empty is allowed by the layer).
        unsafe {
            let p = if bytes.is_empty() {
                ptr::null()
            } else {
                bytes.as_ptr().cast()
            };
            let status = (api.de_serialize_fmu_state)(self.c, p, bytes.len(), &mut s);
            if !s.is_null() {
                (api.free_fmu_state)(self.c, &mut s);
            }
            status
        }
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: the component is live and not used afterwards.
        unsafe { (self.fmu.api.free_instance)(self.c) };
    }
}

fn check(what: &str, status: Status) -> Result<(), String> {
    if status == OK {
        Ok(())
    } else {
        let log: Vec<String> = crate::logger::take()
            .into_iter()
            .map(|r| r.message)
            .collect();
        Err(format!(
            "{what}: {} ({})",
            status_name(status),
            log.join("; ")
        ))
    }
}
