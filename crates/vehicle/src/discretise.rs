//! Exact discretisation of a linear system `x' = A x + B u` over one step, with each input
//! either held (zero-order hold) or interpolated linearly (first-order hold) over the step, and
//! a bounded, allocation-free cache of discretisations per step size.
//!
//! Generic over the state and input dimensions. Stable Rust cannot write the size `N + 2U` of
//! the augmented matrix from `N` and `U`, so it is a third const parameter `NA`, checked at
//! compile time (a wrong `NA` fails to build).

use nalgebra::{Const, DimMin, SMatrix, SVector};
use seatvib_augmented_exp::hold_exponential;

/// The exact discretisation of `x' = A x + B u` over a step `h` for an input that varies
/// linearly over the step, `u(t + s h) = u0 + s (u1 - u0)`, `s` in [0, 1]:
/// `x(t + h) = phi x(t) + gamma0 u0 + gamma1 (u1 - u0)`.
///
/// With `u1 = u0` this is the zero-order hold; inputs known only at the start of the step are
/// given `u1 = u0` component by component, so one discretisation serves mixed hold orders.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HoldDiscretisation<const N: usize, const U: usize> {
    /// The step size (s).
    pub h: f64,
    /// State transition matrix `exp(A h)`.
    pub phi: SMatrix<f64, N, N>,
    /// Zero-order-hold input matrix `integral_0^h exp(A t) dt B`.
    pub gamma0: SMatrix<f64, N, U>,
    /// First-order-hold correction `integral_0^h exp(A (h - t)) (t / h) dt B`.
    pub gamma1: SMatrix<f64, N, U>,
}

impl<const N: usize, const U: usize> HoldDiscretisation<N, U> {
    /// The identity step (h = 0).
    pub fn identity() -> Self {
        HoldDiscretisation {
            h: 0.0,
            phi: SMatrix::identity(),
            gamma0: SMatrix::zeros(),
            gamma1: SMatrix::zeros(),
        }
    }

    /// Discretises over `h` as the exponential of the augmented matrix
    /// `[[A h, B h, 0], [0, 0, I], [0, 0, 0]]` (size `NA = N + 2 U`), whose first block row is
    /// `[phi, gamma0, gamma1]` (the state, the held input and its increment over the step in
    /// normalised time). A non-finite `h` gives NaN matrices (no panic). No heap allocation.
    pub fn new<const NA: usize>(a: &SMatrix<f64, N, N>, b: &SMatrix<f64, N, U>, h: f64) -> Self
    where
        Const<NA>: DimMin<Const<NA>, Output = Const<NA>>,
    {
        const { assert!(NA == N + 2 * U, "NA must be N + 2 U") };
        // A non-finite h, or a column sum that overflows (parameters near f64::MAX; the
        // exponential's scaling loop would not end), gives NaN matrices: the guard is
        // seatvib_augmented_exp's.
        let Some(e) = hold_exponential::<N, U, NA>(a, b, h, 1.0) else {
            return HoldDiscretisation {
                h,
                phi: SMatrix::from_element(f64::NAN),
                gamma0: SMatrix::from_element(f64::NAN),
                gamma1: SMatrix::from_element(f64::NAN),
            };
        };
        HoldDiscretisation {
            h,
            phi: e.fixed_view::<N, N>(0, 0).into_owned(),
            gamma0: e.fixed_view::<N, U>(0, N).into_owned(),
            gamma1: e.fixed_view::<N, U>(0, N + U).into_owned(),
        }
    }

    /// One step from `x` with the input going linearly from `u0` to `u1` over the step.
    pub fn step(
        &self,
        x: &SVector<f64, N>,
        u0: &SVector<f64, U>,
        u1: &SVector<f64, U>,
    ) -> SVector<f64, N> {
        self.phi * x + self.gamma0 * u0 + self.gamma1 * (u1 - u0)
    }
}

/// The state space `x' = A x + B u` of a linear mechanical system `M q'' + C q' + K q = E u`
/// with the state `x = [q; q']` (`N = 2 D`, checked at compile time):
/// `A = [[0, I], [-M^-1 K, -M^-1 C]]`, `B = [0; M^-1 E]`. `None` if M is singular.
pub fn state_space_from_second_order<const D: usize, const N: usize, const U: usize>(
    mass: &SMatrix<f64, D, D>,
    damping: &SMatrix<f64, D, D>,
    stiffness: &SMatrix<f64, D, D>,
    input: &SMatrix<f64, D, U>,
) -> Option<(SMatrix<f64, N, N>, SMatrix<f64, N, U>)> {
    const { assert!(N == 2 * D, "N must be 2 D") };
    let mass_inverse = mass.try_inverse()?;
    let mut a = SMatrix::<f64, N, N>::zeros();
    a.fixed_view_mut::<D, D>(0, D)
        .copy_from(&SMatrix::<f64, D, D>::identity());
    a.fixed_view_mut::<D, D>(D, 0)
        .copy_from(&(-(mass_inverse * stiffness)));
    a.fixed_view_mut::<D, D>(D, D)
        .copy_from(&(-(mass_inverse * damping)));
    let mut b = SMatrix::<f64, N, U>::zeros();
    b.fixed_view_mut::<D, U>(D, 0)
        .copy_from(&(mass_inverse * input));
    Some((a, b))
}

