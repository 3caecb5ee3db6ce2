//! The 26 model parameters: their table (name, default, unit, provenance), the [`Params`] value
//! type and its validation.

use std::fmt;

use nalgebra::SMatrix;

/// Smallest mass (kg) or inertia (kg m2) accepted by [`Params::validate`].
pub const MIN_INERTIA: f64 = 1e-3;

/// Number of model parameters (the length of [`PARAMETERS`] and of [`Params::to_array`]).
pub const N_PARAMS: usize = 26;

/// Where a default parameter value comes from (docs/model.md section 4), for the documentation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Origin {
    /// Taken directly from published data (e.g. a segment-mass fraction).
    Sourced,
    /// Computed from published anthropometry or from a sourced damping ratio.
    Derived,
    /// Chosen by the project without a source (e.g. an assumed damping ratio).
    Assumed,
    /// Adjusted so the model shows the usual seated-body resonances.
    Tuned,
    /// A physical constant (gravitational acceleration).
    Physical,
}

impl Origin {
    /// The lower-case word used in documentation tables: "sourced", "derived", ...
    pub fn label(self) -> &'static str {
        match self {
            Origin::Sourced => "sourced",
            Origin::Derived => "derived",
            Origin::Assumed => "assumed",
            Origin::Tuned => "tuned",
            Origin::Physical => "physical",
        }
    }
}

impl fmt::Display for Origin {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.label())
    }
}

/// Static description of one model parameter: one row of [`PARAMETERS`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamInfo {
    /// Parameter name as used in the FMU and in docs/model.md (e.g. "m1", "J1", "ktheta").
    pub name: &'static str,
    /// Default (start) value in SI units, equal to `reference.json`.
    pub default: f64,
    /// SI unit name ("kg", "kg.m2", "m", "N/m", "N.m/rad", "N.s/m", "N.m.s/rad", "m/s2"),
    /// `None` for the dimensionless viscera axis components.
    pub unit: Option<&'static str>,
    /// One-line human-readable description.
    pub description: &'static str,
    /// Provenance of the default value.
    pub origin: Origin,
}

const fn info(
    name: &'static str,
    default: f64,
    unit: Option<&'static str>,
    description: &'static str,
    origin: Origin,
) -> ParamInfo {
    ParamInfo {
        name,
        default,
        unit,
        description,
        origin,
    }
}

const KG: Option<&str> = Some("kg");
const KG_M2: Option<&str> = Some("kg.m2");
const M: Option<&str> = Some("m");
const N_PER_M: Option<&str> = Some("N/m");
const NM_PER_RAD: Option<&str> = Some("N.m/rad");
const NS_PER_M: Option<&str> = Some("N.s/m");
const NMS_PER_RAD: Option<&str> = Some("N.m.s/rad");

