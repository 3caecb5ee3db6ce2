//! The road: an ISO 8608 random profile, a sine, a half-cosine bump, or an external input.
//!
//! Conventions: heights in m, up positive. A wheel that reaches the start of the road at time 0
//! (the front wheel) sees [`Road::height`]`(t)`; a wheel a distance L behind sees
//! `height(t - L / speed)`. Before its start (t < 0) the road is flat at height 0, so a
//! vehicle at rest in its static equilibrium (all states 0) is consistent with the road at
//! t = 0.
//!
//! The ISO 8608 profile is a sum of cosines with deterministic amplitudes and random phases
//! and frequencies (the spectral representation of Shinozuka and Jan, 1972): the band
//! [n_min, n_max] is split into `lines_per_octave` log-spaced bins per octave; bin j gets one
//! line at a frequency drawn uniformly inside the bin, amplitude sqrt(2 * integral of Gd over
//! the bin) (so the line carries exactly the bin's variance) and a uniform random phase. The
//! lines are drawn once at construction from [`SplitMix64`] seeded with the `seed` parameter
//! (per bin, lowest first: frequency fraction, then phase), so a seed always gives the same
//! road; evaluating the road allocates nothing and costs one cosine per line.
//!
//! The cosines are the branch-free, vectorised ones of the `cosine` module, not libm's: the
//! lines are stored as structure of arrays (padded with zero lines to a multiple of 16) and
//! summed 16 at a time in independent partial sums (packed SSE2). The height is still a pure
//! function of the distance (no state carried between calls), within 1e-15 of the libm sum
//! relative to the sum of the amplitudes (measured 4e-16; tested to 1e-14), and about 3 times
//! faster (see the vehicle_step bench). Beyond |s| = 2^26 rad / max angular frequency
//! (3.8e6 m for the ISO band), the lines whose argument leaves the fast cosine's range use
//! libm's `cos`.

use std::f64::consts::PI;

use crate::cosine::{fast_cos, fast_cos_core, FAST_COS_MAX_ARG};
use crate::params::{finite, integer_in, non_negative, positive, ParamError, ParamKind, ParamSpec};
use crate::prng::SplitMix64;

/// ISO 8608 reference spatial frequency n0, cycles/m.
pub const ISO8608_N0: f64 = 0.1;
/// Lower end of the ISO 8608 spatial-frequency range, cycles/m (wavelength 91 m).
pub const ISO8608_N_MIN: f64 = 0.011;
/// Upper end of the ISO 8608 spatial-frequency range, cycles/m (wavelength 0.35 m).
pub const ISO8608_N_MAX: f64 = 2.83;
/// ISO 8608 Gd(n0) of class A, m3; each further class multiplies it by 4.
pub const ISO8608_GD_CLASS_A: f64 = 16e-6;
/// Largest number of profile lines a parameter set may ask for.
pub const MAX_PROFILE_LINES: usize = 20_000;

/// ISO 8608 displacement PSD with waviness 2: `Gd(n) = Gd(n0) (n / n0)^-2`, m3.
pub fn iso8608_psd(gd_n0: f64, n: f64) -> f64 {
    gd_n0 * (ISO8608_N0 / n).powi(2)
}

/// Variance (m2) of an ISO 8608 road in the band [n_lo, n_hi]: the integral of
/// [`iso8608_psd`], `Gd(n0) n0^2 (1/n_lo - 1/n_hi)`.
pub fn iso8608_band_variance(gd_n0: f64, n_lo: f64, n_hi: f64) -> f64 {
    gd_n0 * ISO8608_N0 * ISO8608_N0 * (1.0 / n_lo - 1.0 / n_hi)
}

/// Name of the road-mode enumeration type.
pub const ROAD_MODE_TYPE: &str = "RoadMode";
/// Items of [`ROAD_MODE_TYPE`] as (name, description), numbered from 1.
pub const ROAD_MODE_ITEMS: &[(&str, &str)] = &[
    (
        "iso8608",
        "ISO 8608 random road of class road_class at speed, seed, band n_min..n_max",
    ),
    (
        "sine",
        "road_z = sine_amplitude sin(2 pi sine_frequency t) from t = 0",
    ),
    (
        "bump",
        "half-cosine bump of bump_height and bump_length at bump_position (m of road)",
    ),
    ("external", "road height from the input road_z"),
];