/// A linear time-invariant system `x' = A x + B u` with a bounded least-recently-used cache of
/// its discretisations, keyed by the exact bits of the step size. All storage is inline: no
/// heap allocation ever, also not on a cache miss.
#[derive(Clone, Debug)]
pub struct LinearSystem<const N: usize, const U: usize, const NA: usize> {
    a: SMatrix<f64, N, N>,
    b: SMatrix<f64, N, U>,
    keys: [Option<u64>; CACHE_CAPACITY],
    last_used: [u64; CACHE_CAPACITY],
    entries: [HoldDiscretisation<N, U>; CACHE_CAPACITY],
    clock: u64,
}

/// Number of step sizes a [`LinearSystem`] keeps discretisations for.
pub const CACHE_CAPACITY: usize = 8;

impl<const N: usize, const U: usize, const NA: usize> LinearSystem<N, U, NA>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
    Const<NA>: DimMin<Const<NA>, Output = Const<NA>>,
{
    /// The system `x' = a x + b u` with an empty cache.
    pub fn new(a: SMatrix<f64, N, N>, b: SMatrix<f64, N, U>) -> Self {
        LinearSystem {
            a,
            b,
            keys: [None; CACHE_CAPACITY],
            last_used: [0; CACHE_CAPACITY],
            entries: [HoldDiscretisation::identity(); CACHE_CAPACITY],
            clock: 0,
        }
    }

    /// The system matrix A.
    pub fn a(&self) -> &SMatrix<f64, N, N> {
        &self.a
    }

    /// The input matrix B.
    pub fn b(&self) -> &SMatrix<f64, N, U> {
        &self.b
    }

    /// The state derivative `A x + B u`.
    pub fn derivative(&self, x: &SVector<f64, N>, u: &SVector<f64, U>) -> SVector<f64, N> {
        self.a * x + self.b * u
    }

    /// The static equilibrium `x = -A^-1 B u` for a constant input, `None` if A is singular.
    pub fn equilibrium(&self, u: &SVector<f64, U>) -> Option<SVector<f64, N>> {
        self.a.lu().solve(&(-(self.b * u)))
    }

    /// The discretisation over `h`, computed on a miss (evicting the least recently used one
    /// when the cache is full).
    pub fn discretisation(&mut self, h: f64) -> &HoldDiscretisation<N, U> {
        self.clock += 1;
        let key = h.to_bits();
        let slot = match self.keys.iter().position(|k| *k == Some(key)) {
            Some(hit) => hit,
            None => {
                let slot = self
                    .keys
                    .iter()
                    .position(Option::is_none)
                    .unwrap_or_else(|| self.least_recently_used());
                self.entries[slot] = HoldDiscretisation::new::<NA>(&self.a, &self.b, h);
                self.keys[slot] = Some(key);
                slot
            }
        };
        self.last_used[slot] = self.clock;
        &self.entries[slot]
    }

    /// Advances `x` by `h` with the input going linearly from `u0` to `u1` (pass `u1 = u0` for
    /// a held input).
    pub fn step(
        &mut self,
        x: &SVector<f64, N>,
        u0: &SVector<f64, U>,
        u1: &SVector<f64, U>,
        h: f64,
    ) -> SVector<f64, N> {
        self.discretisation(h).step(x, u0, u1)
    }

    /// Number of step sizes currently cached.
    pub fn cached_step_sizes(&self) -> usize {
        self.keys.iter().filter(|k| k.is_some()).count()
    }

    fn least_recently_used(&self) -> usize {
        seatvib_augmented_exp::least_recently_used(&self.last_used)
    }
}

