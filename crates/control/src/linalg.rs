//! Small dense linear-algebra helpers on nalgebra fixed-size types (private).

use nalgebra::{Complex, SMatrix, SVector, Schur};
use seatvib_model::LinearModel;

use crate::DesignError;

/// Complex scalar.
pub(crate) type C64 = Complex<f64>;

/// `|z|` by the pure-Rust `libm::hypot`: num-complex's `norm` calls the platform's C `hypot`
/// (glibc, msvcrt and libSystem differ by an ulp), and the design's poles and gains must be
/// the same numbers on every platform.
#[inline]
pub(crate) fn modulus(z: C64) -> f64 {
    libm::hypot(z.re, z.im)
}
/// Fixed-size complex matrix.
pub(crate) type CMat<const R: usize, const C: usize> = SMatrix<C64, R, C>;

/// Convergence tolerance handed to nalgebra's iterative decompositions.
pub(crate) const EPS: f64 = f64::EPSILON;
/// Iteration cap of nalgebra's iterative decompositions (0 would mean "forever").
pub(crate) const MAX_NITER: usize = 10_000;
/// A matrix whose smallest/largest singular value ratio is below this is treated as singular.
pub(crate) const SINGULAR_RCOND: f64 = 1e-13;

pub(crate) fn cplx<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> CMat<R, C> {
    m.map(|x| Complex::new(x, 0.0))
}

/// Formats a complex number the way error messages print poles.
pub(crate) fn fmt_c(z: C64) -> String {
    if z.im >= 0.0 {
        format!("{:.6} + {:.6}j", z.re, z.im)
    } else {
        format!("{:.6} - {:.6}j", z.re, -z.im)
    }
}

/// True when every entry of a complex matrix is finite.
pub(crate) fn all_finite<const R: usize, const C: usize>(m: &CMat<R, C>) -> bool {
    m.iter().all(|z| z.re.is_finite() && z.im.is_finite())
}

/// Complex SVD (both factors, singular values descending) of a square fixed-size matrix, or
/// an error naming `what`.
macro_rules! csvd {
    ($m:expr, $what:expr) => {{
        let m = $m;
        if !$crate::linalg::all_finite(&m) {
            Err($crate::DesignError::new(format!(
                "{}: the matrix has non-finite entries",
                $what
            )))
        } else {
            nalgebra::SVD::try_new(
                m,
                true,
                true,
                $crate::linalg::EPS,
                $crate::linalg::MAX_NITER,
            )
            .ok_or_else(|| {
                $crate::DesignError::new(format!(
                    "{}: the singular value decomposition did not converge",
                    $what
                ))
            })
        }
    }};
}
pub(crate) use csvd;

/// Checks that the model matrices the design uses are finite.
pub(crate) fn check_model(model: &LinearModel) -> Result<(), DesignError> {
    let finite = model.m.iter().all(|x| x.is_finite())
        && model.c.iter().all(|x| x.is_finite())
        && model.k.iter().all(|x| x.is_finite())
        && model.s.iter().all(|x| x.is_finite())
        && model.a.iter().all(|x| x.is_finite())
        && model.bu.iter().all(|x| x.is_finite());
    if finite {
        Ok(())
    } else {
        Err(DesignError::new(
            "the model matrices (M, C, K, S, A or Bu) contain non-finite entries",
        ))
    }
}

/// G(p) = (p^2 M + p C + K)^-1 S: every achievable closed-loop position eigenvector for the
/// pole p is G(p) z. Refuses a p at which the dynamic stiffness is (numerically) singular,
/// i.e. a requested pole on top of a fixed-input-zero / unactuated open-loop eigenvalue.
pub(crate) fn g_matrix(
    m: &CMat<5, 5>,
    c: &CMat<5, 5>,
    k: &CMat<5, 5>,
    s: &CMat<5, 3>,
    p: C64,
) -> Result<CMat<5, 3>, DesignError> {
    let d = m * (p * p) + c * p + k;
    let sv = csvd!(d, format!("dynamic stiffness at pole {}", fmt_c(p)))?;
    let smax = sv.singular_values[0];
    let smin = sv.singular_values[4];
    if !(smin > SINGULAR_RCOND * smax) {
        return Err(DesignError::new(format!(
            "pole {}: the dynamic stiffness p^2 M + p C + K is singular there (reciprocal \
             condition {:.3e}); the pole sits on an open-loop eigenvalue that the actuators \
             cannot move in this formulation, choose a different pole",
            fmt_c(p),
            smin / smax
        )));
    }
    let lu = d.lu();
    lu.solve(s).ok_or_else(|| {
        DesignError::new(format!(
            "pole {}: the dynamic stiffness p^2 M + p C + K could not be factorised",
            fmt_c(p)
        ))
    })
}

