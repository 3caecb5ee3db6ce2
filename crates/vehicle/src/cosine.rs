//! A branch-free cosine for sums of many cosines (the ISO 8608 profile), written so that LLVM
//! vectorises it: no table look-up, no branch, no float-integer conversion, only `+ - *` on
//! `f64` and bit operations on its bits, all of which exist as packed SSE2 (and AVX)
//! instructions.
//!
//! Method (as fdlibm's `cos`, minus its branches):
//! 1. `k = round(x 2/pi)` by the 1.5 * 2^52 trick (`roundpd` would need SSE4.1), which also
//!    leaves `k mod 4` in the low mantissa bits;
//! 2. `r = x - k pi/2` in Cody-Waite form with pi/2 split into three parts: the first two
//!    have at most 27 significant bits, so `k * part` is exact for |k| < 2^26, the
//!    subtractions are exact (Sterbenz) and only the last part rounds;
//!    |r| <= pi/4 (+ a few ulp of `x` where the rounding of `x 2/pi` picks the other k);
//! 3. fdlibm's minimax polynomials for sin (degree 13) and cos (degree 14) on [-pi/4, pi/4]
//!    (errors below 2^-58), Horner; cos as `1 - (z/2 - z^2 p(z))` without fdlibm's
//!    compensation of `1 - z/2` (3 operations of about 50 per line; the error stays within
//!    one ulp of 1, all that a sum of cosines needs);
//! 4. the quadrant `k mod 4` selects `cos r`, `-sin r`, `-cos r` or `sin r` by bit masks.
//!
//! Range: accurate for |x| <= [`FAST_COS_MAX_ARG`] = 2^26 (6.7e7 rad; the reduction needs
//! |k| < 2^26). The measured error against libm's `cos` is at most 1.11e-16 absolute (half
//! an ulp of 1) over 2.4 million random and edge arguments up to 2^26; the tests require 2
//! ulp of 1. Beyond the range [`fast_cos_core`] silently loses accuracy;
//! [`fast_cos`] falls back to libm's `cos` there (and for infinities and NaN).
//!
//! Rust never contracts `a * b + c` into an FMA, so the result does not depend on the target
//! features the caller is compiled with.

use std::f64::consts::FRAC_2_PI;

/// Largest |x| (rad) for which [`fast_cos_core`] is accurate: 2^26.
pub const FAST_COS_MAX_ARG: f64 = 67_108_864.0;

/// 1.5 * 2^52: adding and subtracting it rounds an `f64` of magnitude < 2^51 to an integer.
const ROUND_MAGIC: f64 = 6_755_399_441_055_744.0;
/// pi/2 = PIO2_1 + PIO2_2 + PIO2_3 (+ 4e-35). PIO2_1 = 0x1.921fb54p+0 (27 bits).
const PIO2_1: f64 = 1.570_796_325_802_803;
/// 0x1.10b461p-30 (25 bits).
const PIO2_2: f64 = 9.920_935_739_593_517e-10;
/// The rest of pi/2, rounded to 53 bits.
const PIO2_3: f64 = 5.721_188_726_109_832e-18;

// fdlibm k_sin.c / k_cos.c minimax coefficients on [-pi/4, pi/4].
const S1: f64 = -1.666_666_666_666_663_2e-1;
const S2: f64 = 8.333_333_333_322_49e-3;
const S3: f64 = -1.984_126_982_985_795e-4;
const S4: f64 = 2.755_731_370_707_006_8e-6;
const S5: f64 = -2.505_076_025_340_686_3e-8;
const S6: f64 = 1.589_690_995_211_55e-10;
const C1: f64 = 4.166_666_666_666_66e-2;
const C2: f64 = -1.388_888_888_887_411e-3;
const C3: f64 = 2.480_158_728_947_673e-5;
const C4: f64 = -2.755_731_435_139_066_3e-7;
const C5: f64 = 2.087_572_321_298_175e-9;
const C6: f64 = -1.135_964_755_778_819_5e-11;

/// `cos(x)` for |x| <= [`FAST_COS_MAX_ARG`], branch-free (see the module documentation);
/// inaccurate beyond, NaN for NaN. Inlined so that a loop over it vectorises.
#[inline(always)]
pub fn fast_cos_core(x: f64) -> f64 {
    // t = 1.5 * 2^52 + k exactly, so the low bits of its mantissa are k in two's complement.
    let t = x * FRAC_2_PI + ROUND_MAGIC;
    let quadrant = t.to_bits();
    let k = t - ROUND_MAGIC;
    let r = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_3;

    let z = r * r;
    let sin = r + z * r * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
    let w = z * z;
    let p = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let cos = 1.0 - (0.5 * z - z * p);

    // cos(r + k pi/2) = cos r, -sin r, -cos r, sin r for k mod 4 = 0, 1, 2, 3: pick by bit
    // masks and flip the sign bit (compares and selects on f64 keep LLVM from vectorising).
    let odd = 0u64.wrapping_sub(quadrant & 1);
    let picked = (sin.to_bits() & odd) | (cos.to_bits() & !odd);
    let sign = (quadrant.wrapping_add(1) & 2) << 62;
    f64::from_bits(picked ^ sign)
}

