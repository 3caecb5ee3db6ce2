//! The discrete algebraic Riccati equation, solved by the structure-preserving doubling
//! algorithm (SDA), on nalgebra fixed-size matrices (no LAPACK).
//!
//! The equation (control form, the one of `scipy.linalg.solve_discrete_are(a, b, q, r)`):
//! ```text
//! X = A^T X A - A^T X B (R + B^T X B)^-1 B^T X A + Q
//! ```
//! The filter (Kalman) form P = F P F^T - F P H^T (H P H^T + R)^-1 H P F^T + Q is the same
//! equation with A = F^T, B = H^T.
//!
//! SDA (Chu, Fan, Lin, "A structure-preserving doubling algorithm for continuous-time algebraic
//! Riccati equations", and its discrete-time form, Lin & Xu 2006): with G = B R^-1 B^T,
//! ```text
//! A_0 = A, G_0 = G, H_0 = Q,  W_k = I + G_k H_k,
//! A_{k+1} = A_k W_k^-1 A_k,  G_{k+1} = G_k + A_k W_k^-1 G_k A_k^T,
//! H_{k+1} = H_k + A_k^T H_k W_k^-1 A_k  ->  X (quadratically).
//! ```
//! It converges to the stabilizing solution when one exists (A, B stabilizable, (A, Q)
//! detectable on the unit circle). The result is verified: the relative residual of the
//! equation and the spectral radius of the closed loop A - B K, K = (R + B^T X B)^-1 B^T X A.

use nalgebra::SMatrix;

use crate::DesignError;

/// Iteration cap of the doubling (each step squares the closed-loop spectral radius: 60 steps
/// reach radius^(2^60), far beyond any stable loop).
const MAX_DOUBLINGS: usize = 60;
/// Relative change of X at which the doubling has converged.
const CONVERGED: f64 = 1e-15;
/// Largest accepted relative residual of the equation.
const MAX_RESIDUAL: f64 = 1e-9;

/// Solves `a x = b` for square `a` by LU with partial pivoting; `None` if `a` is singular to
/// working precision (a pivot below 1e-300 or relative to the largest entry 1e-15).
pub fn lu_solve<const N: usize, const M: usize>(
    a: &SMatrix<f64, N, N>,
    b: &SMatrix<f64, N, M>,
) -> Option<SMatrix<f64, N, M>> {
    let mut lu = *a;
    let mut x = *b;
    let scale = a.amax();
    if !(scale.is_finite() && scale > 0.0) {
        return None;
    }
    for col in 0..N {
        let mut pivot = col;
        for row in col + 1..N {
            if lu[(row, col)].abs() > lu[(pivot, col)].abs() {
                pivot = row;
            }
        }
        let p = lu[(pivot, col)];
        if !(p.abs() > 1e-15 * scale) {
            return None;
        }
        if pivot != col {
            lu.swap_rows(pivot, col);
            x.swap_rows(pivot, col);
        }
        for row in col + 1..N {
            let f = lu[(row, col)] / p;
            if f == 0.0 {
                continue;
            }
            lu[(row, col)] = f;
            for k in col + 1..N {
                lu[(row, k)] -= f * lu[(col, k)];
            }
            for k in 0..M {
                x[(row, k)] -= f * x[(col, k)];
            }
        }
    }
    for col in (0..N).rev() {
        let p = lu[(col, col)];
        for k in 0..M {
            let mut s = x[(col, k)];
            for j in col + 1..N {
                s -= lu[(col, j)] * x[(j, k)];
            }
            x[(col, k)] = s / p;
        }
    }
    Some(x)
}

/// Spectral radius of `a` estimated from above by repeated squaring: the smallest
/// ||a^(2^k)||^(1/2^k) over k = 0..40 (Frobenius norm, rescaled each step so nothing
/// overflows). Converges to the spectral radius; used to check that a closed loop is stable.
pub fn spectral_radius_bound<const N: usize>(a: &SMatrix<f64, N, N>) -> f64 {
    let mut m = *a;
    let mut log_scale = 0.0_f64; // a^(2^k) = exp(log_scale) m
    let mut best = f64::INFINITY;
    let mut power = 1.0_f64;
    for _ in 0..=40 {
        let n = m.norm();
        if !(n.is_finite()) {
            return f64::NAN;
        }
        if n == 0.0 {
            return 0.0;
        }
        best = best.min(libm::exp((libm::log(n) + log_scale) / power));
        m /= n;
        log_scale = 2.0 * (log_scale + libm::log(n));
        m = m * m;
        power *= 2.0;
    }
    best
}