/// Name of the road-class enumeration type.
pub const ROAD_CLASS_TYPE: &str = "RoadClass";
/// Items of [`ROAD_CLASS_TYPE`] as (name, description), numbered from 1.
pub const ROAD_CLASS_ITEMS: &[(&str, &str)] = &[
    ("A", "ISO 8608 class A, Gd(n0) = 16e-6 m3"),
    ("B", "ISO 8608 class B, Gd(n0) = 64e-6 m3"),
    ("C", "ISO 8608 class C, Gd(n0) = 256e-6 m3"),
    ("D", "ISO 8608 class D, Gd(n0) = 1024e-6 m3"),
    ("E", "ISO 8608 class E, Gd(n0) = 4096e-6 m3"),
    ("F", "ISO 8608 class F, Gd(n0) = 16384e-6 m3"),
    ("G", "ISO 8608 class G, Gd(n0) = 65536e-6 m3"),
    ("H", "ISO 8608 class H, Gd(n0) = 262144e-6 m3"),
];

/// Where the road height comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RoadMode {
    /// The ISO 8608 random profile.
    Iso8608,
    /// A temporal sine.
    Sine,
    /// A half-cosine bump.
    Bump,
    /// The FMU input(s).
    External,
}

impl RoadMode {
    /// The mode of enumeration item `item` (1 = iso8608 ... 4 = external).
    pub fn from_item(item: i64) -> Option<RoadMode> {
        match item {
            1 => Some(RoadMode::Iso8608),
            2 => Some(RoadMode::Sine),
            3 => Some(RoadMode::Bump),
            4 => Some(RoadMode::External),
            _ => None,
        }
    }

    /// The enumeration item number.
    pub fn item(self) -> i64 {
        match self {
            RoadMode::Iso8608 => 1,
            RoadMode::Sine => 2,
            RoadMode::Bump => 3,
            RoadMode::External => 4,
        }
    }
}

/// An ISO 8608 road class, A (best) to H (worst).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RoadClass {
    index: u8,
}

impl RoadClass {
    /// The class of enumeration item `item` (1 = A ... 8 = H).
    pub fn from_item(item: i64) -> Option<RoadClass> {
        (1..=8).contains(&item).then(|| RoadClass {
            index: (item - 1) as u8,
        })
    }

    /// The enumeration item number (1 = A ... 8 = H).
    pub fn item(self) -> i64 {
        i64::from(self.index) + 1
    }

    /// The class letter.
    pub fn letter(self) -> char {
        (b'A' + self.index) as char
    }

    /// Gd(n0) of the class (geometric mean of its range), m3: `16e-6 * 4^index`.
    pub fn gd_n0(self) -> f64 {
        ISO8608_GD_CLASS_A * 4f64.powi(i32::from(self.index))
    }
}

/// One cosine of the random profile: `amplitude cos(2 pi spatial_frequency s + phase)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProfileLine {
    /// Spatial frequency, cycles/m.
    pub spatial_frequency: f64,
    /// Amplitude, m.
    pub amplitude: f64,
    /// Phase, rad.
    pub phase: f64,
    /// `2 pi spatial_frequency`, rad/m (precomputed).
    angular_frequency: f64,
}

/// A random ISO 8608 road profile as a function of distance (see the module documentation).
#[derive(Clone, Debug, PartialEq)]
pub struct Iso8608Profile {
    lines: Vec<ProfileLine>,
    /// The lines as structure of arrays for the vectorised sum, padded to a multiple of
    /// [`SUM_LANES`] with zero lines (amplitude, frequency and phase 0: they add +0).
    amplitude: Box<[f64]>,
    angular_frequency: Box<[f64]>,
    phase: Box<[f64]>,
    /// Largest |s| (m) for which every line's argument is within [`FAST_COS_MAX_ARG`].
    fast_s_max: f64,
}

/// Independent partial sums of [`Iso8608Profile::height`] (8 SSE2 registers): enough
/// independent work to keep the floating-point pipes busy (16 measured 5 % faster than 8).
const SUM_LANES: usize = 16;

/// `sum_i amplitude_i cos(angular_frequency_i s + phase_i)` over slices of a length divisible by
/// [`SUM_LANES`], with the cosine `cos`: lane j sums lines j, j + SUM_LANES, ..., then the
/// lanes add in a fixed order, so the result does not depend on how the loop is vectorised.
#[inline(always)]
fn lane_sum(a: &[f64], w: &[f64], p: &[f64], s: f64, cos: impl Fn(f64) -> f64) -> f64 {
    let mut acc = [0.0; SUM_LANES];
    let chunks = a
        .chunks_exact(SUM_LANES)
        .zip(w.chunks_exact(SUM_LANES))
        .zip(p.chunks_exact(SUM_LANES));
    for ((a, w), p) in chunks {
        // Fixed-size arrays (no bounds checks) and a counted loop over the lanes with
        // independent iterations: LLVM vectorises it into packed SSE2 operations.
        let lanes = |v: &[f64]| -> [f64; SUM_LANES] { v.try_into().expect("SUM_LANES long") };
        let (a, w, p) = (lanes(a), lanes(w), lanes(p));
        #[allow(clippy::needless_range_loop)]
        for j in 0..SUM_LANES {
            acc[j] += a[j] * cos(w[j] * s + p[j]);
        }
    }
    // Pairwise, in a fixed order.
    let mut n = SUM_LANES;
    while n > 1 {
        n /= 2;
        for j in 0..n {
            acc[j] += acc[j + n];
        }
    }
    acc[0]
}