/// The parameter table, in the canonical order used by [`Params::from_array`] and
/// [`Params::to_array`]: m1 m2 m3 J1 J2 d1x d1z nx nz hx hz vx vz ex ez kx kz ktheta kh kv
/// cx cz ctheta ch cv g.
pub const PARAMETERS: [ParamInfo; N_PARAMS] = [
    info(
        "m1",
        45.05764875,
        KG,
        "Mass of body 1 (femur, pelvis, vertebra)",
        Origin::Derived,
    ),
    info(
        "m2",
        5.205,
        KG,
        "Mass of body 2 (head and neck)",
        Origin::Sourced,
    ),
    info(
        "m3",
        7.5,
        KG,
        "Mass of element 3 (viscera)",
        Origin::Assumed,
    ),
    info(
        "J1",
        2.2706212052457393,
        KG_M2,
        "Pitch inertia of body 1 about its centre of mass G1",
        Origin::Derived,
    ),
    info(
        "J2",
        0.02819428077999645,
        KG_M2,
        "Pitch inertia of body 2 about its centre of mass G2",
        Origin::Derived,
    ),
    info(
        "d1x",
        0.08131525880767079,
        M,
        "Forward offset of G1 from seat contact point P1 (body-1 axes)",
        Origin::Derived,
    ),
    info(
        "d1z",
        0.2961589454403122,
        M,
        "Upward offset of G1 from seat contact point P1 (body-1 axes)",
        Origin::Derived,
    ),
    info(
        "nx",
        0.02,
        M,
        "Forward offset of neck pivot N from P1 (body-1 axes)",
        Origin::Derived,
    ),
    info(
        "nz",
        0.6932999999999999,
        M,
        "Upward offset of neck pivot N from P1 (body-1 axes)",
        Origin::Derived,
    ),
    info(
        "hx",
        0.02,
        M,
        "Forward offset of head centre G2 from neck pivot N (head axes)",
        Origin::Derived,
    ),
    info(
        "hz",
        0.12140142000000001,
        M,
        "Upward offset of head centre G2 from neck pivot N (head axes)",
        Origin::Derived,
    ),
    info(
        "vx",
        0.06,
        M,
        "Forward offset of viscera equilibrium point V from P1 (body-1 axes)",
        Origin::Assumed,
    ),
    info(
        "vz",
        0.25,
        M,
        "Upward offset of viscera equilibrium point V from P1 (body-1 axes)",
        Origin::Assumed,
    ),
    info(
        "ex",
        0.0,
        None,
        "Forward component of the unit viscera sliding axis (body-1 axes)",
        Origin::Assumed,
    ),
    info(
        "ez",
        1.0,
        None,
        "Upward component of the unit viscera sliding axis (body-1 axes)",
        Origin::Assumed,
    ),
    info(
        "kx",
        5500.0,
        N_PER_M,
        "Fore-aft seat spring stiffness between seat point O and P1",
        Origin::Tuned,
    ),
    info(
        "kz",
        90400.0,
        N_PER_M,
        "Vertical seat spring stiffness between seat point O and P1",
        Origin::Tuned,
    ),
    info(
        "ktheta",
        737.0,
        NM_PER_RAD,
        "Rotational seat spring stiffness between seat and body 1",
        Origin::Tuned,
    ),
    info(
        "kh",
        33.0,
        NM_PER_RAD,
        "Rotational neck spring stiffness between body 1 and head",
        Origin::Tuned,
    ),
    info(
        "kv",
        17200.0,
        N_PER_M,
        "Viscera spring stiffness along the viscera axis",
        Origin::Tuned,
    ),
    info(
        "cx",
        340.0,
        NS_PER_M,
        "Fore-aft seat damping (from an assumed damping ratio)",
        Origin::Assumed,
    ),
    info(
        "cz",
        2170.0,
        NS_PER_M,
        "Vertical seat damping (from the sourced damping ratio 0.475)",
        Origin::Derived,
    ),
    info(
        "ctheta",
        43.5,
        NMS_PER_RAD,
        "Rotational seat damping (from an assumed damping ratio)",
        Origin::Assumed,
    ),
    info(
        "ch",
        1.02,
        NMS_PER_RAD,
        "Rotational neck damping (from an assumed damping ratio)",
        Origin::Assumed,
    ),
    info(
        "cv",
        251.0,
        NS_PER_M,
        "Viscera damping along the viscera axis (from an assumed damping ratio)",
        Origin::Assumed,
    ),
    info(
        "g",
        9.81,
        Some("m/s2"),
        "Gravitational acceleration",
        Origin::Physical,
    ),
];

/// Index of the parameter called `name` in [`PARAMETERS`] (exact, case-sensitive match).
pub fn parameter_index(name: &str) -> Option<usize> {
    PARAMETERS.iter().position(|p| p.name == name)
}

