//! The linearised model of docs/model.md section 3: matrices M, C, K, Kb, Cb, S and the state space.

use nalgebra::{Complex, SMatrix, SVector};

use crate::params::{ParamError, Params};

/// Number of generalised coordinates q = [x1, z1, theta1, theta2, s3].
pub const N_DOF: usize = 5;
/// Number of states x = [q; q'].
pub const N_STATES: usize = 10;
/// Number of plant inputs v = [xs, zs, thetas, xs', zs', thetas', Fx, Fz, My].
pub const N_INPUTS: usize = 9;
/// Number of seat-motion inputs w = [xs, zs, thetas, xs', zs', thetas'].
pub const N_SEAT_INPUTS: usize = 6;
/// Number of actuator inputs u = [Fx, Fz, My].
pub const N_ACTUATORS: usize = 3;

/// A vector over the five generalised coordinates.
pub type Vec5 = SVector<f64, N_DOF>;
/// A state vector x = [q; q'].
pub type Vec10 = SVector<f64, N_STATES>;
/// A plant input vector v = [xs, zs, thetas, xs', zs', thetas', Fx, Fz, My].
pub type InputVec = SVector<f64, N_INPUTS>;
/// A 5x5 matrix over the generalised coordinates.
pub type Mat5 = SMatrix<f64, N_DOF, N_DOF>;
/// A 10x10 matrix over the states.
pub type Mat10 = SMatrix<f64, N_STATES, N_STATES>;
/// A 5x3 matrix from seat displacements (or actuator loads) to the coordinates.
pub type Mat5x3 = SMatrix<f64, N_DOF, 3>;
/// The state matrix of the plant input vector, 10x9.
pub type Mat10x9 = SMatrix<f64, N_STATES, N_INPUTS>;
/// A 10x3 matrix from the three seat displacements (or rates) to the states.
pub type Mat10x3 = SMatrix<f64, N_STATES, 3>;

/// `out = a x + b v` for `a` (R x C1) and `b` (R x C2) stored column-major with leading
/// dimension `LD` (element (i, j) at `j * LD + i`; pass a slice starting at the first row to
/// take a block of rows), in exactly the order of nalgebra's fixed-size matrix-vector
/// products (`y = col_0 x_0`, then `y = col_j x_j + y` for j = 1, 2, ...; each product
/// separately, then the elementwise sum), so results are bit-identical to `a * x + b * v`.
/// The fixed sizes let the compiler unroll and vectorise it.
#[inline(always)]
pub(crate) fn mat_vec_sum<const R: usize, const LD: usize, const C1: usize, const C2: usize>(
    a: &[f64],
    x: &[f64],
    b: &[f64],
    v: &[f64],
    out: &mut [f64],
) {
    const { assert!(R <= LD && C1 > 0 && C2 > 0) };
    let a = &a[..(C1 - 1) * LD + R];
    let b = &b[..(C2 - 1) * LD + R];
    let (x, v, out) = (&x[..C1], &v[..C2], &mut out[..R]);
    let mut ax = [0.0f64; R];
    let mut bv = [0.0f64; R];
    for i in 0..R {
        ax[i] = a[i] * x[0];
        bv[i] = b[i] * v[0];
    }
    for j in 1..C1 {
        let (xj, col) = (x[j], &a[j * LD..j * LD + R]);
        for i in 0..R {
            ax[i] += col[i] * xj;
        }
    }
    for j in 1..C2 {
        let (vj, col) = (v[j], &b[j * LD..j * LD + R]);
        for i in 0..R {
            bv[i] += col[i] * vj;
        }
    }
    for i in 0..R {
        out[i] = ax[i] + bv[i];
    }
}

/// Mass matrix M of docs/model.md section 3.
pub(crate) fn mass_matrix(p: &Params) -> Mat5 {
    let mt = p.total_mass();
    let sx = p.first_moment_x();
    let sz = p.first_moment_z();
    let jp = p.j1
        + p.m1 * (p.d1x * p.d1x + p.d1z * p.d1z)
        + p.m2 * (p.nx * p.nx + p.nz * p.nz)
        + p.m3 * (p.vx * p.vx + p.vz * p.vz);
    let m34 = p.m2 * (p.hx * p.nx + p.hz * p.nz);
    let m35 = p.m3 * (p.ex * p.vz - p.ez * p.vx);
    let m44 = p.j2 + p.m2 * (p.hx * p.hx + p.hz * p.hz);
    let m55 = p.m3 * (p.ex * p.ex + p.ez * p.ez);
    #[rustfmt::skip]
    let m = Mat5::new(
        mt,            0.0,            sx,  p.m2 * p.hz,  p.m3 * p.ex,
        0.0,           mt,             sz, -p.m2 * p.hx,  p.m3 * p.ez,
        sx,            sz,             jp,  m34,          m35,
        p.m2 * p.hz,  -p.m2 * p.hx,    m34, m44,          0.0,
        p.m3 * p.ex,   p.m3 * p.ez,    m35, 0.0,          m55,
    );
    m
}

