//! Documentation fragments (HTML) shared by the vehicle FMUs' documentation/index.html.

use crate::params::ParamSpec;

/// Table rows `<tr><td>name</td><td>default</td><td>unit</td><td>description</td><td>source</td></tr>`
/// of a parameter table.
pub fn parameter_table_rows(table: &[ParamSpec]) -> String {
    table
        .iter()
        .map(|p| {
            format!(
                "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                p.name,
                p.default,
                p.unit.unwrap_or("1"),
                p.description,
                p.source
            )
        })
        .collect()
}

/// The road and time-stepping sections; `wheel` names where the road height r(t) applies
/// (e.g. "the tyre" or "the front wheel").
pub fn road_section_html(wheel: &str) -> String {
    format!(
        "<h2>Road</h2>\n<p>road_mode selects the road height r(t) under {wheel}; the road is \
         flat (0) before the start, so the vehicle starts at rest in equilibrium. \
         <b>iso8608</b>: a random profile of ISO 8608 class road_class (Gd(n) = Gd(n0) \
         (n/n0)^-2, n0 = 0.1 cycles/m, Gd(n0) = 16e-6 * 4^k m3 for class A, B, ... H, k = \
         0..7) over n_min..n_max (default 0.011-2.83 cycles/m, the ISO 8608 range) at distance \
         speed * t. It is a sum of cosines: road_lines_per_octave log-spaced bins per octave, \
         one line per bin at a random frequency inside the bin, amplitude sqrt(2 * integral \
         of Gd over the bin) and a random phase, drawn once at initialisation from a \
         SplitMix64 generator seeded with seed: the same seed always gives the same road, \
         different seeds give different roads. The profile fades in over road_fade_in_length \
         (raised cosine; 0 disables the fade, the road then starts with a step). Measured: \
         the profile's PSD integrated over each ISO octave band is within 4 % of the class \
         (seeds 1, 2 and 12345; the crate tests require 10 %). Cost: one cosine per line and \
         wheel per step (257 lines for the default band; a branch-free vectorised cosine, about \
         2 us per wheel and step on the 2 GHz test machine). road_rms reports the class's standard deviation \
         over the band. <b>sine</b>: r = sine_amplitude sin(2 pi sine_frequency t) from t = \
         0. <b>bump</b>: a half-cosine bump r = bump_height sin(pi xi / bump_length) for xi in \
         [0, bump_length], xi = speed * t - bump_position. <b>external</b>: r from the input \
         road_z. Time and distance count from the start of the simulation \
         (fmi2ExitInitializationMode).</p>\n\
         <h2>Time stepping</h2>\n<p>The vehicle is linear and is stepped exactly: the matrix \
         exponential of the augmented system is computed once per step size (cached, up to 8 \
         sizes) and each step is a matrix-vector product, no allocation. A generated road \
         (iso8608, sine, bump) is known at both ends of a step and enters with a first-order \
         hold (linear between the two values); the seat loads and an external road are known \
         at the start of the step only and are held constant (zero-order hold), as FMI \
         inputs are.</p>\n"
    )
}