impl Iso8608Profile {
    /// Number of lines for `lines_per_octave` over [n_min, n_max] (at least 1).
    pub fn line_count(n_min: f64, n_max: f64, lines_per_octave: u32) -> usize {
        let octaves = libm::log2(n_max / n_min);
        (f64::from(lines_per_octave) * octaves).ceil().max(1.0) as usize
    }

    /// Draws the profile. The arguments must be valid (positive `gd_n0`, `0 < n_min < n_max`,
    /// `lines_per_octave >= 1`); [`Road::new`] checks them.
    pub fn new(gd_n0: f64, n_min: f64, n_max: f64, lines_per_octave: u32, seed: i32) -> Self {
        let count = Self::line_count(n_min, n_max, lines_per_octave);
        let ratio = n_max / n_min;
        let edge = |j: usize| {
            if j == count {
                n_max
            } else {
                n_min * libm::pow(ratio, j as f64 / count as f64)
            }
        };
        let mut rng = SplitMix64::from_i32(seed);
        let lines = (0..count)
            .map(|j| {
                let (lo, hi) = (edge(j), edge(j + 1));
                let spatial_frequency = lo + rng.next_f64() * (hi - lo);
                let phase = 2.0 * PI * rng.next_f64();
                ProfileLine {
                    spatial_frequency,
                    amplitude: (2.0 * iso8608_band_variance(gd_n0, lo, hi)).sqrt(),
                    phase,
                    angular_frequency: 2.0 * PI * spatial_frequency,
                }
            })
            .collect::<Vec<_>>();
        let padded = count.next_multiple_of(SUM_LANES);
        let column = |f: fn(&ProfileLine) -> f64| -> Box<[f64]> {
            let mut v: Vec<f64> = lines.iter().map(f).collect();
            v.resize(padded, 0.0);
            v.into_boxed_slice()
        };
        let amplitude = column(|l| l.amplitude);
        let angular_frequency = column(|l| l.angular_frequency);
        let phase = column(|l| l.phase);
        let max_w = angular_frequency.iter().fold(0.0f64, |m, w| m.max(w.abs()));
        let max_phase = phase.iter().fold(0.0f64, |m, p| m.max(p.abs()));
        // The margin covers the rounding of w s + phase.
        let fast_s_max = (FAST_COS_MAX_ARG - max_phase) / max_w * (1.0 - 1e-12);
        Iso8608Profile {
            lines,
            amplitude,
            angular_frequency,
            phase,
            fast_s_max,
        }
    }

    /// The profile height at distance `s` (m). No allocation.
    ///
    /// Within 1e-15 times the sum of the amplitudes of the libm sum (the tests require 1e-14) for
    /// |s| up to [`FAST_COS_MAX_ARG`] / (2 pi n_max) (3.8e6 m for n_max = 2.83 cycles/m);
    /// beyond, each line whose argument leaves the fast cosine's range uses libm's `cos`.
    pub fn height(&self, s: f64) -> f64 {
        let (a, w, p) = (&self.amplitude, &self.angular_frequency, &self.phase);
        if s.abs() <= self.fast_s_max {
            lane_sum(a, w, p, s, fast_cos_core)
        } else {
            lane_sum(a, w, p, s, fast_cos)
        }
    }

    /// The lines of the profile, lowest frequency first.
    pub fn lines(&self) -> &[ProfileLine] {
        &self.lines
    }

    /// The variance of the profile (m2): the sum of the lines' `amplitude^2 / 2`, equal to the
    /// integral of Gd over [n_min, n_max].
    pub fn variance(&self) -> f64 {
        self.lines
            .iter()
            .map(|l| 0.5 * l.amplitude * l.amplitude)
            .sum()
    }
}

/// Number of road parameters (the length of [`ROAD_PARAMETERS`]).
pub const N_ROAD_PARAMS: usize = 13;