/// The pattern shared by Ks and C: (seat x, seat z, seat pitch, neck, viscera) elements.
fn element_matrix(x: f64, z: f64, theta: f64, neck: f64, viscera: f64) -> Mat5 {
    #[rustfmt::skip]
    let m = Mat5::new(
        x,   0.0, 0.0,           0.0,   0.0,
        0.0, z,   0.0,           0.0,   0.0,
        0.0, 0.0, theta + neck, -neck,  0.0,
        0.0, 0.0, -neck,         neck,  0.0,
        0.0, 0.0, 0.0,           0.0,   viscera,
    );
    m
}

/// Elastic stiffness Ks of the springs.
fn spring_stiffness_matrix(p: &Params) -> Mat5 {
    element_matrix(p.kx, p.kz, p.ktheta, p.kh, p.kv)
}

/// Geometric (gravity) stiffness Kg.
fn gravity_stiffness_matrix(p: &Params) -> Mat5 {
    let mut kg = Mat5::zeros();
    kg[(2, 2)] = -p.g * p.first_moment_x();
    kg[(3, 3)] = -p.g * p.m2 * p.hz;
    kg[(2, 4)] = -p.g * p.m3 * p.ex;
    kg[(4, 2)] = -p.g * p.m3 * p.ex;
    kg
}

/// Total stiffness K = Ks + Kg.
pub(crate) fn stiffness_matrix(p: &Params) -> Mat5 {
    spring_stiffness_matrix(p) + gravity_stiffness_matrix(p)
}

/// Seat-to-coordinate input matrix with entries (x, z, theta) on the first three diagonals.
fn seat_input_matrix(x: f64, z: f64, theta: f64) -> Mat5x3 {
    let mut b = Mat5x3::zeros();
    b[(0, 0)] = x;
    b[(1, 1)] = z;
    b[(2, 2)] = theta;
    b
}

/// The rigid-seat map T (5x3, rows x1 z1 theta1 theta2 s3, columns xs zs thetas): the
/// coordinates of a body that moves rigidly with the seat. It deforms no spring or damper:
/// Ks T = Kb and C T = Cb (docs/controller.md section 2).
#[inline]
pub fn rigid_seat_map() -> Mat5x3 {
    let mut t = Mat5x3::zeros();
    t[(0, 0)] = 1.0;
    t[(1, 1)] = 1.0;
    t[(2, 2)] = 1.0;
    t[(3, 2)] = 1.0;
    t
}

/// The linearised plant `M q'' + C q' + K q = Kb ub + Cb ub' + S u` and its state space
/// `x' = A x + Bu u + Bw w = A x + B v`, built from one validated parameter set.
#[derive(Clone, Debug, PartialEq)]
pub struct LinearModel {
    /// The parameter set the matrices were built from.
    pub params: Params,
    /// Mass matrix M (symmetric positive definite).
    pub m: Mat5,
    /// Damping matrix C.
    pub c: Mat5,
    /// Total stiffness K = Ks + Kg.
    pub k: Mat5,
    /// Spring stiffness Ks.
    pub ks: Mat5,
    /// Gravity (geometric) stiffness Kg.
    pub kg: Mat5,
    /// Seat displacement input matrix Kb (5x3).
    pub kb: Mat5x3,
    /// Seat velocity input matrix Cb (5x3).
    pub cb: Mat5x3,
    /// Actuator input matrix S (5x3): Fx -> x1, Fz -> z1, My -> theta1.
    pub s: Mat5x3,
    /// State matrix A = [[0, I], [-M^-1 K, -M^-1 C]].
    pub a: Mat10,
    /// Actuator input matrix Bu = [0; M^-1 S] (10x3).
    pub bu: SMatrix<f64, N_STATES, N_ACTUATORS>,
    /// Seat input matrix Bw = [0; M^-1 [Kb Cb]] (10x6).
    pub bw: SMatrix<f64, N_STATES, N_SEAT_INPUTS>,
    /// Full input matrix B = [Bw Bu] (10x9) for v = [xs, zs, thetas, xs', zs', thetas', Fx, Fz, My].
    pub b: Mat10x9,
}