/// A complete parameter set of the 5-DOF model, SI units. Field names are the parameter names
/// in lower case (`j1`, `j2` for J1, J2); see [`PARAMETERS`] for meanings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Mass of body 1 (femur, pelvis, vertebra), kg.
    pub m1: f64,
    /// Mass of body 2 (head and neck), kg.
    pub m2: f64,
    /// Mass of element 3 (viscera), kg.
    pub m3: f64,
    /// Pitch inertia of body 1 about G1, kg m2.
    pub j1: f64,
    /// Pitch inertia of body 2 about G2, kg m2.
    pub j2: f64,
    /// Forward offset of G1 from P1 in body-1 axes, m.
    pub d1x: f64,
    /// Upward offset of G1 from P1 in body-1 axes, m.
    pub d1z: f64,
    /// Forward offset of neck pivot N from P1 in body-1 axes, m.
    pub nx: f64,
    /// Upward offset of neck pivot N from P1 in body-1 axes, m.
    pub nz: f64,
    /// Forward offset of G2 from N in head axes, m.
    pub hx: f64,
    /// Upward offset of G2 from N in head axes, m.
    pub hz: f64,
    /// Forward offset of viscera point V from P1 in body-1 axes, m.
    pub vx: f64,
    /// Upward offset of viscera point V from P1 in body-1 axes, m.
    pub vz: f64,
    /// Forward component of the unit viscera axis in body-1 axes (dimensionless).
    pub ex: f64,
    /// Upward component of the unit viscera axis in body-1 axes (dimensionless).
    pub ez: f64,
    /// Fore-aft seat stiffness, N/m.
    pub kx: f64,
    /// Vertical seat stiffness, N/m.
    pub kz: f64,
    /// Rotational seat stiffness, N m/rad.
    pub ktheta: f64,
    /// Rotational neck stiffness, N m/rad.
    pub kh: f64,
    /// Viscera stiffness, N/m.
    pub kv: f64,
    /// Fore-aft seat damping, N s/m.
    pub cx: f64,
    /// Vertical seat damping, N s/m.
    pub cz: f64,
    /// Rotational seat damping, N m s/rad.
    pub ctheta: f64,
    /// Rotational neck damping, N m s/rad.
    pub ch: f64,
    /// Viscera damping, N s/m.
    pub cv: f64,
    /// Gravitational acceleration, m/s2.
    pub g: f64,
}

/// Why a parameter set was refused by [`Params::validate`].
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    /// Name (as in [`PARAMETERS`]) of the parameter held responsible.
    pub parameter: &'static str,
    /// Full message: names the parameter, its value and the rule it breaks.
    pub message: String,
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for ParamError {}

fn refuse(parameter: &'static str, message: String) -> Result<(), ParamError> {
    Err(ParamError { parameter, message })
}

/// Tolerance on |(ex, ez)| - 1.
const AXIS_NORM_TOLERANCE: f64 = 1e-9;

impl Params {
    /// The default parameter set of docs/model.md section 4 (75 kg male), equal to `reference.json`.
    pub const DEFAULT: Params = Params {
        m1: PARAMETERS[0].default,
        m2: PARAMETERS[1].default,
        m3: PARAMETERS[2].default,
        j1: PARAMETERS[3].default,
        j2: PARAMETERS[4].default,
        d1x: PARAMETERS[5].default,
        d1z: PARAMETERS[6].default,
        nx: PARAMETERS[7].default,
        nz: PARAMETERS[8].default,
        hx: PARAMETERS[9].default,
        hz: PARAMETERS[10].default,
        vx: PARAMETERS[11].default,
        vz: PARAMETERS[12].default,
        ex: PARAMETERS[13].default,
        ez: PARAMETERS[14].default,
        kx: PARAMETERS[15].default,
        kz: PARAMETERS[16].default,
        ktheta: PARAMETERS[17].default,
        kh: PARAMETERS[18].default,
        kv: PARAMETERS[19].default,
        cx: PARAMETERS[20].default,
        cz: PARAMETERS[21].default,
        ctheta: PARAMETERS[22].default,
        ch: PARAMETERS[23].default,
        cv: PARAMETERS[24].default,
        g: PARAMETERS[25].default,
    };

    /// Builds a parameter set from values in [`PARAMETERS`] order. Does not validate.
    pub fn from_array(values: &[f64; N_PARAMS]) -> Params {
        let [m1, m2, m3, j1, j2, d1x, d1z, nx, nz, hx, hz, vx, vz, ex, ez, kx, kz, ktheta, kh, kv, cx, cz, ctheta, ch, cv, g] =
            *values;
        Params {
            m1,
            m2,
            m3,
            j1,
            j2,
            d1x,
            d1z,
            nx,
            nz,
            hx,
            hz,
            vx,
            vz,
            ex,
            ez,
            kx,
            kz,
            ktheta,
            kh,
            kv,
            cx,
            cz,
            ctheta,
            ch,
            cv,
            g,
        }
    }