/// The road parameters, in the order of [`RoadParams::from_values`].
pub const ROAD_PARAMETERS: [ParamSpec; N_ROAD_PARAMS] = [
    ParamSpec {
        name: "road_mode",
        default: 1.0,
        unit: None,
        kind: ParamKind::Enumeration(ROAD_MODE_TYPE),
        description: "Road source: iso8608, sine, bump or external (input road_z)",
        source: "iso8608: the issue's main case",
    },
    ParamSpec {
        name: "road_class",
        default: 3.0,
        unit: None,
        kind: ParamKind::Enumeration(ROAD_CLASS_TYPE),
        description: "ISO 8608 road class A..H: Gd(n0) = 16e-6 * 4^(class index) m3",
        source: "class C: docs/controller.md B6",
    },
    ParamSpec {
        name: "speed",
        default: 20.0,
        unit: Some("m/s"),
        kind: ParamKind::Real,
        description: "Vehicle speed: road distance = speed * time (> 0 in iso8608 and bump modes)",
        source: "20 m/s: docs/controller.md B6",
    },
    ParamSpec {
        name: "seed",
        default: 1.0,
        unit: None,
        kind: ParamKind::Integer,
        description: "Seed of the ISO 8608 profile (SplitMix64): same seed, same road",
        source: "assumed",
    },
    ParamSpec {
        name: "n_min",
        default: ISO8608_N_MIN,
        unit: Some("1/m"),
        kind: ParamKind::Real,
        description: "Lowest spatial frequency of the ISO 8608 profile, cycles/m",
        source: "ISO 8608 range 0.011-2.83 cycles/m",
    },
    ParamSpec {
        name: "n_max",
        default: ISO8608_N_MAX,
        unit: Some("1/m"),
        kind: ParamKind::Real,
        description: "Highest spatial frequency of the ISO 8608 profile, cycles/m",
        source: "ISO 8608 range 0.011-2.83 cycles/m",
    },
    ParamSpec {
        name: "road_lines_per_octave",
        default: 32.0,
        unit: None,
        kind: ParamKind::Integer,
        description: "Cosine lines per octave of the ISO 8608 profile (cost: one cosine per \
                      line and wheel per step)",
        source: "assumed (257 lines over the default band; octave-band PSD within 10 %)",
    },
    ParamSpec {
        name: "road_fade_in_length",
        default: 10.0,
        unit: Some("m"),
        kind: ParamKind::Real,
        description: "The ISO 8608 profile fades in from 0 over this road length (raised \
                      cosine), so the vehicle starts in equilibrium; 0: no fade",
        source: "assumed (0.5 s at 20 m/s)",
    },
    ParamSpec {
        name: "sine_amplitude",
        default: 0.01,
        unit: Some("m"),
        kind: ParamKind::Real,
        description: "Sine mode: road height amplitude",
        source: "assumed",
    },
    ParamSpec {
        name: "sine_frequency",
        default: 1.0,
        unit: Some("Hz"),
        kind: ParamKind::Real,
        description: "Sine mode: temporal frequency at the wheel",
        source: "assumed",
    },
    ParamSpec {
        name: "bump_height",
        default: 0.05,
        unit: Some("m"),
        kind: ParamKind::Real,
        description: "Bump mode: height of the half-cosine bump",
        source: "assumed",
    },
    ParamSpec {
        name: "bump_length",
        default: 1.0,
        unit: Some("m"),
        kind: ParamKind::Real,
        description: "Bump mode: length of the bump along the road",
        source: "assumed",
    },
    ParamSpec {
        name: "bump_position",
        default: 10.0,
        unit: Some("m"),
        kind: ParamKind::Real,
        description: "Bump mode: road distance from the front wheel's start to the bump's start",
        source: "assumed (0.5 s at 20 m/s)",
    },
];

/// The road parameters, validated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoadParams {
    /// Road source.
    pub mode: RoadMode,
    /// ISO 8608 class.
    pub class: RoadClass,
    /// Vehicle speed, m/s.
    pub speed: f64,
    /// Profile seed.
    pub seed: i32,
    /// Lowest spatial frequency, cycles/m.
    pub n_min: f64,
    /// Highest spatial frequency, cycles/m.
    pub n_max: f64,
    /// Profile lines per octave.
    pub lines_per_octave: u32,
    /// Fade-in length of the ISO profile, m.
    pub fade_in_length: f64,
    /// Sine amplitude, m.
    pub sine_amplitude: f64,
    /// Sine frequency, Hz.
    pub sine_frequency: f64,
    /// Bump height, m.
    pub bump_height: f64,
    /// Bump length, m.
    pub bump_length: f64,
    /// Distance to the bump's start, m.
    pub bump_position: f64,
}

impl RoadParams {
    /// The defaults of [`ROAD_PARAMETERS`].
    pub fn defaults() -> RoadParams {
        let mut values = [0.0; N_ROAD_PARAMS];
        for (v, spec) in values.iter_mut().zip(ROAD_PARAMETERS.iter()) {
            *v = spec.default;
        }
        RoadParams::from_values(&values).expect("the default road parameters are valid")
    }