/// The stabilizing solution X of `X = A^T X A - A^T X B (R + B^T X B)^-1 B^T X A + Q`
/// (`q` symmetric positive semidefinite, `r` symmetric positive definite), as
/// `scipy.linalg.solve_discrete_are(a, b, q, r)` defines it.
///
/// Doubling (SDA) first; if it breaks down (badly scaled problems: a singular I + G H) the
/// Riccati recursion X <- A^T X A - ... + Q from X = Q until its gain stabilizes the loop.
/// Then Hewer's Newton refinement: with K = (R + B^T X B)^-1 B^T X A and Acl = A - B K, X
/// solves the Stein equation X = Acl^T X Acl + Q + K^T R K (squared Smith iteration, no
/// inverse), until X stops changing (quadratic convergence). Refuses non-finite input, a
/// singular `r`, a relative residual above 1e-9 (relative to the terms of the equation) and a
/// closed loop A - B K that is not stable (each with a message saying which). Allocates
/// nothing (fixed-size matrices on the stack).
pub fn solve_discrete_are<const N: usize, const M: usize>(
    a: &SMatrix<f64, N, N>,
    b: &SMatrix<f64, N, M>,
    q: &SMatrix<f64, N, N>,
    r: &SMatrix<f64, M, M>,
) -> Result<SMatrix<f64, N, N>, DesignError> {
    let finite = a.iter().chain(b.iter()).chain(q.iter()).chain(r.iter());
    if !finite.into_iter().all(|v| v.is_finite()) {
        return Err(DesignError::new(
            "Riccati equation: A, B, Q or R has non-finite entries",
        ));
    }
    if lu_solve(r, &SMatrix::<f64, M, M>::identity()).is_none() {
        return Err(DesignError::new(
            "Riccati equation: R is singular (every noise variance must be > 0)",
        ));
    }
    let q = (q + q.transpose()) * 0.5;
    let r = (r + r.transpose()) * 0.5;
    // Output scaling (X is invariant): unit diagonal R.
    let e = SMatrix::<f64, M, M>::from_diagonal(&r.diagonal().map(|v| 1.0 / v.abs().sqrt()));
    let (b, r) = (b * e, e * r * e);
    let first = match doubling(a, &b, &q, &r) {
        Some(x) if stabilizes(a, &b, &r, &x) => x,
        _ => recursion(a, &b, &q, &r).ok_or_else(|| {
            DesignError::new(
                "Riccati equation: no stabilizing solution found (an unstable or marginal mode \
                 that the measurements or the inputs do not reach)",
            )
        })?,
    };
    // State scaling X = T X' T with T = sqrt(diag X): the refinement and the checks run on a
    // problem whose solution has a unit diagonal (A' = T A T^-1, B' = T B, Q' = T^-1 Q T^-1).
    let largest = first.diagonal().amax();
    let t = first
        .diagonal()
        .map(|v| v.max(1e-30 * largest).max(f64::MIN_POSITIVE).sqrt());
    let (tm, tinv) = (
        SMatrix::<f64, N, N>::from_diagonal(&t),
        SMatrix::<f64, N, N>::from_diagonal(&t.map(|v| 1.0 / v)),
    );
    let (a, b, q) = (tm * a * tinv, tm * b, tinv * q * tinv);
    let x = refine(&a, &b, &q, &r, tinv * first * tinv);
    // Verification (scaled problem): residual and closed-loop stability.
    let k = gain(&a, &b, &r, &x)
        .ok_or_else(|| DesignError::new("Riccati equation: R + B^T X B is singular"))?;
    let axa = a.transpose() * x * a;
    let residual = axa - a.transpose() * x * b * k + q - x;
    let scale = axa.norm() + q.norm() + x.norm();
    let rel = residual.norm() / scale.max(f64::MIN_POSITIVE);
    if !(rel <= MAX_RESIDUAL) {
        return Err(DesignError::new(format!(
            "Riccati equation: the solution's relative residual is {rel:.3e} (> 1e-9)"
        )));
    }
    let radius = spectral_radius_bound(&(a - b * k));
    if !(radius < 1.0) {
        return Err(DesignError::new(format!(
            "Riccati equation: the solution does not stabilize the loop (spectral radius \
             {radius:.6})"
        )));
    }
    let x = tm * x * tm;
    Ok(x)
}

/// True if the gain of `x` stabilizes A - B K.
fn stabilizes<const N: usize, const M: usize>(
    a: &SMatrix<f64, N, N>,
    b: &SMatrix<f64, N, M>,
    r: &SMatrix<f64, M, M>,
    x: &SMatrix<f64, N, N>,
) -> bool {
    gain(a, b, r, x).is_some_and(|k| spectral_radius_bound(&(a - b * k)) < 1.0)
}

/// K = (R + B^T X B)^-1 B^T X A, or `None` if R + B^T X B is singular.
fn gain<const N: usize, const M: usize>(
    a: &SMatrix<f64, N, N>,
    b: &SMatrix<f64, N, M>,
    r: &SMatrix<f64, M, M>,
    x: &SMatrix<f64, N, N>,
) -> Option<SMatrix<f64, M, N>> {
    let s = r + b.transpose() * x * b;
    lu_solve(&s, &(b.transpose() * x * a))
}

