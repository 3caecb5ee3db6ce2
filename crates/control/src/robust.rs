//! Robust eigenstructure assignment of the Tits-Yang class for complex-conjugate pole pairs.
//!
//! Every closed-loop eigenvector for the pole p lies in the admissible subspace
//! S(p) = range [G(p); p G(p)] (G as in modal placement), of dimension 3. The real matrix
//! X = [Re x_1, Im x_1, ..., Re x_5, Im x_5] of unit eigenvectors x_k in S(p_k) is driven to a
//! maximum of |det X| (a well-conditioned eigenvector matrix) by coordinate ascent: one pair at
//! a time, with the other eight columns fixed, the pair is replaced by the optimal unit vector
//! of S(p_k) (Tits & Yang 1996, section on complex pairs). Each update cannot decrease
//! |det X|; sweeps stop when the relative change of |det X| falls below `RTOL`.

use nalgebra::{Complex, SMatrix, SVector, SymmetricEigen};
use seatvib_model::LinearModel;

use crate::linalg::{
    cplx, fmt_c, g_matrix, gain_from_eigenvectors, modulus, CMat, C64, EPS, MAX_NITER,
};
use crate::modal::upper;
use crate::{check_explicit_poles, DesignError};

/// Stop sweeping when one sweep changes |det X| by less than this, relatively.
const RTOL: f64 = 1e-12;
/// Upper limit on sweeps over the five pairs.
const MAX_SWEEPS: usize = 2000;

/// Outcome of the iteration (the diagnostics are read by the tests).
#[derive(Clone, Copy, Debug)]
#[cfg_attr(not(test), allow(dead_code))]
pub(crate) struct RobustRun {
    pub gain: SMatrix<f64, 3, 10>,
    /// |det X| of the normalised real eigenvector matrix at the end.
    pub det: f64,
    /// |det X| of the starting guess.
    pub det_start: f64,
    pub sweeps: usize,
}

pub(crate) fn robust_run(model: &LinearModel, poles: &[C64; 10]) -> Result<RobustRun, DesignError> {
    robust_run_with(model, poles, RTOL, MAX_SWEEPS, None)
}

/// [`robust_run`] with explicit stopping rule.
pub(crate) fn robust_run_with(
    model: &LinearModel,
    poles: &[C64; 10],
    rtol: f64,
    max_sweeps: usize,
    start: Option<&[CMat<3, 1>; 5]>,
) -> Result<RobustRun, DesignError> {
    crate::linalg::check_model(model)?;
    let poles = check_explicit_poles(poles)?;
    let up = upper(&poles);
    let (m, c, k, s) = (
        cplx(&model.m),
        cplx(&model.c),
        cplx(&model.k),
        cplx(&model.s),
    );

    // Orthonormal bases Q_k of S(p_k) with [G; pG] = Q_k R_k.
    let mut bases = [CMat::<10, 3>::zeros(); 5];
    let mut rs = [CMat::<3, 3>::zeros(); 5];
    for (i, p) in up.iter().enumerate() {
        let g = g_matrix(&m, &c, &k, &s, *p)?;
        let mut n = CMat::<10, 3>::zeros();
        n.fixed_rows_mut::<5>(0).copy_from(&g);
        n.fixed_rows_mut::<5>(5).copy_from(&(g * *p));
        let qr = n.qr();
        bases[i] = qr.q();
        rs[i] = qr.r();
        let rd = (0..3).map(|j| modulus(rs[i][(j, j)]));
        let (rmin, rmax) = rd.fold((f64::INFINITY, 0.0_f64), |(a, b), x| (a.min(x), b.max(x)));
        if !(rmin > 1e-12 * rmax) {
            return Err(DesignError::new(format!(
                "robust placement: the admissible eigenvector space of pole {} is rank deficient",
                fmt_c(*p)
            )));
        }
    }

    // Start: the normalised sum of the basis vectors of each space (complex, generic).
    let mut xs = [SVector::<C64, 10>::zeros(); 5];
    // (Tests may pass other starting coordinates c_k, x_k = Q_k c_k.)
    for (kk, (x, q)) in xs.iter_mut().zip(bases.iter()).enumerate() {
        let coords = match start {
            Some(s) => s[kk],
            None => CMat::<3, 1>::from_element(Complex::new(1.0, 0.0)),
        };
        *x = (q * coords).normalize();
    }
    let det_start = real_det(&xs);
    let mut det = det_start;
    let mut sweeps = 0;
    while sweeps < max_sweeps {
        sweeps += 1;
        let before = det;
        for (kk, q) in bases.iter().enumerate() {
            update_pair(q, &mut xs, kk)?;
        }
        det = real_det(&xs);
        if !det.is_finite() {
            return Err(DesignError::new(
                "robust placement: the eigenvector iteration produced non-finite values",
            ));
        }
        if det > 0.0 && ((det - before) / det).abs() < rtol {
            break;
        }
    }

    // z_k with x_k = [G; pG] z_k: x_k = Q_k c_k, c_k = Q_k^H x_k, z_k = R_k^-1 c_k.
    let mut v = CMat::<10, 10>::zeros();
    let mut w = CMat::<3, 10>::zeros();
    for kk in 0..5 {
        let cvec = bases[kk].adjoint() * xs[kk];
        let z = rs[kk].solve_upper_triangular(&cvec).ok_or_else(|| {
            DesignError::new(format!(
                "robust placement: pole {}: singular triangular factor",
                fmt_c(up[kk])
            ))
        })?;
        let x = bases[kk] * cvec;
        v.set_column(2 * kk, &x);
        v.set_column(2 * kk + 1, &x.map(|e| e.conj()));
        w.set_column(2 * kk, &z);
        w.set_column(2 * kk + 1, &z.map(|e| e.conj()));
    }
    let gain = gain_from_eigenvectors(&v, &w)?;
    Ok(RobustRun {
        gain,
        det,
        det_start,
        sweeps,
    })
}