/// Unit null vector of (A - lambda I) (the right singular vector of the smallest singular
/// value): the eigenvector of A for the eigenvalue lambda.
pub(crate) fn null_vector(
    a: &SMatrix<f64, 10, 10>,
    lambda: C64,
    what: &str,
) -> Result<SVector<C64, 10>, DesignError> {
    let mut shifted = cplx(a);
    for i in 0..10 {
        shifted[(i, i)] -= lambda;
    }
    let sv = csvd!(shifted, what)?;
    let smax = sv.singular_values[0];
    let smin = sv.singular_values[9];
    if !(smin <= 1e-8 * smax) {
        return Err(DesignError::new(format!(
            "{what}: {} is not an eigenvalue of A (smallest singular value ratio {:.3e})",
            fmt_c(lambda),
            smin / smax
        )));
    }
    let v_t = sv.v_t.as_ref().expect("SVD computed with V");
    Ok(v_t.row(9).adjoint())
}

/// Eigenvalues of a real 10 x 10 matrix (real Schur form).
pub(crate) fn eigenvalues(a: &SMatrix<f64, 10, 10>) -> Result<[C64; 10], DesignError> {
    if a.iter().any(|x| !x.is_finite()) {
        return Err(DesignError::new(
            "closed-loop matrix A - Bu K has non-finite entries",
        ));
    }
    let schur = Schur::try_new(*a, EPS, MAX_NITER).ok_or_else(|| {
        DesignError::new("eigenvalues of A - Bu K: the Schur decomposition did not converge")
    })?;
    let e = schur.complex_eigenvalues();
    let mut out = [Complex::new(0.0, 0.0); 10];
    for (o, z) in out.iter_mut().zip(e.iter()) {
        *o = *z;
    }
    Ok(out)
}

/// Pairs every requested pole with one achieved pole (one-to-one, closest pairs first).
/// Returns the achieved poles reordered to the requested order and the largest relative
/// error |achieved - requested| / |requested|.
pub(crate) fn match_poles(requested: &[C64; 10], achieved: &[C64; 10]) -> ([C64; 10], f64) {
    let mut used_r = [false; 10];
    let mut used_a = [false; 10];
    let mut out = [Complex::new(f64::NAN, f64::NAN); 10];
    let mut max_err = 0.0_f64;
    for _ in 0..10 {
        let mut best = (f64::INFINITY, 10, 10);
        for (i, r) in requested.iter().enumerate() {
            if used_r[i] {
                continue;
            }
            for (j, a) in achieved.iter().enumerate() {
                if used_a[j] {
                    continue;
                }
                let e = modulus(a - r) / modulus(*r);
                if e < best.0 || best.1 == 10 {
                    best = (e, i, j);
                }
            }
        }
        let (e, i, j) = best;
        used_r[i] = true;
        used_a[j] = true;
        out[i] = achieved[j];
        // NaN-propagating max: a NaN error must not look like success.
        max_err = if e.is_nan() || max_err.is_nan() {
            f64::NAN
        } else {
            max_err.max(e)
        };
    }
    (out, max_err)
}

/// K = -Re(W V^-1) from the stacked closed-loop eigenvectors V (columns) and the input
/// directions W (K v_j = -w_j for every j).
pub(crate) fn gain_from_eigenvectors(
    v: &CMat<10, 10>,
    w: &CMat<3, 10>,
) -> Result<SMatrix<f64, 3, 10>, DesignError> {
    let sv = csvd!(*v, "closed-loop eigenvector matrix V")?;
    let rcond = sv.singular_values[9] / sv.singular_values[0];
    if !(rcond > SINGULAR_RCOND) {
        return Err(DesignError::new(format!(
            "the chosen closed-loop eigenvectors are linearly dependent (reciprocal condition of V \
             {rcond:.3e}); the pole set cannot be placed with these eigenvectors"
        )));
    }
    // K V = -W  <=>  V^T K^T = -W^T
    let vt = v.transpose();
    let rhs = -w.transpose();
    let kt = vt
        .lu()
        .solve(&rhs)
        .ok_or_else(|| DesignError::new("the closed-loop eigenvector matrix V is singular"))?;
    let kc = kt.transpose();
    let re = kc.map(|z| z.re);
    let im = kc.map(|z| z.im);
    if !(im.norm() <= 1e-6 * re.norm().max(f64::MIN_POSITIVE)) {
        return Err(DesignError::new(format!(
            "the gain W V^-1 is not real (|Im| / |Re| = {:.3e}): eigenvectors are not in \
             conjugate pairs",
            im.norm() / re.norm()
        )));
    }
    Ok(re)
}
