//! The units every seatvib FMU may use, with their SI base-unit exponents and display units.
//!
//! Rendered to `<UnitDefinitions>` (only the units a model's table uses).

/// A unit: name, SI base-unit exponents, display units.
#[derive(Debug, PartialEq)]
pub struct Unit {
    /// Unit name as used in a variable's `unit` attribute.
    pub name: &'static str,
    /// Exponents of kg, m, s, rad (the only base units seatvib needs).
    pub kg: i32,
    /// Exponent of m.
    pub m: i32,
    /// Exponent of s.
    pub s: i32,
    /// Exponent of rad.
    pub rad: i32,
    /// Display units as (name, factor): display value = factor * value.
    pub display: &'static [(&'static str, f64)],
}

const DEG: f64 = 57.295_779_513_082_32;
const PER_G: f64 = 1.0 / 9.80665;

/// All units known to the FMI layer.
pub const UNITS: &[Unit] = &[
    Unit {
        name: "kg",
        kg: 1,
        m: 0,
        s: 0,
        rad: 0,
        display: &[],
    },
    Unit {
        name: "kg.m2",
        kg: 1,
        m: 2,
        s: 0,
        rad: 0,
        display: &[],
    },
    Unit {
        name: "m",
        kg: 0,
        m: 1,
        s: 0,
        rad: 0,
        display: &[("mm", 1000.0)],
    },
    Unit {
        name: "rad",
        kg: 0,
        m: 0,
        s: 0,
        rad: 1,
        display: &[("deg", DEG), ("mrad", 1000.0)],
    },
    Unit {
        name: "m/s",
        kg: 0,
        m: 1,
        s: -1,
        rad: 0,
        display: &[("mm/s", 1000.0), ("km/h", 3.6)],
    },
    Unit {
        name: "rad/s",
        kg: 0,
        m: 0,
        s: -1,
        rad: 1,
        display: &[("deg/s", DEG)],
    },
    Unit {
        name: "m/s2",
        kg: 0,
        m: 1,
        s: -2,
        rad: 0,
        display: &[("g", PER_G)],
    },
    Unit {
        name: "rad/s2",
        kg: 0,
        m: 0,
        s: -2,
        rad: 1,
        display: &[("deg/s2", DEG)],
    },
    Unit {
        name: "N",
        kg: 1,
        m: 1,
        s: -2,
        rad: 0,
        display: &[("kN", 0.001)],
    },
    Unit {
        name: "N.m",
        kg: 1,
        m: 2,
        s: -2,
        rad: 0,
        display: &[],
    },
    Unit {
        name: "N/m",
        kg: 1,
        m: 0,
        s: -2,
        rad: 0,
        display: &[("N/mm", 0.001)],
    },
    Unit {
        name: "N/rad",
        kg: 1,
        m: 1,
        s: -2,
        rad: -1,
        display: &[],
    },
    Unit {
        name: "N.m/m",
        kg: 1,
        m: 1,
        s: -2,
        rad: 0,
        display: &[],
    },
    Unit {
        name: "N.m/rad",
        kg: 1,
        m: 2,
        s: -2,
        rad: -1,
        display: &[],
    },
    Unit {
        name: "N.s/m",
        kg: 1,
        m: 0,
        s: -1,
        rad: 0,
        display: &[],
    },
    Unit {
        name: "N.s/rad",
        kg: 1,
        m: 1,
        s: -1,
        rad: -1,
        display: &[],
    },
    Unit {
        name: "N.m.s/m",
        kg: 1,
        m: 1,
        s: -1,
        rad: 0,
        display: &[],
    },
    Unit {
        name: "N.m.s/rad",
        kg: 1,
        m: 2,
        s: -1,
        rad: -1,
        display: &[],
    },
    Unit {
        name: "s",
        kg: 0,
        m: 0,
        s: 1,
        rad: 0,
        display: &[("ms", 1000.0)],
    },
    Unit {
        name: "1/s",
        kg: 0,
        m: 0,
        s: -1,
        rad: 0,
        display: &[],
    },
    Unit {
        name: "Hz",
        kg: 0,
        m: 0,
        s: -1,
        rad: 0,
        display: &[],
    },
    Unit {
        name: "m3",
        kg: 0,
        m: 3,
        s: 0,
        rad: 0,
        display: &[],
    },
    Unit {
        name: "1/m",
        kg: 0,
        m: -1,
        s: 0,
        rad: 0,
        display: &[],
    },
];

/// Plausibility limit of an input in this unit: inputs are declared with
/// `min = -limit, max = limit`, so the setters refuse values the linear models cannot turn
/// into finite outputs (a seat displaced by 1e300 m). Far beyond any physical use.
pub fn input_limit(unit: &str) -> Option<f64> {
    match unit {
        "m" | "rad" => Some(1e3),
        "m/s" | "rad/s" => Some(1e4),
        "m/s2" | "rad/s2" => Some(1e6),
        "N" | "N.m" => Some(1e9),
        _ => None,
    }
}

/// Looks a unit up by name.
pub fn unit(name: &str) -> Option<&'static Unit> {
    UNITS.iter().find(|u| u.name == name)
}