    /// The values in [`PARAMETERS`] order.
    pub fn to_array(&self) -> [f64; N_PARAMS] {
        [
            self.m1,
            self.m2,
            self.m3,
            self.j1,
            self.j2,
            self.d1x,
            self.d1z,
            self.nx,
            self.nz,
            self.hx,
            self.hz,
            self.vx,
            self.vz,
            self.ex,
            self.ez,
            self.kx,
            self.kz,
            self.ktheta,
            self.kh,
            self.kv,
            self.cx,
            self.cz,
            self.ctheta,
            self.ch,
            self.cv,
            self.g,
        ]
    }

    /// Total mass m_t = m1 + m2 + m3, kg.
    pub fn total_mass(&self) -> f64 {
        self.m1 + self.m2 + self.m3
    }

    /// The mass the seat supports, kg: all of the model's masses, m1 + m2 + m3 (docs/model.md section
    /// 2: the vertical seat spring carries the preload m_t g; there is no backrest and no
    /// footrest, so nothing else carries any of the body). The same as [`Params::total_mass`].
    pub fn seated_mass(&self) -> f64 {
        self.total_mass()
    }

    /// The static load of the body on the seat at O at equilibrium, [Fx, Fz, My] in the
    /// plant's convention (X forward, Z up, pitch about +Y positive for a forward lean): the
    /// preloads of docs/model.md section 2 as the body applies them to the seat,
    /// `[0, -m_t g, g (m1 d1x + m2 (nx + hx) + m3 vx)]` (N, N, N m): the weight pushes the seat
    /// down (-Z) and, acting forward of P1, tips it forward (+My). Add these to the plant's
    /// dynamic seat loads (`seat_Fx`, `seat_Fz`, `seat_My`) for the absolute load.
    pub fn static_seat_loads(&self) -> [f64; 3] {
        let moment = self.m1 * self.d1x + self.m2 * (self.nx + self.hx) + self.m3 * self.vx;
        [0.0, -self.seated_mass() * self.g, self.g * moment]
    }

    /// First moment Sx = m1 d1z + m2 nz + m3 vz (kg m) (couples x1 with theta1).
    pub fn first_moment_x(&self) -> f64 {
        self.m1 * self.d1z + self.m2 * self.nz + self.m3 * self.vz
    }

    /// First moment Sz = -(m1 d1x + m2 nx + m3 vx) (kg m) (couples z1 with theta1).
    pub fn first_moment_z(&self) -> f64 {
        -(self.m1 * self.d1x + self.m2 * self.nx + self.m3 * self.vx)
    }