/// The doubling iteration (module doc); `None` if it breaks down or does not converge.
fn doubling<const N: usize, const M: usize>(
    a: &SMatrix<f64, N, N>,
    b: &SMatrix<f64, N, M>,
    q: &SMatrix<f64, N, N>,
    r: &SMatrix<f64, M, M>,
) -> Option<SMatrix<f64, N, N>> {
    let r_inv_bt = lu_solve(r, &b.transpose())?;
    let identity = SMatrix::<f64, N, N>::identity();
    let mut ak = *a;
    let mut gk = b * r_inv_bt;
    gk = (gk + gk.transpose()) * 0.5;
    let mut hk = *q;
    for _ in 0..MAX_DOUBLINGS {
        let w = identity + gk * hk;
        let w_inv_a = lu_solve(&w, &ak)?;
        let w_inv_g = lu_solve(&w, &gk)?;
        let h_next = hk + ak.transpose() * hk * w_inv_a;
        let g_next = gk + ak * w_inv_g * ak.transpose();
        ak *= w_inv_a;
        let h_next = (h_next + h_next.transpose()) * 0.5;
        gk = (g_next + g_next.transpose()) * 0.5;
        let change = (h_next - hk).norm();
        let size = h_next.norm();
        hk = h_next;
        if !(size.is_finite() && ak.iter().all(|v| v.is_finite())) {
            return None;
        }
        if change <= CONVERGED * size || ak.norm() <= CONVERGED {
            return Some(hk);
        }
    }
    None
}

/// The Riccati recursion from X = Q until its gain stabilizes A - B K (checked every 16
/// steps, at most 2000 steps); `None` if it never does.
fn recursion<const N: usize, const M: usize>(
    a: &SMatrix<f64, N, N>,
    b: &SMatrix<f64, N, M>,
    q: &SMatrix<f64, N, N>,
    r: &SMatrix<f64, M, M>,
) -> Option<SMatrix<f64, N, N>> {
    let mut x = *q;
    for step in 0..2000 {
        let k = gain(a, b, r, &x)?;
        if step % 16 == 15 && stabilizes(a, b, r, &x) {
            return Some(x);
        }
        // Joseph-like form: (A - B K)^T X (A - B K) + K^T R K + Q, symmetric and >= 0
        let acl = a - b * k;
        let next = acl.transpose() * x * acl + k.transpose() * r * k + q;
        x = (next + next.transpose()) * 0.5;
        if !x.iter().all(|v| v.is_finite()) {
            return None;
        }
    }
    None
}

/// Hewer's Newton iteration from a stabilizing `x` (module doc), at most 12 steps.
fn refine<const N: usize, const M: usize>(
    a: &SMatrix<f64, N, N>,
    b: &SMatrix<f64, N, M>,
    q: &SMatrix<f64, N, N>,
    r: &SMatrix<f64, M, M>,
    mut x: SMatrix<f64, N, N>,
) -> SMatrix<f64, N, N> {
    for _ in 0..12 {
        let Some(k) = gain(a, b, r, &x) else {
            return x;
        };
        let acl = a - b * k;
        if !(spectral_radius_bound(&acl) < 1.0) {
            return x;
        }
        let w = q + k.transpose() * r * k;
        let Some(next) = stein(&acl, &w) else {
            return x;
        };
        let change = (next - x).norm();
        let size = next.norm();
        x = next;
        if !(change > 1e-15 * size) {
            break;
        }
    }
    x
}

/// X = Acl^T X Acl + W for a stable Acl, by the squared Smith iteration
/// (S <- S + M^T S M, M <- M M from S = W, M = Acl); `None` if it does not converge.
fn stein<const N: usize>(
    acl: &SMatrix<f64, N, N>,
    w: &SMatrix<f64, N, N>,
) -> Option<SMatrix<f64, N, N>> {
    let mut s = *w;
    let mut m = *acl;
    for _ in 0..MAX_DOUBLINGS {
        let next = s + m.transpose() * s * m;
        let next = (next + next.transpose()) * 0.5;
        let change = (next - s).norm();
        s = next;
        m = m * m;
        if !s.iter().all(|v| v.is_finite()) {
            return None;
        }
        if change <= 1e-17 * s.norm() || m.norm() <= 1e-17 {
            return Some(s);
        }
    }
    None
}

/// The steady-state Kalman predictor of `z+ = F z + w, y = H z + v` (cov w = `q`, cov v =
/// `r`): the a-priori error covariance P (the stabilizing solution of
/// P = F P F^T - F P H^T (H P H^T + R)^-1 H P F^T + Q) and the gain
/// L = F P H^T (H P H^T + R)^-1 of `z+ = F z + ... + L (y - H z)`; F - L H is stable.
pub fn kalman_predictor<const N: usize, const M: usize>(
    f: &SMatrix<f64, N, N>,
    h: &SMatrix<f64, M, N>,
    q: &SMatrix<f64, N, N>,
    r: &SMatrix<f64, M, M>,
) -> Result<(SMatrix<f64, N, N>, SMatrix<f64, N, M>), DesignError> {
    let p = solve_discrete_are(&f.transpose(), &h.transpose(), q, r)?;
    let s = h * p * h.transpose() + r;
    // L = F P H^T S^-1  <=>  S L^T = H P F^T (S symmetric)
    let lt = lu_solve(&s, &(h * p * f.transpose()))
        .ok_or_else(|| DesignError::new("Kalman gain: H P H^T + R is singular"))?;
    Ok((p, lt.transpose()))
}