/// |det [Re x_1, Im x_1, ..., Re x_5, Im x_5]|.
fn real_det(xs: &[SVector<C64, 10>; 5]) -> f64 {
    real_matrix(xs).determinant().abs()
}

fn real_matrix(xs: &[SVector<C64, 10>; 5]) -> SMatrix<f64, 10, 10> {
    let mut x = SMatrix::<f64, 10, 10>::zeros();
    for (k, v) in xs.iter().enumerate() {
        x.set_column(2 * k, &v.map(|e| e.re));
        x.set_column(2 * k + 1, &v.map(|e| e.im));
    }
    x
}

/// One Tits-Yang complex-pair step: with the other eight real columns fixed, replace x_k by
/// the unit vector of its admissible space that maximises |det X|.
///
/// With a, b an orthonormal basis of the orthogonal complement of the other columns,
/// |det X| is proportional to |det [a b]^T [Re x, Im x]| = |x^H H x| / 2 with the Hermitian
/// H = j (a b^T - b a^T). For x = Q c (||c|| = 1) the optimum is the eigenvector of
/// Q^H H Q of largest |eigenvalue|; its phase is aligned with the current x (|det X| does
/// not depend on it). If the two largest eigenvalues are equal with the same sign, the
/// current x is projected onto their common eigenspace instead (all of it is optimal).
fn update_pair(
    q: &CMat<10, 3>,
    xs: &mut [SVector<C64, 10>; 5],
    k: usize,
) -> Result<(), DesignError> {
    let mut others = real_matrix(xs);
    others.column_mut(2 * k).fill(0.0);
    others.column_mut(2 * k + 1).fill(0.0);
    if others.iter().any(|e| !e.is_finite()) {
        return Err(DesignError::new(
            "robust placement: the eigenvector iteration produced non-finite values",
        ));
    }
    let svd = nalgebra::SVD::try_new(others, true, false, EPS, MAX_NITER).ok_or_else(|| {
        DesignError::new("robust placement: SVD of the eigenvector matrix did not converge")
    })?;
    let u = svd.u.as_ref().expect("SVD computed with U");
    // Singular values are sorted descending; the last two (zero) span the complement.
    let a = u.column(8).into_owned();
    let b = u.column(9).into_owned();
    let h_real = a * b.transpose() - b * a.transpose();
    let h = cplx(&h_real) * Complex::new(0.0, 1.0);
    let hq = q.adjoint() * h * q;
    // Hermitian up to rounding: symmetrise.
    let hq = (hq + hq.adjoint()) * Complex::new(0.5, 0.0);
    let eig = SymmetricEigen::try_new(hq, EPS, MAX_NITER).ok_or_else(|| {
        DesignError::new("robust placement: Hermitian eigenproblem did not converge")
    })?;
    let mut idx = [0usize, 1, 2];
    idx.sort_by(|&i, &j| {
        eig.eigenvalues[j]
            .abs()
            .partial_cmp(&eig.eigenvalues[i].abs())
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    let (l1, l2) = (eig.eigenvalues[idx[0]], eig.eigenvalues[idx[1]]);
    let old = xs[k];
    let c_old = q.adjoint() * old;
    let c_new = if (l1 - l2).abs() <= 1e-10 * l1.abs() {
        // Degenerate optimum: keep as much of the current vector as possible.
        let e1 = eig.eigenvectors.column(idx[0]).into_owned();
        let e2 = eig.eigenvectors.column(idx[1]).into_owned();
        let proj = e1 * e1.dotc(&c_old) + e2 * e2.dotc(&c_old);
        if proj.norm() > 1e-8 {
            proj
        } else {
            e1
        }
    } else {
        let e1 = eig.eigenvectors.column(idx[0]).into_owned();
        let ph = e1.dotc(&c_old);
        if modulus(ph) > 0.0 {
            e1 * (ph / modulus(ph))
        } else {
            e1
        }
    };
    let n = c_new.norm();
    if !(n > 0.0) || !n.is_finite() {
        return Err(DesignError::new(
            "robust placement: degenerate eigenvector update",
        ));
    }
    xs[k] = q * (c_new / Complex::new(n, 0.0));
    Ok(())
}

/// Robust eigenstructure assignment (Tits-Yang class, complex-conjugate pairs).
///
/// Accepts the same pole sets as [`check_explicit_poles`]. Chooses the closed-loop
/// eigenvectors inside their admissible subspaces to make the eigenvector matrix as well
/// conditioned as possible (maximal |det| of the normalised real eigenvector matrix), then
/// K = -Re(W V^-1) as in modal placement. This is the comparison design of docs/controller.md
/// section 1 ("well-conditioned is not well-isolating"), not the default. The achieved poles
/// are verified by [`crate::design`], not here.
pub fn robust_placement(
    model: &LinearModel,
    poles: &[Complex<f64>; 10],
) -> Result<SMatrix<f64, 3, 10>, DesignError> {
    robust_run(model, poles).map(|r| r.gain)
}