impl LinearModel {
    /// Validates `params` ([`Params::validate`]) and builds all matrices.
    pub fn new(params: &Params) -> Result<LinearModel, ParamError> {
        params.validate()?;
        let p = params;
        let m = mass_matrix(p);
        let ks = spring_stiffness_matrix(p);
        let kg = gravity_stiffness_matrix(p);
        let k = ks + kg;
        let c = element_matrix(p.cx, p.cz, p.ctheta, p.ch, p.cv);
        let kb = seat_input_matrix(p.kx, p.kz, p.ktheta);
        let cb = seat_input_matrix(p.cx, p.cz, p.ctheta);
        let s = seat_input_matrix(1.0, 1.0, 1.0);

        let chol = m.cholesky().ok_or_else(|| ParamError {
            parameter: "J1",
            message: "the mass matrix M is not positive definite (Cholesky failed)".to_string(),
        })?;
        let minv_k = chol.solve(&k);
        let minv_c = chol.solve(&c);
        let minv_s = chol.solve(&s);
        let minv_kb = chol.solve(&kb);
        let minv_cb = chol.solve(&cb);

        let mut a = Mat10::zeros();
        a.fixed_view_mut::<5, 5>(0, 5).copy_from(&Mat5::identity());
        a.fixed_view_mut::<5, 5>(5, 0).copy_from(&(-minv_k));
        a.fixed_view_mut::<5, 5>(5, 5).copy_from(&(-minv_c));

        let mut bu = SMatrix::<f64, N_STATES, N_ACTUATORS>::zeros();
        bu.fixed_view_mut::<5, 3>(5, 0).copy_from(&minv_s);

        let mut bw = SMatrix::<f64, N_STATES, N_SEAT_INPUTS>::zeros();
        bw.fixed_view_mut::<5, 3>(5, 0).copy_from(&minv_kb);
        bw.fixed_view_mut::<5, 3>(5, 3).copy_from(&minv_cb);

        let mut b = Mat10x9::zeros();
        b.fixed_view_mut::<10, 6>(0, 0).copy_from(&bw);
        b.fixed_view_mut::<10, 3>(0, 6).copy_from(&bu);

        Ok(LinearModel {
            params: *params,
            m,
            c,
            k,
            ks,
            kg,
            kb,
            cb,
            s,
            a,
            bu,
            bw,
            b,
        })
    }

    /// Undamped natural frequencies (Hz), ascending: the generalised eigenproblem
    /// K phi = w^2 M phi, solved as the symmetric eigenproblem of L^-1 K L^-T (M = L L^T).
    pub fn natural_frequencies_hz(&self) -> [f64; 5] {
        let nan = [f64::NAN; 5];
        // M is positive definite for a model built by `new`; the fields are public, so a
        // caller-edited M that is not gives NaN rather than a panic.
        let Some(chol) = self.m.cholesky() else {
            return nan;
        };
        let Some(l_inv) = chol.l().solve_lower_triangular(&Mat5::identity()) else {
            return nan;
        };
        let reduced = l_inv * self.k * l_inv.transpose();
        let reduced = (reduced + reduced.transpose()) * 0.5;
        let eigenvalues = reduced.symmetric_eigenvalues();
        let mut hz = [0.0; 5];
        for (out, &w2) in hz.iter_mut().zip(eigenvalues.iter()) {
            *out = w2.max(0.0).sqrt() / (2.0 * std::f64::consts::PI);
        }
        hz.sort_by(f64::total_cmp);
        hz
    }

    /// Eigenvalues of A, the open-loop poles in 1/s, ordered by modulus ascending; a complex
    /// conjugate pair appears as the upper-half-plane member followed by its conjugate.
    pub fn open_loop_poles(&self) -> [Complex<f64>; N_STATES] {
        let eigenvalues = self.a.complex_eigenvalues();
        let mut poles = [Complex::new(0.0, 0.0); N_STATES];
        for (out, lambda) in poles.iter_mut().zip(eigenvalues.iter()) {
            *out = *lambda;
        }
        // The real Schur form gives exactly conjugate pairs, so the modulus of (re, |im|) is
        // the same for both members and the tie is broken by the sign of the imaginary part.
        poles.sort_by(|p, q| {
            let mp = libm::hypot(p.re, p.im.abs());
            let mq = libm::hypot(q.re, q.im.abs());
            mp.total_cmp(&mq)
                .then(p.re.total_cmp(&q.re))
                .then(q.im.total_cmp(&p.im))
        });
        poles
    }