    /// Reads and validates the parameters in the order of [`ROAD_PARAMETERS`]. Every value is
    /// checked whatever the mode, except `speed`, which must be > 0 only where the road is a
    /// function of distance (iso8608, bump).
    pub fn from_values(v: &[f64; N_ROAD_PARAMS]) -> Result<RoadParams, ParamError> {
        let mode = integer_in("road_mode", v[0], 1, 4)
            .map(|i| RoadMode::from_item(i).expect("1..=4"))
            .map_err(|e| ParamError {
                rule: "must be an item of RoadMode: 1 iso8608, 2 sine, 3 bump, 4 external".into(),
                ..e
            })?;
        let class = integer_in("road_class", v[1], 1, 8)
            .map(|i| RoadClass::from_item(i).expect("1..=8"))
            .map_err(|e| ParamError {
                rule: "must be an item of RoadClass: 1..8 for A..H".into(),
                ..e
            })?;
        let speed = finite("speed", v[2])?;
        if matches!(mode, RoadMode::Iso8608 | RoadMode::Bump) && speed <= 0.0 {
            return Err(ParamError::new(
                "speed",
                speed,
                "must be > 0 in iso8608 and bump modes (the road is a function of distance)",
            ));
        }
        let seed = integer_in("seed", v[3], i64::from(i32::MIN), i64::from(i32::MAX))? as i32;
        let n_min = positive("n_min", v[4])?;
        let n_max = positive("n_max", v[5])?;
        if n_min >= n_max {
            return Err(ParamError::new(
                "n_min",
                n_min,
                format!("must be smaller than n_max = {n_max}"),
            ));
        }
        let lines_per_octave = integer_in("road_lines_per_octave", v[6], 1, 1024)? as u32;
        let lines = Iso8608Profile::line_count(n_min, n_max, lines_per_octave);
        if lines > MAX_PROFILE_LINES {
            return Err(ParamError::new(
                "road_lines_per_octave",
                v[6],
                format!(
                    "gives {lines} lines over n_min..n_max, more than {MAX_PROFILE_LINES}; \
                     lower it or narrow the band"
                ),
            ));
        }
        let fade_in_length = non_negative("road_fade_in_length", v[7])?;
        let sine_amplitude = finite("sine_amplitude", v[8])?;
        let sine_frequency = non_negative("sine_frequency", v[9])?;
        let bump_height = finite("bump_height", v[10])?;
        let bump_length = positive("bump_length", v[11])?;
        let bump_position = non_negative("bump_position", v[12])?;
        Ok(RoadParams {
            mode,
            class,
            speed,
            seed,
            n_min,
            n_max,
            lines_per_octave,
            fade_in_length,
            sine_amplitude,
            sine_frequency,
            bump_height,
            bump_length,
            bump_position,
        })
    }

    /// Checks the parameters as [`RoadParams::from_values`] does.
    pub fn validate(&self) -> Result<(), ParamError> {
        RoadParams::from_values(&self.to_values()).map(|_| ())
    }

    /// The values in the order of [`ROAD_PARAMETERS`].
    pub fn to_values(&self) -> [f64; N_ROAD_PARAMS] {
        [
            self.mode.item() as f64,
            self.class.item() as f64,
            self.speed,
            f64::from(self.seed),
            self.n_min,
            self.n_max,
            f64::from(self.lines_per_octave),
            self.fade_in_length,
            self.sine_amplitude,
            self.sine_frequency,
            self.bump_height,
            self.bump_length,
            self.bump_position,
        ]
    }

    /// The standard deviation (m) of the ISO 8608 road over [n_min, n_max] for the class.
    pub fn iso8608_rms(&self) -> f64 {
        iso8608_band_variance(self.class.gd_n0(), self.n_min, self.n_max).sqrt()
    }
}

/// A road source built from [`RoadParams`]: the height under a wheel as a function of time.
#[derive(Clone, Debug, PartialEq)]
pub struct Road {
    params: RoadParams,
    profile: Option<Iso8608Profile>,
}

