//! The augmented matrix exponential of the exact hold discretisations: the plant's zero-order
//! hold (`seatvib_model::Zoh`) and the vehicles' zero/first-order hold
//! (`seatvib_vehicle::discretise`) both call [`hold_exponential`], and their caches evict by
//! [`least_recently_used`].
//!
//! For `x' = A x + B u` over a step `h`, the exponential of
//!
//! ```text
//!     [[A h, B h, 0    ],
//!      [0,   0,   c I  ],      (N + 2 U square; the last block row and column only if
//!      [0,   0,   0    ]]       NA = N + 2 U, none if NA = N + U)
//! ```
//!
//! has `exp(A h)` in its top-left block, `integral_0^h exp(A t) dt B` next to it and, with the
//! chain block, `c/h integral_0^h exp(A (h - t)) t dt B` in the top-right one (`c = 1`: the
//! first-order-hold correction in normalised time; `c = h`: the response to an input ramp).
//!
//! The guard lives here, once: a non-finite `h`, or an augmented matrix with a column whose
//! absolute sum overflows (parameters near `f64::MAX`), gives `None` instead of the
//! exponential, whose scaling loop would not end on an infinite norm (fuzz finding 8: a
//! half-car seat offset of `f64::MAX` hung `fmi2DoStep`).

use nalgebra::{Const, DimMin, SMatrix};

/// Whether every column of `m` has a finite absolute sum (the 1-norm the matrix exponential
/// scales by).
pub fn one_norm_is_finite<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> bool {
    m.column_iter()
        .all(|col| col.iter().map(|v| v.abs()).sum::<f64>().is_finite())
}

/// The exponential of the augmented matrix of the module doc, or `None` if `h` is not finite
/// or a column sum of the augmented matrix overflows. `NA` is `N + U` (no chain block, `chain`
/// unused) or `N + 2 U` (checked at compile time). No heap allocation.
pub fn hold_exponential<const N: usize, const U: usize, const NA: usize>(
    a: &SMatrix<f64, N, N>,
    b: &SMatrix<f64, N, U>,
    h: f64,
    chain: f64,
) -> Option<SMatrix<f64, NA, NA>>
where
    Const<NA>: DimMin<Const<NA>, Output = Const<NA>>,
{
    const {
        assert!(
            NA == N + U || NA == N + 2 * U,
            "NA must be N + U or N + 2 U"
        )
    };
    if !h.is_finite() {
        return None;
    }
    let mut augmented = SMatrix::<f64, NA, NA>::zeros();
    augmented.fixed_view_mut::<N, N>(0, 0).copy_from(&(a * h));
    augmented.fixed_view_mut::<N, U>(0, N).copy_from(&(b * h));
    if NA == N + 2 * U {
        for i in 0..U {
            augmented[(N + i, N + U + i)] = chain;
        }
    }
    if !one_norm_is_finite(&augmented) {
        return None;
    }
    Some(augmented.exp())
}