    /// Checks that the set describes a valid, open-loop stable model.
    ///
    /// Rules, in the order checked (the first broken one is reported):
    /// - every value finite;
    /// - masses m1 m2 m3, inertias J1 J2, springs kx kz ktheta kh kv and dampers
    ///   cx cz ctheta ch cv strictly positive (zero damping would leave a marginally stable
    ///   plant);
    /// - masses and inertias at least [`MIN_INERTIA`] (a plausibility floor);
    /// - g non-negative;
    /// - the viscera axis (ex, ez) a unit vector within 1e-9;
    /// - the inverted-pendulum conditions of docs/model.md section 3: `ktheta + kh > g Sx` and
    ///   `kh > g m2 hz`;
    /// - the mass matrix M and the stiffness matrix K = Ks + Kg positive definite (the latter
    ///   is the exact open-loop stability condition, given positive damping).
    pub fn validate(&self) -> Result<(), ParamError> {
        let values = self.to_array();
        for (info, &value) in PARAMETERS.iter().zip(values.iter()) {
            if !value.is_finite() {
                return refuse(
                    info.name,
                    format!("parameter {} = {value} is not a finite number", info.name),
                );
            }
        }
        let strictly_positive: [(&'static str, f64, &str); 15] = [
            ("m1", self.m1, "mass"),
            ("m2", self.m2, "mass"),
            ("m3", self.m3, "mass"),
            ("J1", self.j1, "inertia"),
            ("J2", self.j2, "inertia"),
            ("kx", self.kx, "spring stiffness"),
            ("kz", self.kz, "spring stiffness"),
            ("ktheta", self.ktheta, "spring stiffness"),
            ("kh", self.kh, "spring stiffness"),
            ("kv", self.kv, "spring stiffness"),
            ("cx", self.cx, "damping"),
            ("cz", self.cz, "damping"),
            ("ctheta", self.ctheta, "damping"),
            ("ch", self.ch, "damping"),
            ("cv", self.cv, "damping"),
        ];
        for (name, value, kind) in strictly_positive {
            if value <= 0.0 {
                return refuse(
                    name,
                    format!("parameter {name} = {value} must be > 0 (it is a {kind})"),
                );
            }
        }
        // Plausibility floor: lighter elements make the exact discretisation overflow at any
        // practical step size (a 1 g viscera on the default spring already rings at 660 Hz).
        for (name, value, kind) in &strictly_positive[..5] {
            if *value < MIN_INERTIA {
                return refuse(
                    name,
                    format!(
                        "parameter {name} = {value} is below {MIN_INERTIA:e} (a {kind} in SI \
                         units): not a seated body"
                    ),
                );
            }
        }
        if self.g < 0.0 {
            return refuse(
                "g",
                format!(
                    "parameter g = {} must be >= 0 (gravitational acceleration, pointing down)",
                    self.g
                ),
            );
        }
        let axis_norm = libm::hypot(self.ex, self.ez);
        if (axis_norm - 1.0).abs() > AXIS_NORM_TOLERANCE {
            return refuse(
                "ex",
                format!(
                    "parameters ex = {}, ez = {} must form a unit vector (the viscera axis): \
                     its norm is {axis_norm}, not 1 within {AXIS_NORM_TOLERANCE:e}",
                    self.ex, self.ez
                ),
            );
        }
        let g_sx = self.g * self.first_moment_x();
        if self.ktheta + self.kh <= g_sx {
            return refuse(
                "ktheta",
                format!(
                    "parameters ktheta = {} and kh = {}: ktheta + kh = {} must exceed \
                     g*Sx = g*(m1 d1z + m2 nz + m3 vz) = {g_sx}, otherwise the upper body tips \
                     over like an inverted pendulum on the seat (open loop unstable)",
                    self.ktheta,
                    self.kh,
                    self.ktheta + self.kh
                ),
            );
        }
        let g_m2_hz = self.g * self.m2 * self.hz;
        if self.kh <= g_m2_hz {
            return refuse(
                "kh",
                format!(
                    "parameter kh = {} must exceed g*m2*hz = {g_m2_hz}, otherwise the head tips \
                     over like an inverted pendulum on the neck (open loop unstable)",
                    self.kh
                ),
            );
        }
        if crate::linear::mass_matrix(self).cholesky().is_none() {
            return refuse(
                "J1",
                format!(
                    "the mass matrix M is not positive definite (Cholesky failed) for masses \
                     m1 = {}, m2 = {}, m3 = {}, inertias J1 = {}, J2 = {} and this geometry: \
                     the masses, inertias or offsets are inconsistent",
                    self.m1, self.m2, self.m3, self.j1, self.j2
                ),
            );
        }
        let k: SMatrix<f64, 5, 5> = crate::linear::stiffness_matrix(self);
        if k.cholesky().is_none() {
            return refuse(
                "ktheta",
                format!(
                    "the stiffness matrix K = Ks + Kg is not positive definite for ktheta = {}, \
                     kh = {}, kv = {} and g = {}: gravity overcomes the seat and neck springs \
                     together, the upper body tips over like an inverted pendulum (open loop \
                     unstable); increase ktheta or kh",
                    self.ktheta, self.kh, self.kv, self.g
                ),
            );
        }
        Ok(())
    }
}

impl Default for Params {
    fn default() -> Self {
        Params::DEFAULT
    }
}
