//! Modal placement (docs/controller.md section 4): closed-loop eigenvectors as close as the
//! actuators allow, in the mass-weighted norm, to the body's own damped mode shapes.

use nalgebra::{Complex, SMatrix, SVector};
use seatvib_model::LinearModel;

use crate::linalg::{
    cplx, csvd, fmt_c, g_matrix, gain_from_eigenvectors, modulus, null_vector, CMat, C64,
};
use crate::{check_explicit_poles, DesignError};

/// The five damped open-loop modes: upper-half-plane eigenvalues of A (ordered as
/// `LinearModel::open_loop_poles`, by |lambda|) and the position part of their eigenvectors.
pub(crate) fn open_loop_modes(
    model: &LinearModel,
) -> Result<([C64; 5], [SVector<C64, 5>; 5]), DesignError> {
    let ol = open_loop_pairs(model)?;
    let mut shapes = [SVector::<C64, 5>::zeros(); 5];
    for (i, (lam, shape)) in ol.iter().zip(shapes.iter_mut()).enumerate() {
        let v = null_vector(
            &model.a,
            *lam,
            &format!("damped eigenvector of open-loop mode {}", i + 1),
        )?;
        *shape = v.fixed_rows::<5>(0).into_owned();
        if !(shape.norm() > 1e-12 * v.norm()) {
            return Err(DesignError::new(format!(
                "open-loop mode {} ({}) has no position component",
                i + 1,
                fmt_c(*lam)
            )));
        }
    }
    Ok((ol, shapes))
}

/// The upper-half-plane member of each of the five open-loop eigenvalue pairs, checked.
pub(crate) fn open_loop_pairs(model: &LinearModel) -> Result<[C64; 5], DesignError> {
    let poles = model.open_loop_poles();
    let mut out = [Complex::new(0.0, 0.0); 5];
    for (i, o) in out.iter_mut().enumerate() {
        let (p, q) = (poles[2 * i], poles[2 * i + 1]);
        let tol = 1e-9 * modulus(p);
        if !(p.re.is_finite() && p.im.is_finite()) {
            return Err(DesignError::new(format!(
                "open-loop mode {}: eigenvalue {} is not finite",
                i + 1,
                fmt_c(p)
            )));
        }
        if !(p.im > tol) || !(modulus(q - p.conj()) <= tol) {
            return Err(DesignError::new(format!(
                "open-loop mode {}: eigenvalues {} and {} are not a complex-conjugate pair \
                 (an overdamped mode); the pole rule and modal placement need five oscillatory \
                 open-loop modes",
                i + 1,
                fmt_c(p),
                fmt_c(q)
            )));
        }
        *o = p;
    }
    Ok(out)
}

/// Modal gain for the upper-half-plane poles `poles[i]` (matched to mode i) and target
/// position shapes `targets[i]` (any scaling or phase).
pub(crate) fn modal_gain_with_targets(
    model: &LinearModel,
    poles: &[C64; 5],
    targets: &[SVector<C64, 5>; 5],
) -> Result<SMatrix<f64, 3, 10>, DesignError> {
    let chol = model.m.cholesky().ok_or_else(|| {
        DesignError::new(
            "the mass matrix M is not symmetric positive definite (no Cholesky factor)",
        )
    })?;
    let lt = cplx(&chol.l().transpose());
    let (m, c, k, s) = (
        cplx(&model.m),
        cplx(&model.c),
        cplx(&model.k),
        cplx(&model.s),
    );
    let mut v = CMat::<10, 10>::zeros();
    let mut w = CMat::<3, 10>::zeros();
    for (i, (p, target)) in poles.iter().zip(targets.iter()).enumerate() {
        let g = g_matrix(&m, &c, &k, &s, *p)?;
        // minimise || L^T (G z - v_i) ||_2 over z in C^3
        let a = lt * g;
        let b = lt * target;
        let what = format!("mass-weighted fit for pole {} (mode {})", fmt_c(*p), i + 1);
        let sv = csvd!(a, what)?;
        let (smax, smin) = (sv.singular_values[0], sv.singular_values[2]);
        if !(smin > 1e-12 * smax) {
            return Err(DesignError::new(format!(
                "{what}: the admissible eigenvector space is rank deficient"
            )));
        }
        let z = sv
            .solve(&b, 0.0)
            .map_err(|e| DesignError::new(format!("{what}: {e}")))?;
        let phi = g * z;
        if !(phi.norm() > 1e-12 * target.norm()) {
            return Err(DesignError::new(format!(
                "{what}: the target mode shape is orthogonal to every achievable eigenvector"
            )));
        }
        let col = stack(&phi, *p);
        v.set_column(2 * i, &col);
        v.set_column(2 * i + 1, &col.map(|x| x.conj()));
        w.set_column(2 * i, &z);
        w.set_column(2 * i + 1, &z.map(|x| x.conj()));
    }
    gain_from_eigenvectors(&v, &w)
}

/// [phi; p phi]: the state eigenvector of a second-order eigen-pair.
pub(crate) fn stack(phi: &SVector<C64, 5>, p: C64) -> SVector<C64, 10> {
    let mut col = SVector::<C64, 10>::zeros();
    col.fixed_rows_mut::<5>(0).copy_from(phi);
    col.fixed_rows_mut::<5>(5).copy_from(&(phi * p));
    col
}

/// Modal placement, docs/controller.md section 4.
///
/// `poles` is any valid set for [`check_explicit_poles`]; after canonical ordering (by |p|
/// ascending) the i-th upper-half-plane pole is assigned to the i-th open-loop mode (modes
/// ordered by |lambda|). For each pole p_i the achievable position eigenvectors are
/// G(p_i) z with G(p) = (p^2 M + p C + K)^-1 S; z_i minimises the mass-weighted distance
/// ||L^T (G z - v_i)||_2 (M = L L^T) to the position part v_i of the damped open-loop
/// eigenvector of mode i. With V = [phi_i; p_i phi_i] (and conjugates) and W = (z_i) (and
/// conjugates), K = -Re(W V^-1). The gain does not depend on the scaling or phase of the
/// eigenvectors. This function does not verify the achieved poles; [`crate::design`] does.
pub fn modal_placement(
    model: &LinearModel,
    poles: &[Complex<f64>; 10],
) -> Result<SMatrix<f64, 3, 10>, DesignError> {
    crate::linalg::check_model(model)?;
    let poles = check_explicit_poles(poles)?;
    let (_, shapes) = open_loop_modes(model)?;
    modal_gain_with_targets(model, &upper(&poles), &shapes)
}

/// The upper-half-plane members of a canonical pole set.
pub(crate) fn upper(poles: &[C64; 10]) -> [C64; 5] {
    let mut out = [Complex::new(0.0, 0.0); 5];
    for (i, o) in out.iter_mut().enumerate() {
        *o = poles[2 * i];
    }
    out
}