/// Index of the smallest use stamp of `last_used` (the first of equal ones; 0 if empty): the
/// slot the discretisation caches of both crates evict when full.
pub fn least_recently_used(last_used: &[u64]) -> usize {
    let mut oldest = 0;
    for (i, &t) in last_used.iter().enumerate() {
        if t < last_used[oldest] {
            oldest = i;
        }
    }
    oldest
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix1, Matrix2, Matrix2x1};

    #[test]
    fn least_recently_used_is_the_first_smallest_stamp() {
        assert_eq!(least_recently_used(&[5, 2, 9, 2]), 1);
        assert_eq!(least_recently_used(&[0; 8]), 0);
        assert_eq!(least_recently_used(&[]), 0);
    }

    #[test]
    fn scalar_system_matches_the_closed_form() {
        // x' = -x + u: exp(-h), 1 - exp(-h), and (c = 1) 1 - (1 - exp(-h)) / h.
        let h: f64 = 0.7;
        let e = (-h).exp();
        let zoh = hold_exponential::<1, 1, 2>(&Matrix1::new(-1.0), &Matrix1::new(1.0), h, 0.0)
            .expect("finite");
        assert!((zoh[(0, 0)] - e).abs() < 1e-15);
        assert!((zoh[(0, 1)] - (1.0 - e)).abs() < 1e-15);
        assert_eq!((zoh[(1, 0)], zoh[(1, 1)]), (0.0, 1.0));
        let foh = hold_exponential::<1, 1, 3>(&Matrix1::new(-1.0), &Matrix1::new(1.0), h, 1.0)
            .expect("finite");
        assert!((foh[(0, 0)] - e).abs() < 1e-15);
        assert!((foh[(0, 1)] - (1.0 - e)).abs() < 1e-15);
        assert!((foh[(0, 2)] - (1.0 - (1.0 - e) / h)).abs() < 1e-15);
    }

    #[test]
    fn double_integrator_with_a_ramp_chain_is_exact() {
        // x = [p, v], p' = v, v' = u: exp(A h) = [[1, h], [0, 1]], the held-input column
        // [h^2/2, h], and the ramp column (c = h) integral_0^h exp(A (h - t)) B t dt =
        // [h^3/6, h^2/2].
        let a = Matrix2::new(0.0, 1.0, 0.0, 0.0);
        let b = Matrix2x1::new(0.0, 1.0);
        let h = 0.25;
        let e = hold_exponential::<2, 1, 4>(&a, &b, h, h).expect("finite");
        let want = [
            [1.0, h, h * h / 2.0, h * h * h / 6.0],
            [0.0, 1.0, h, h * h / 2.0],
            [0.0, 0.0, 1.0, h],
            [0.0, 0.0, 0.0, 1.0],
        ];
        for (i, row) in want.iter().enumerate() {
            for (j, w) in row.iter().enumerate() {
                assert!((e[(i, j)] - w).abs() < 1e-15, "({i}, {j}): {}", e[(i, j)]);
            }
        }
    }

    #[test]
    fn undamped_oscillator_matches_the_rotation() {
        // x' = [[0, w], [-w, 0]] x + [0; 1] u: exp(A h) is a rotation by w h, and the held
        // input gives [(1 - cos w h) / w, sin(w h) / w].
        let w = 30.0;
        let h = 0.01;
        let a = Matrix2::new(0.0, w, -w, 0.0);
        let b = Matrix2x1::new(0.0, 1.0);
        let e = hold_exponential::<2, 1, 3>(&a, &b, h, 0.0).expect("finite");
        let (s, c) = (w * h).sin_cos();
        let want = [[c, s, (1.0 - c) / w], [-s, c, s / w]];
        for (i, row) in want.iter().enumerate() {
            for (j, x) in row.iter().enumerate() {
                assert!((e[(i, j)] - x).abs() < 1e-15, "({i}, {j}): {}", e[(i, j)]);
            }
        }
    }

    #[test]
    fn non_finite_input_gives_none_instead_of_hanging() {
        let a = Matrix1::new(-1.0);
        for h in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert!(hold_exponential::<1, 1, 3>(&a, &Matrix1::new(1.0), h, 1.0).is_none());
        }
        // fuzz finding 8: B h = f64::MAX * 10 overflows; the scaling loop never ended on it
        assert!(hold_exponential::<1, 1, 3>(&a, &Matrix1::new(f64::MAX), 10.0, 1.0).is_none());
        // a column sum that overflows although every entry is finite
        let b = Matrix2x1::new(f64::MAX, f64::MAX);
        assert!(hold_exponential::<2, 1, 3>(&Matrix2::zeros(), &b, 1.0, 0.0).is_none());
        assert!(one_norm_is_finite(&SMatrix::<f64, 2, 2>::from_element(
            1e300
        )));
        assert!(!one_norm_is_finite(&SMatrix::<f64, 2, 2>::from_element(
            f64::MAX
        )));
    }
}