/// Test reference: classic fourth-order Runge-Kutta of x' = a x + b u with `n` substeps and
/// the input linear in time from `u0` to `u1` over `h` (shared by the vehicle tests).
#[cfg(test)]
pub(crate) fn rk4<const N: usize, const U: usize>(
    a: &SMatrix<f64, N, N>,
    b: &SMatrix<f64, N, U>,
    x0: &SVector<f64, N>,
    u0: &SVector<f64, U>,
    u1: &SVector<f64, U>,
    h: f64,
    n: usize,
) -> SVector<f64, N> {
    let f = |t: f64, x: &SVector<f64, N>| a * x + b * (u0 + (u1 - u0) * (t / h));
    let dt = h / n as f64;
    let mut x = *x0;
    for i in 0..n {
        let t = i as f64 * dt;
        let k1 = f(t, &x);
        let k2 = f(t + dt / 2.0, &(x + k1 * (dt / 2.0)));
        let k3 = f(t + dt / 2.0, &(x + k2 * (dt / 2.0)));
        let k4 = f(t + dt, &(x + k3 * dt));
        x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix2, Matrix2x1, Vector1, Vector2};

    #[test]
    fn an_overflowing_system_gives_nan_matrices_instead_of_hanging() {
        // found by the fuzzer (a half-car seat offset of f64::MAX): the exponential's scaling
        // loop did not end on an infinite norm
        let a = SMatrix::<f64, 1, 1>::new(-1.0);
        let b = SMatrix::<f64, 1, 1>::new(f64::MAX);
        let d = HoldDiscretisation::<1, 1>::new::<3>(&a, &b, 10.0);
        assert!(d.phi[0].is_nan() && d.gamma0[0].is_nan() && d.gamma1[0].is_nan());
    }

    #[test]
    fn scalar_first_order_hold_matches_the_closed_form() {
        // x' = -x + u, u from u0 to u1 over h: x(h) = e^-h x0 + (1 - e^-h) u0
        //   + (u1 - u0) (1 - (1 - e^-h) / h).
        let a = SMatrix::<f64, 1, 1>::new(-1.0);
        let b = SMatrix::<f64, 1, 1>::new(1.0);
        let h = 0.7;
        let d = HoldDiscretisation::<1, 1>::new::<3>(&a, &b, h);
        let e = (-h).exp();
        assert!((d.phi[0] - e).abs() < 1e-15);
        assert!((d.gamma0[0] - (1.0 - e)).abs() < 1e-15);
        assert!((d.gamma1[0] - (1.0 - (1.0 - e) / h)).abs() < 1e-15);
        let x = d.step(&Vector1::new(0.3), &Vector1::new(1.0), &Vector1::new(2.0));
        let expected = e * 0.3 + (1.0 - e) + (1.0 - (1.0 - e) / h);
        assert!((x[0] - expected).abs() < 1e-15);
    }

    #[test]
    fn oscillator_steps_match_fine_rk4_for_both_hold_orders() {
        let (k, c, m) = (2.0e4, 150.0, 3.0);
        let a = Matrix2::new(0.0, 1.0, -k / m, -c / m);
        let b = Matrix2x1::new(0.0, 1.0 / m);
        let x0 = Vector2::new(1e-3, -0.2);
        for h in [1e-4, 1e-3, 2e-2] {
            let d = HoldDiscretisation::<2, 1>::new::<4>(&a, &b, h);
            for (u0, u1) in [(5.0, 5.0), (5.0, -30.0)] {
                let (u0, u1) = (Vector1::new(u0), Vector1::new(u1));
                let exact = d.step(&x0, &u0, &u1);
                let reference = rk4(&a, &b, &x0, &u0, &u1, h, 20_000);
                let scale = reference.norm();
                assert!(
                    (exact - reference).norm() < 1e-11 * scale,
                    "h = {h}: {exact} vs {reference}"
                );
            }
        }
    }

    #[test]
    fn non_finite_step_gives_nan_not_a_panic() {
        let d = HoldDiscretisation::<2, 1>::new::<4>(
            &Matrix2::new(0.0, 1.0, -1.0, 0.0),
            &Matrix2x1::new(0.0, 1.0),
            f64::NAN,
        );
        assert!(d.phi.iter().all(|v| v.is_nan()));
    }

    #[test]
    fn cache_keeps_at_most_its_capacity_and_reuses_entries() {
        let mut sys = LinearSystem::<2, 1, 4>::new(
            Matrix2::new(0.0, 1.0, -4.0, -0.1),
            Matrix2x1::new(0.0, 1.0),
        );
        let first = *sys.discretisation(1e-3);
        assert_eq!(sys.cached_step_sizes(), 1);
        assert_eq!(*sys.discretisation(1e-3), first);
        assert_eq!(sys.cached_step_sizes(), 1);
        for i in 0..20 {
            sys.discretisation(1e-3 * (i + 2) as f64);
        }
        assert_eq!(sys.cached_step_sizes(), CACHE_CAPACITY);
        let again = *sys.discretisation(1e-3);
        assert_eq!(again, first);
    }

    #[test]
    fn equilibrium_solves_the_static_problem() {
        let sys = LinearSystem::<2, 1, 4>::new(
            Matrix2::new(0.0, 1.0, -4.0, -0.1),
            Matrix2x1::new(0.0, 2.0),
        );
        let x = sys.equilibrium(&Vector1::new(3.0)).expect("regular");
        assert!((x[0] - 1.5).abs() < 1e-15 && x[1].abs() < 1e-15);
    }
}