impl Road {
    /// The road of `params`, validated as [`RoadParams::from_values`] does (drawing the ISO 8608
    /// profile in iso8608 mode: the only allocation).
    pub fn new(params: &RoadParams) -> Result<Road, ParamError> {
        params.validate()?;
        let profile = (params.mode == RoadMode::Iso8608).then(|| {
            Iso8608Profile::new(
                params.class.gd_n0(),
                params.n_min,
                params.n_max,
                params.lines_per_octave,
                params.seed,
            )
        });
        Ok(Road {
            params: *params,
            profile,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &RoadParams {
        &self.params
    }

    /// True if the heights come from FMU inputs ([`Road::height`] is then 0).
    pub fn is_external(&self) -> bool {
        self.params.mode == RoadMode::External
    }

    /// The ISO 8608 profile (iso8608 mode only).
    pub fn profile(&self) -> Option<&Iso8608Profile> {
        self.profile.as_ref()
    }

    /// The generated road height (m) under a wheel that reaches the start of the road at time
    /// 0, at time `t` (s): 0 for `t < 0`, in external mode and where the distance or phase
    /// overflows. No allocation.
    pub fn height(&self, t: f64) -> f64 {
        let h = self.height_unchecked(t);
        // A time so large that the distance or phase overflows has no road: 0.
        if h.is_finite() {
            h
        } else {
            0.0
        }
    }

    fn height_unchecked(&self, t: f64) -> f64 {
        if t < 0.0 {
            return 0.0;
        }
        let p = &self.params;
        match p.mode {
            RoadMode::Iso8608 => {
                let s = p.speed * t;
                let profile = self.profile.as_ref().map_or(0.0, |pr| pr.height(s));
                fade_in(s, p.fade_in_length) * profile
            }
            RoadMode::Sine => p.sine_amplitude * libm::sin(2.0 * PI * p.sine_frequency * t),
            RoadMode::Bump => {
                half_cosine_bump(p.speed * t - p.bump_position, p.bump_height, p.bump_length)
            }
            RoadMode::External => 0.0,
        }
    }
}

/// The fade-in weight at distance `s` over length `length`: 0 before 0, a raised cosine from
/// 0 to 1 over [0, length], 1 after.
pub fn fade_in(s: f64, length: f64) -> f64 {
    if s >= length {
        1.0
    } else if s <= 0.0 {
        0.0
    } else {
        0.5 * (1.0 - libm::cos(PI * s / length))
    }
}

/// A half-cosine bump: `height cos(pi (xi - length/2) / length) = height sin(pi xi / length)`
/// for `xi` in [0, length] (xi measured from the bump's start), 0 elsewhere.
pub fn half_cosine_bump(xi: f64, height: f64, length: f64) -> f64 {
    if (0.0..=length).contains(&xi) {
        height * libm::sin(PI * xi / length)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectrum::one_sided_band_power;

    fn iso_params(seed: i32) -> RoadParams {
        RoadParams {
            seed,
            ..RoadParams::defaults()
        }
    }

    /// ISO 8608 octave bands: centres 2^k / 64 cycles/m (0.0156 ... 2), edges centre / sqrt 2
    /// and centre * sqrt 2 (0.011 ... 2.83).
    fn iso_octave_bands() -> Vec<(f64, f64)> {
        (0..8)
            .map(|k| {
                let centre = 2f64.powi(k) / 64.0;
                (centre / 2f64.sqrt(), centre * 2f64.sqrt())
            })
            .collect()
    }

    #[test]
    fn class_levels_follow_iso8608() {
        let expected = [
            16e-6, 64e-6, 256e-6, 1024e-6, 4096e-6, 16384e-6, 65536e-6, 262144e-6,
        ];
        for (item, gd) in (1..=8).zip(expected) {
            let class = RoadClass::from_item(item).expect("valid");
            assert!((class.gd_n0() - gd).abs() < 1e-18);
            assert_eq!(
                class.letter(),
                ROAD_CLASS_ITEMS[item as usize - 1]
                    .0
                    .chars()
                    .next()
                    .unwrap()
            );
        }
        assert!(RoadClass::from_item(0).is_none() && RoadClass::from_item(9).is_none());
        assert!((iso8608_psd(256e-6, 0.1) - 256e-6).abs() < 1e-18);
        assert!((iso8608_psd(256e-6, 0.2) - 64e-6).abs() < 1e-18);
    }

    #[test]
    fn profile_variance_is_the_integral_of_the_psd_over_the_band() {
        let road = Road::new(&RoadParams::defaults()).expect("valid");
        let profile = road.profile().expect("iso mode");
        // 32 lines per octave over log2(2.83 / 0.011) = 8.007 octaves.
        assert_eq!(profile.lines().len(), 257);
        let expected = iso8608_band_variance(256e-6, ISO8608_N_MIN, ISO8608_N_MAX);
        assert!((profile.variance() - expected).abs() < 1e-12 * expected);
        // Class C rms over 0.011..2.83 cycles/m: sqrt(256e-6 * 0.01 * (1/0.011 - 1/2.83)).
        assert!((RoadParams::defaults().iso8608_rms() - 0.015_222).abs() < 1e-5);
        for l in profile.lines() {
            assert!(l.spatial_frequency >= ISO8608_N_MIN && l.spatial_frequency <= ISO8608_N_MAX);
        }
    }

    /// The measured PSD of long profiles, integrated over each ISO octave band, against the
    /// integral of Gd over the band: within 10 % (measured: within 4 %, see the printout).
    #[test]
    fn generated_profile_psd_matches_the_class_in_every_octave_band() {
        // 16.4 km of road: the lowest band spans 180 periodogram bins.
        let n = 1 << 17;
        let dx = 0.125; // Nyquist 4 cycles/m > n_max
        for seed in [1, 2, 12345] {
            let params = iso_params(seed);
            let profile = Iso8608Profile::new(
                params.class.gd_n0(),
                params.n_min,
                params.n_max,
                params.lines_per_octave,
                seed,
            );
            let samples: Vec<f64> = (0..n).map(|i| profile.height(i as f64 * dx)).collect();
            let mut worst: f64 = 0.0;
            for (lo, hi) in iso_octave_bands() {
                let measured = one_sided_band_power(&samples, dx, lo, hi);
                let expected = iso8608_band_variance(params.class.gd_n0(), lo, hi);
                let error = measured / expected - 1.0;
                println!(
                    "seed {seed}: band {lo:.4}-{hi:.4} cycles/m: error {:+.2} %",
                    100.0 * error
                );
                assert!(error.abs() < 0.10, "seed {seed}, band {lo}-{hi}: {error}");
                worst = worst.max(error.abs());
            }
            println!("seed {seed}: worst band error {:.2} %", 100.0 * worst);
        }
    }

    #[test]
    fn same_seed_same_road_and_other_seeds_differ() {
        let a = Road::new(&iso_params(7)).expect("valid");
        let b = Road::new(&iso_params(7)).expect("valid");
        let c = Road::new(&iso_params(8)).expect("valid");
        let heights = |r: &Road| {
            (0..500)
                .map(|i| r.height(0.01 * i as f64))
                .collect::<Vec<_>>()
        };
        assert_eq!(heights(&a), heights(&b));
        let (ha, hc) = (heights(&a), heights(&c));
        let differing = ha.iter().zip(&hc).filter(|(x, y)| x != y).count();
        assert!(differing > 400, "{differing}");
    }

    /// Pins the profile of seed 1 so that a change of the generator is noticed (the road of a
    /// seed is part of the FMU's contract).
    #[test]
    fn profile_of_seed_1_is_pinned() {
        let profile = Road::new(&RoadParams::defaults()).expect("valid");
        let line = profile.profile().expect("iso").lines()[0];
        let mut rng = SplitMix64::from_i32(1);
        let u_frequency = rng.next_f64();
        let u_phase = rng.next_f64();
        let hi = ISO8608_N_MIN * (ISO8608_N_MAX / ISO8608_N_MIN).powf(1.0 / 257.0);
        assert_eq!(
            line.spatial_frequency,
            ISO8608_N_MIN + u_frequency * (hi - ISO8608_N_MIN)
        );
        assert_eq!(line.phase, 2.0 * PI * u_phase);
        let h = profile.height(3.0);
        println!("seed 1 road height at t = 3 s: {h:e}");
        assert!((h - PINNED_HEIGHT_AT_3S).abs() < 1e-12, "{h:e}");
    }

    /// The seed-1 default road at t = 3 s when the generator was written.
    const PINNED_HEIGHT_AT_3S: f64 = -8.657_764_107_194_726e-4;

    /// The straightforward sum with libm's `cos`, in line order: the reference of the
    /// vectorised [`Iso8608Profile::height`].
    fn reference_height(profile: &Iso8608Profile, s: f64) -> f64 {
        profile
            .lines()
            .iter()
            .map(|l| l.amplitude * (l.angular_frequency * s + l.phase).cos())
            .sum()
    }

    /// Distances: random ones over 0..1 km, 1 km..1000 km (and negative), the start, and
    /// beyond the fast cosine's range (per-line libm fall-back).
    fn test_distances() -> Vec<f64> {
        let mut rng = SplitMix64::new(99);
        let mut s = vec![0.0, 1e-9, 0.5, 1e3, 1e5, 1e6, 3.7e6, 5e6, 1e7, 1e9, -1e6];
        s.extend((0..2000).map(|_| 1e3 * rng.next_f64()));
        s.extend((0..2000).map(|_| 1e3 * 1e3f64.powf(rng.next_f64())));
        s.extend((0..200).map(|_| -1e5 * rng.next_f64()));
        s
    }

    /// Measured: at most 4.0e-16 times the sum of |amplitudes| (bound 1e-14).
    #[test]
    fn height_matches_the_libm_sum() {
        let mut worst: f64 = 0.0;
        for (seed, per_octave) in [(1, 32), (2, 7), (12345, 100), (-4, 1)] {
            let profile = Iso8608Profile::new(256e-6, 0.011, 2.83, per_octave, seed);
            let scale: f64 = profile.lines().iter().map(|l| l.amplitude.abs()).sum();
            let mut worst_here: f64 = 0.0;
            for s in test_distances() {
                let (h, reference) = (profile.height(s), reference_height(&profile, s));
                let error = (h - reference).abs() / scale;
                assert!(
                    error <= 1e-14,
                    "seed {seed}, s = {s:e}: {h:e} vs {reference:e}"
                );
                worst_here = worst_here.max(error);
            }
            println!(
                "seed {seed}, {} lines: worst error {worst_here:.2e}",
                profile.lines().len()
            );
            worst = worst.max(worst_here);
        }
        println!("worst height error: {worst:.2e} of the sum of |amplitudes|");
    }

    #[test]
    fn profile_arrays_are_padded_with_zero_lines() {
        let profile = Iso8608Profile::new(256e-6, 0.011, 2.83, 32, 1);
        let n = profile.lines().len();
        assert_eq!(profile.amplitude.len() % SUM_LANES, 0);
        assert!(profile.amplitude.len() - n < SUM_LANES);
        assert!(profile.amplitude[n..].iter().all(|&a| a == 0.0));
        // At least (2^26 rad - 2 pi) / (2 pi 2.83 cycles/m) = 3.77e6 m, and every argument
        // within the range there.
        let s_max = profile.fast_s_max;
        assert!(
            s_max >= (FAST_COS_MAX_ARG - 2.0 * PI) / (2.0 * PI * 2.83),
            "{s_max:e}"
        );
        for l in profile.lines() {
            assert!((l.angular_frequency * s_max + l.phase).abs() <= FAST_COS_MAX_ARG);
        }
    }

    #[test]
    fn fade_in_starts_flat_and_reaches_the_profile() {
        let road = Road::new(&RoadParams::defaults()).expect("valid");
        let profile = road.profile().expect("iso").clone();
        assert_eq!(road.height(-1.0), 0.0);
        assert_eq!(road.height(0.0), 0.0);
        // Fade length 10 m at 20 m/s: full profile from t = 0.5 s.
        for t in [0.5, 0.77, 2.0] {
            assert_eq!(road.height(t), profile.height(20.0 * t));
        }
        let half = road.height(0.25);
        assert!((half - 0.5 * profile.height(5.0)).abs() < 1e-15);
    }

    #[test]
    fn sine_and_bump_shapes() {
        let sine = Road::new(&RoadParams {
            mode: RoadMode::Sine,
            sine_amplitude: 0.02,
            sine_frequency: 2.0,
            ..RoadParams::defaults()
        })
        .expect("valid");
        assert!((sine.height(0.125) - 0.02).abs() < 1e-15);
        assert_eq!(sine.height(-0.1), 0.0);
        let bump = Road::new(&RoadParams {
            mode: RoadMode::Bump,
            speed: 10.0,
            bump_height: 0.04,
            bump_length: 2.0,
            bump_position: 5.0,
            ..RoadParams::defaults()
        })
        .expect("valid");
        assert_eq!(bump.height(0.49), 0.0);
        assert!((bump.height(0.6) - 0.04).abs() < 1e-15); // centre at 6 m
        assert!((bump.height(0.55) - 0.04 * (PI / 4.0).sin()).abs() < 1e-15);
        assert_eq!(bump.height(0.71), 0.0);
        let external = Road::new(&RoadParams {
            mode: RoadMode::External,
            ..RoadParams::defaults()
        })
        .expect("valid");
        assert!(external.is_external() && external.height(1.0) == 0.0);
    }

    #[test]
    fn bad_road_parameters_are_refused_with_their_name() {
        let good = RoadParams::defaults().to_values();
        let refused = |index: usize, value: f64| {
            let mut v = good;
            v[index] = value;
            RoadParams::from_values(&v).expect_err("must be refused")
        };
        assert_eq!(refused(0, 5.0).parameter, "road_mode");
        let e = refused(1, 9.0);
        assert_eq!(e.parameter, "road_class");
        assert!(e.to_string().contains("road_class = 9"), "{e}");
        assert_eq!(refused(1, 0.0).parameter, "road_class");
        assert_eq!(refused(2, 0.0).parameter, "speed");
        assert_eq!(refused(2, -3.0).parameter, "speed");
        let e = refused(4, 3.0);
        assert_eq!(e.parameter, "n_min");
        assert!(e.to_string().contains("n_max"), "{e}");
        assert_eq!(refused(4, 0.0).parameter, "n_min");
        assert_eq!(refused(5, f64::NAN).parameter, "n_max");
        assert_eq!(refused(3, 0.5).parameter, "seed");
        assert_eq!(refused(6, 0.0).parameter, "road_lines_per_octave");
        assert_eq!(refused(7, -1.0).parameter, "road_fade_in_length");
        assert_eq!(refused(11, 0.0).parameter, "bump_length");
        // speed <= 0 is fine where the road does not depend on distance
        let mut v = good;
        v[0] = 2.0;
        v[2] = 0.0;
        assert!(RoadParams::from_values(&v).is_ok());
        v[0] = 3.0;
        assert_eq!(
            RoadParams::from_values(&v).expect_err("bump").parameter,
            "speed"
        );
    }

    #[test]
    fn parameter_table_defaults_round_trip() {
        let p = RoadParams::defaults();
        let values = p.to_values();
        for (spec, v) in ROAD_PARAMETERS.iter().zip(values) {
            assert_eq!(spec.default, v, "{}", spec.name);
        }
        assert_eq!(RoadParams::from_values(&values), Ok(p));
    }
}