    /// Generalised accelerations q'' (the lower half of A x + B v) for state `x` and input `v`.
    ///
    /// Bit-identical to `a.fixed_rows::<5>(5) * x + b.fixed_rows::<5>(5) * v`, written over
    /// the storage (the plant FMU's step path).
    #[inline]
    pub fn accelerations(&self, x: &Vec10, v: &InputVec) -> Vec5 {
        let mut qdd = Vec5::zeros();
        mat_vec_sum::<N_DOF, N_STATES, N_STATES, N_INPUTS>(
            &self.a.as_slice()[N_DOF..],
            x.as_slice(),
            &self.b.as_slice()[N_DOF..],
            v.as_slice(),
            qdd.as_mut_slice(),
        );
        qdd
    }

    /// Linearised absolute acceleration (fore-aft, vertical) of the head centre G2 from the
    /// generalised accelerations: ax = x1'' + nz theta1'' + hz theta2'',
    /// az = z1'' - nx theta1'' - hx theta2''.
    #[inline]
    pub fn head_acceleration(&self, qdd: &Vec5) -> (f64, f64) {
        let p = &self.params;
        let ax = qdd[0] + p.nz * qdd[2] + p.hz * qdd[3];
        let az = qdd[1] - p.nx * qdd[2] - p.hx * qdd[3];
        (ax, az)
    }

    /// Dynamic load of the body on the seat at O: [fore-aft force N, vertical force N,
    /// pitch moment N m] = seat spring and damper loads minus the actuator loads:
    /// kx (x1-xs) + cx (x1'-xs') - Fx, kz (z1-zs) + cz (z1'-zs') - Fz,
    /// ktheta (theta1-thetas) + ctheta (theta1'-thetas') - My. The static weight m_t g and its
    /// moment are not included.
    #[inline]
    pub fn seat_loads(&self, x: &Vec10, v: &InputVec) -> [f64; 3] {
        let p = &self.params;
        let fx = p.kx * (x[0] - v[0]) + p.cx * (x[5] - v[3]) - v[6];
        let fz = p.kz * (x[1] - v[1]) + p.cz * (x[6] - v[4]) - v[7];
        let my = p.ktheta * (x[2] - v[2]) + p.ctheta * (x[7] - v[5]) - v[8];
        [fx, fz, my]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Deterministic values of mixed sign and magnitude (no two alike).
    fn pseudo(seed: usize, n: usize) -> Vec<f64> {
        (0..n)
            .map(|i| {
                let t = (seed * 131 + i * 17) as f64;
                (t * 0.61803398875).sin() * 10f64.powi((i % 7) as i32 - 3)
            })
            .collect()
    }

    #[test]
    fn mat_vec_sum_is_bit_identical_to_nalgebra() {
        for seed in 0..20 {
            let a = Mat10::from_column_slice(&pseudo(seed, 100));
            let b = Mat10x9::from_column_slice(&pseudo(seed + 100, 90));
            let x = Vec10::from_column_slice(&pseudo(seed + 200, 10));
            let v = InputVec::from_column_slice(&pseudo(seed + 300, 9));
            let mut out = [0.0; 10];
            mat_vec_sum::<10, 10, 10, 9>(
                a.as_slice(),
                x.as_slice(),
                b.as_slice(),
                v.as_slice(),
                &mut out,
            );
            let want = a * x + b * v;
            for i in 0..10 {
                assert_eq!(out[i].to_bits(), want[i].to_bits(), "row {i}, seed {seed}");
            }
            let mut lower = [0.0; 5];
            mat_vec_sum::<5, 10, 10, 9>(
                &a.as_slice()[5..],
                x.as_slice(),
                &b.as_slice()[5..],
                v.as_slice(),
                &mut lower,
            );
            let want = a.fixed_rows::<5>(5) * x + b.fixed_rows::<5>(5) * v;
            for i in 0..5 {
                assert_eq!(
                    lower[i].to_bits(),
                    want[i].to_bits(),
                    "lower row {i}, seed {seed}"
                );
            }
        }
    }

    #[test]
    fn accelerations_are_bit_identical_to_the_matrix_expression() {
        let model = LinearModel::new(&Params::DEFAULT).expect("valid");
        for seed in 0..20 {
            let x = Vec10::from_column_slice(&pseudo(seed, 10));
            let v = InputVec::from_column_slice(&pseudo(seed + 50, 9));
            let got = model.accelerations(&x, &v);
            let want = model.a.fixed_rows::<5>(5) * x + model.b.fixed_rows::<5>(5) * v;
            for i in 0..5 {
                assert_eq!(got[i].to_bits(), want[i].to_bits(), "row {i}, seed {seed}");
            }
        }
    }
}