/// `cos(x)`: [`fast_cos_core`] within its range, the pure-Rust `libm::cos` outside it (and
/// for infinities and NaN), so the result is the same on every platform.
#[inline]
pub fn fast_cos(x: f64) -> f64 {
    if x.abs() <= FAST_COS_MAX_ARG {
        fast_cos_core(x)
    } else {
        libm::cos(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::prng::SplitMix64;
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

    /// Largest |fast_cos(x) - cos(x)| over `xs`, with its argument.
    fn worst(xs: impl IntoIterator<Item = f64>) -> (f64, f64) {
        xs.into_iter()
            .map(|x| ((fast_cos(x) - x.cos()).abs(), x))
            .fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a })
    }

    /// The float `steps` ulp away from `x` (away from zero for positive `steps`; `x` != 0).
    /// (`f64::next_up` needs Rust 1.86, above the MSRV.)
    fn neighbour(x: f64, steps: i64) -> f64 {
        if x == 0.0 {
            return x;
        }
        f64::from_bits((x.to_bits() as i64 + steps) as u64)
    }

    /// The bound of the tests: 2 ulp of 1. Measured: 1.11e-16 (half an ulp of 1) at most.
    const BOUND: f64 = 2.0 * f64::EPSILON;

    #[test]
    fn constants_split_pi_over_2() {
        assert_eq!(PIO2_1 + PIO2_2, FRAC_PI_2);
        // The first two parts fit in 27 bits, so k * part is exact for |k| < 2^26.
        for part in [PIO2_1, PIO2_2] {
            assert_eq!(part.to_bits() & ((1 << 26) - 1), 0, "{part:e}");
        }
    }

    #[test]
    fn edge_arguments() {
        let mut xs = vec![0.0, -0.0, f64::MIN_POSITIVE, 1e-300, 1e-8, -1e-8];
        for k in -1000..=1000 {
            let m = f64::from(k) * FRAC_PI_2;
            // multiples of pi/2 and the +-pi/4 quadrant boundaries, plus their neighbours
            for base in [m, m + FRAC_PI_4, m - FRAC_PI_4] {
                xs.extend((-3..=3).map(|i| neighbour(base, i)));
            }
        }
        for k in [1e3, 1e5, 1e6, 1e7, 4e7] {
            let n = (k / FRAC_PI_2).round();
            xs.extend([n * FRAC_PI_2, -n * FRAC_PI_2, n * PI, k, -k]);
        }
        xs.push(FAST_COS_MAX_ARG);
        xs.push(-FAST_COS_MAX_ARG);
        let (e, x) = worst(xs);
        println!("edge arguments: worst error {e:.3e} at {x:e}");
        assert!(e <= BOUND, "{e:e} at {x:e}");
    }

    #[test]
    fn random_arguments_in_every_decade() {
        let mut rng = SplitMix64::new(42);
        for decade in -3..=8 {
            let scale = 10f64.powi(decade).min(FAST_COS_MAX_ARG);
            let xs: Vec<f64> = (0..200_000)
                .map(|_| scale * (2.0 * rng.next_f64() - 1.0))
                .collect();
            let (e, x) = worst(xs);
            println!("|x| <= {scale:e}: worst error {e:.3e} at {x:e}");
            assert!(e <= BOUND, "{e:e} at {x:e}");
        }
    }

    #[test]
    fn outside_the_range_falls_back_to_libm() {
        for x in [neighbour(FAST_COS_MAX_ARG, 1), -1e8, 1e12, 1e300, f64::MAX] {
            // The pure-Rust libm (the same bits on every platform), within 1 ulp of the
            // platform's own cos.
            assert_eq!(fast_cos(x), libm::cos(x), "{x:e}");
            assert!((fast_cos(x) - x.cos()).abs() <= f64::EPSILON, "{x:e}");
        }
        assert!(fast_cos(f64::NAN).is_nan());
        assert!(fast_cos(f64::INFINITY).is_nan());
        assert!(fast_cos_core(f64::NAN).is_nan());
    }

    #[test]
    fn even_function_bitwise() {
        let mut rng = SplitMix64::new(7);
        for _ in 0..10_000 {
            let x = 1e4 * rng.next_f64();
            assert_eq!(fast_cos(x), fast_cos(-x), "{x:e}");
        }
    }
}
