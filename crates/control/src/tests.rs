//! Crate tests against the independent references of docs/controller.md section 5 and the
//! structural facts of sections 2 and 4.

use nalgebra::{Complex, SMatrix, SVector, Vector3};
use seatvib_model::{rigid_seat_map, LinearModel, Params};

use super::*;
use crate::modal::{modal_gain_with_targets, open_loop_modes, upper};

fn c(re: f64, im: f64) -> Complex<f64> {
    Complex::new(re, im)
}

fn model() -> LinearModel {
    LinearModel::new(&Params::DEFAULT).expect("default model")
}

fn default_poles(m: &LinearModel) -> [Complex<f64>; 10] {
    rule_poles(m, 1.2, 0.75).expect("default rule")
}

/// docs/controller.md section 5, upper-half-plane members, printed to 4 decimals.
const REF_POLES: [(f64, f64); 5] = [
    (-5.3556, 4.7232),
    (-14.3734, 12.6761),
    (-21.5073, 18.9676),
    (-35.0339, 30.8970),
    (-48.2065, 42.5141),
];

/// docs/controller.md section 5 gain matrix, printed to 5 significant digits.
#[rustfmt::skip]
const REF_GAIN: [[f64; 10]; 3] = [
    [5015.9, 7496.3, -479.3, -263.89, 2267.9, 746.72, 185.28, 113.71, -38.578, 66.327],
    [2974.2, 1.1722e5, -1844.8, 666.55, -49170.0, 47.104, 5307.9, -62.276, 32.835, 1482.0],
    [1565.3, -3297.5, 414.28, -231.98, 2684.8, 305.49, -123.4, 118.8, -4.7442, 9.9529],
];

fn rel_diff(a: &SMatrix<f64, 3, 10>, b: &SMatrix<f64, 3, 10>) -> f64 {
    (a - b).norm() / b.norm()
}

#[test]
fn rule_poles_match_controller_md() {
    let m = model();
    let p = default_poles(&m);
    let mut worst = 0.0_f64;
    for (i, (re, im)) in REF_POLES.iter().enumerate() {
        assert_eq!(p[2 * i + 1], p[2 * i].conj());
        let d = (p[2 * i] - c(*re, *im)).norm();
        worst = worst.max(d);
        // printed to 4 decimals: half a unit of the last digit per component
        assert!(
            (p[2 * i].re - re).abs() <= 5.0001e-5 && (p[2 * i].im - im).abs() <= 5.0001e-5,
            "pole {i}: {} vs {re} + {im}j",
            p[2 * i]
        );
        let zeta = -p[2 * i].re / p[2 * i].norm();
        assert!((zeta - 0.75).abs() < 1e-12);
    }
    println!("rule poles: max |p - printed| = {worst:.2e}");
}

#[test]
fn modal_gain_matches_controller_md() {
    let m = model();
    let k = modal_placement(&m, &default_poles(&m)).expect("modal");
    let mut worst_rel = 0.0_f64;
    for r in 0..3 {
        for col in 0..10 {
            let want = REF_GAIN[r][col];
            let got = k[(r, col)];
            let rel = (got - want).abs() / want.abs();
            worst_rel = worst_rel.max(rel);
            // Every printed entry has 5 significant digits, so a per-entry relative 1e-4
            // (twice the worst rounding of 5e-5) applies to all, including the small ones.
            assert!(
                rel <= 1e-4,
                "K[{r}][{col}] = {got} vs printed {want} (rel {rel:.2e})"
            );
        }
    }
    let norm = k.norm();
    println!("modal gain: max per-entry rel error {worst_rel:.2e}, Frobenius norm {norm:.6e}");
    assert!((norm - 1.277e5).abs() <= 50.0, "norm {norm}");
}

#[test]
fn modal_and_robust_place_the_poles_and_differ() {
    let m = model();
    let dm = design(&m, &PoleSpec::DEFAULT, Placement::Modal).expect("modal design");
    let dr = design(&m, &PoleSpec::DEFAULT, Placement::Robust).expect("robust design");
    for d in [&dm, &dr] {
        assert!(d.max_pole_error <= 1e-9);
        assert_eq!(d.requested, default_poles(&m));
        // independent re-check of eig(A - Bu K)
        let (_, err) = closed_loop_poles(&m, &d.gain, &d.requested).unwrap();
        assert!(err <= 1e-9, "{err}");
        for i in 0..10 {
            assert!((d.achieved[i] - d.requested[i]).norm() <= 1e-9 * d.requested[i].norm());
        }
    }
    let diff = rel_diff(&dr.gain, &dm.gain);
    let run = robust::robust_run(&m, &default_poles(&m)).unwrap();
    println!(
        "modal: pole error {:.2e}, |K| {:.4e}; robust: pole error {:.2e}, |K| {:.4e}, \
         |K_r - K_m|/|K_m| = {diff:.3}, |det X| {:.4e} -> {:.4e} in {} sweeps",
        dm.max_pole_error,
        dm.gain.norm(),
        dr.max_pole_error,
        dr.gain.norm(),
        run.det_start,
        run.det,
        run.sweeps
    );
    println!("robust gain:\n{}", dr.gain);
    assert!(diff > 0.01, "robust gain must differ from modal: {diff}");
    assert!(run.det >= run.det_start);
}

/// The modal eigenvector matrix is worse conditioned than the robust one: what the robust
/// method optimises.
#[test]
fn robust_eigenvectors_better_conditioned_than_modal() {
    let m = model();
    let p = default_poles(&m);
    let cond = |k: &SMatrix<f64, 3, 10>| {
        let acl = m.a - m.bu * k;
        let mut v = SMatrix::<Complex<f64>, 10, 10>::zeros();
        for (j, pole) in p.iter().enumerate() {
            let x = linalg::null_vector(&acl, *pole, "test").unwrap();
            v.set_column(j, &x);
        }
        let s = v.singular_values();
        s[0] / s[9]
    };
    let cm = cond(&modal_placement(&m, &p).unwrap());
    let cr = cond(&robust_placement(&m, &p).unwrap());
    println!("cond(V): modal {cm:.3e}, robust {cr:.3e}");
    assert!(cr < cm);
}

#[test]
fn static_seat_gain_equals_rigid_map_b8() {
    let m = model();
    let t = rigid_seat_map();
    for placement in [Placement::Modal, Placement::Robust] {
        let d = design(&m, &PoleSpec::DEFAULT, placement).unwrap();
        let kp = d.gain.fixed_columns::<5>(0).into_owned();
        let acl = m.a - m.bu * d.gain;
        // x' = Acl x + (Bu Kp T + Bw_disp) ub, constant ub, seat velocities zero
        let input = m.bu * kp * t + m.bw.fixed_columns::<3>(0);
        let x_ss = -acl.lu().solve(&input).expect("closed loop invertible");
        let q_ss = x_ss.fixed_rows::<5>(0);
        let mut worst = 0.0_f64;
        for col in 0..2 {
            for r in 0..5 {
                worst = worst.max((q_ss[(r, col)] - t[(r, col)]).abs());
            }
        }
        println!("{placement:?}: B8 static gain error (xs, zs columns) {worst:.2e}");
        assert!(worst < 1e-9);
        // velocities at rest
        assert!(x_ss.fixed_rows::<5>(5).norm() < 1e-9);
    }
}

#[test]
fn gain_independent_of_target_scaling() {
    let m = model();
    let p = upper(&default_poles(&m));
    let (_, shapes) = open_loop_modes(&m).unwrap();
    let k0 = modal_gain_with_targets(&m, &p, &shapes).unwrap();
    let factors = [
        c(3.0, 0.0),
        c(-0.2, 1.7),
        c(1e-3, -2e-3),
        c(0.0, -5.0),
        c(42.0, 1.0),
    ];
    let mut scaled = shapes;
    for (s, f) in scaled.iter_mut().zip(factors.iter()) {
        *s *= *f;
    }
    let k1 = modal_gain_with_targets(&m, &p, &scaled).unwrap();
    let d = rel_diff(&k1, &k0);
    println!("scaling invariance: rel diff {d:.2e}");
    assert!(d < 1e-10, "{d}");
    // and the public entry point agrees with the internal one
    assert!(rel_diff(&modal_placement(&m, &default_poles(&m)).unwrap(), &k0) < 1e-14);
}

#[test]
fn explicit_poles_in_any_order_give_the_rule_design() {
    let m = model();
    let p = default_poles(&m);
    let shuffled = [p[7], p[0], p[9], p[3], p[2], p[5], p[1], p[8], p[4], p[6]];
    assert_eq!(check_explicit_poles(&shuffled).unwrap(), p);
    let a = design(&m, &PoleSpec::Explicit(shuffled), Placement::Modal).unwrap();
    let b = design(&m, &PoleSpec::DEFAULT, Placement::Modal).unwrap();
    assert_eq!(a.gain, b.gain);
}

#[test]
fn explicit_design_other_poles() {
    let m = model();
    let mut p = [c(0.0, 0.0); 10];
    for (i, (re, im)) in [
        (-4.0, 6.0),
        (-9.0, 15.0),
        (-20.0, 20.0),
        (-25.0, 40.0),
        (-30.0, 55.0),
    ]
    .iter()
    .enumerate()
    {
        p[2 * i] = c(*re, *im);
        p[2 * i + 1] = c(*re, -*im);
    }
    for placement in [Placement::Modal, Placement::Robust] {
        let d = design(&m, &PoleSpec::Explicit(p), placement).unwrap();
        assert!(d.max_pole_error <= 1e-9);
    }
}

fn err_of<T: std::fmt::Debug>(r: Result<T, DesignError>) -> String {
    let e = r.expect_err("must be refused");
    assert_eq!(e.to_string(), e.message);
    e.message
}

#[test]
fn rule_validation() {
    let m = model();
    for s in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = err_of(rule_poles(&m, s, 0.75));
        assert!(e.contains("scale"), "{e}");
    }
    for z in [0.0, 1.0, -0.1, 1.5, f64::NAN] {
        let e = err_of(rule_poles(&m, 1.2, z));
        assert!(e.contains("damping"), "{e}");
    }
    let e = err_of(design(
        &m,
        &PoleSpec::Rule {
            scale: -2.0,
            damping: 0.7,
        },
        Placement::Modal,
    ));
    assert!(e.contains("scale"), "{e}");
    // the plateau of docs/controller.md section 3 designs fine
    for (s, z) in [(1.0, 0.7), (1.35, 0.8), (1.0, 0.8), (1.35, 0.7)] {
        let d = design(
            &m,
            &PoleSpec::Rule {
                scale: s,
                damping: z,
            },
            Placement::Modal,
        )
        .unwrap();
        assert!(d.max_pole_error <= 1e-9);
    }
}

#[test]
fn explicit_validation() {
    let good = default_poles(&model());
    let with = |i: usize, v: Complex<f64>| {
        let mut p = good;
        p[i] = v;
        p
    };
    let e = err_of(check_explicit_poles(&with(3, c(f64::NAN, 1.0))));
    assert!(e.contains("pole 4 ") && e.contains("not finite"), "{e}");
    let e = err_of(check_explicit_poles(&with(0, c(f64::INFINITY, 1.0))));
    assert!(e.contains("pole 1 "), "{e}");
    // unstable: re = 0 and re > 0 (conjugate kept consistent)
    let mut p = good;
    p[4] = c(0.0, 20.0);
    p[5] = c(0.0, -20.0);
    let e = err_of(check_explicit_poles(&p));
    assert!(e.contains("pole 5 ") && e.contains("not stable"), "{e}");
    p[4] = c(1.0, 20.0);
    p[5] = c(1.0, -20.0);
    assert!(err_of(check_explicit_poles(&p)).contains("not stable"));
    // conjugate missing
    let e = err_of(check_explicit_poles(&with(1, c(-5.0, -4.0))));
    assert!(e.contains("pole 1 ") && e.contains("conjugate"), "{e}");
    // real poles refused
    let mut p = good;
    p[0] = c(-3.0, 0.0);
    p[1] = c(-4.0, 0.0);
    let e = err_of(check_explicit_poles(&p));
    assert!(e.contains("pole 1 ") && e.contains("real"), "{e}");
    // six upper, four lower
    let e = err_of(check_explicit_poles(&with(1, good[0] * 2.0)));
    assert!(e.contains("five"), "{e}");
    // duplicate pairs
    let mut p = good;
    p[2] = good[0] * c(1.0 + 1e-12, 0.0);
    p[3] = p[2].conj();
    let e = err_of(check_explicit_poles(&p));
    assert!(e.contains("duplicate"), "{e}");
    // through design()
    let e = err_of(design(
        &model(),
        &PoleSpec::Explicit(with(9, c(-1.0, -1.0))),
        Placement::Robust,
    ));
    assert!(e.contains("conjugate"), "{e}");
}

#[test]
fn pole_on_open_loop_eigenvalue_is_refused_with_reason() {
    let m = model();
    let mut p = default_poles(&m);
    let ol = m.open_loop_poles();
    p[0] = ol[0];
    p[1] = ol[1];
    let e = err_of(design(&m, &PoleSpec::Explicit(p), Placement::Modal));
    assert!(e.contains("singular"), "{e}");
}

#[test]
fn control_law_relative_feedback_and_saturation() {
    let m = model();
    let k = design(&m, &PoleSpec::DEFAULT, Placement::Modal)
        .unwrap()
        .gain;
    let t = rigid_seat_map();
    let ub = Vector3::new(0.01, -0.02, 0.03);

    // unlimited: u = -Kp (q - T ub) - Kv q'
    let law = ControlLaw::new(k, [f64::INFINITY; 3]);
    let x = SVector::<f64, 10>::from_fn(|i, _| {
        1e-3 * (i as f64 + 1.0) * if i % 2 == 0 { 1.0 } else { -1.0 }
    });
    let (u, f) = law.evaluate(&x, &ub);
    let q = x.fixed_rows::<5>(0) - t * ub;
    let want = -(k.fixed_columns::<5>(0) * q) - k.fixed_columns::<5>(5) * x.fixed_rows::<5>(5);
    for i in 0..3 {
        assert!((u[i] - want[i]).abs() <= 1e-12 * want.norm());
    }
    assert_eq!(f, [false; 3]);

    // body following a rigid seat at rest: no force
    let mut xr = SVector::<f64, 10>::zeros();
    xr.fixed_rows_mut::<5>(0).copy_from(&(t * ub));
    let (u0, _) = law.evaluate(&xr, &ub);
    assert!(u0.iter().all(|v| v.abs() < 1e-9), "{u0:?}");

    // saturation: limits below |u| on two axes, symmetric
    let lim = [want[0].abs() / 2.0, f64::INFINITY, want[2].abs() / 4.0];
    let law = ControlLaw::try_new(k, lim).unwrap();
    let (u, f) = law.evaluate(&x, &ub);
    assert_eq!(f, [true, false, true]);
    assert_eq!(u[0], lim[0] * want[0].signum());
    assert!((u[1] - want[1]).abs() <= 1e-12 * want.norm());
    assert_eq!(u[2], lim[2] * want[2].signum());
    let (un, fneg) = law.evaluate(&(-x), &(-ub));
    assert_eq!(fneg, [true, false, true]);
    assert_eq!(un[0], -u[0]);
    assert_eq!(un[2], -u[2]);
    // limits above |u|: nothing clipped
    let law = ControlLaw::new(
        k,
        [
            want[0].abs() * 2.0,
            want[1].abs() * 2.0,
            want[2].abs() * 2.0,
        ],
    );
    assert_eq!(law.evaluate(&x, &ub).1, [false; 3]);
    // zero limit forces zero
    let law = ControlLaw::new(k, [0.0; 3]);
    let (u, f) = law.evaluate(&x, &ub);
    assert_eq!(u, [0.0; 3]);
    assert_eq!(f, [true; 3]);

    // try_new refuses bad limits and gains
    assert!(err_of(ControlLaw::try_new(k, [-1.0, 1.0, 1.0])).contains("Fx"));
    assert!(err_of(ControlLaw::try_new(k, [1.0, f64::NAN, 1.0])).contains("Fz"));
    let mut kb = k;
    kb[(2, 7)] = f64::NAN;
    assert!(err_of(ControlLaw::try_new(kb, [1.0; 3])).contains("My"));
}

/// The |det X| landscape is flat with several local maxima: from other starting vectors the
/// iteration still increases |det X| and places the poles, with a gain of similar size.
#[test]
fn robust_from_other_starts() {
    let m = model();
    let p = default_poles(&m);
    let mut seed = 12345u64;
    let mut rnd = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    for _ in 0..3 {
        let mut st = [SMatrix::<Complex<f64>, 3, 1>::zeros(); 5];
        for s in st.iter_mut() {
            for e in s.iter_mut() {
                *e = c(rnd(), rnd());
            }
        }
        let r = robust::robust_run_with(&m, &p, 1e-9, 2000, Some(&st)).unwrap();
        let (_, err) = closed_loop_poles(&m, &r.gain, &p).unwrap();
        println!(
            "robust from random start: sweeps {} |det X| {:.4e} -> {:.4e}, |K| {:.4e}, pole error {err:.1e}",
            r.sweeps,
            r.det_start,
            r.det,
            r.gain.norm()
        );
        assert!(err <= 1e-9);
        assert!(r.det >= r.det_start);
        assert!(rel_diff(&r.gain, &modal_placement(&m, &p).unwrap()) > 0.01);
    }
}

#[test]
fn optimised_design_reports_the_poles_of_its_fixed_gain() {
    let m = model();
    let d = optimised_design(&m).expect("optimised design on the default occupant");
    assert_eq!(d.gain, optimised_gain());
    assert_eq!(d.requested, d.achieved);
    // every reported pole is an eigenvalue of A - Bu K: det(A - Bu K - p I) vanishes, checked
    // by the smallest singular value relative to the matrix norm
    let acl = m.a - m.bu * d.gain;
    for p in d.achieved {
        assert!(p.re < 0.0, "unstable pole {p}");
        let shifted =
            acl.map(|x| Complex::new(x, 0.0)) - SMatrix::<Complex<f64>, 10, 10>::identity() * p;
        let sv = shifted.singular_values();
        assert!(
            sv.min() <= 1e-9 * sv.max(),
            "pole {p} is not an eigenvalue: {}",
            sv.min() / sv.max()
        );
    }
    // sorted by modulus, conjugates adjacent
    for w in d.achieved.windows(2) {
        assert!(w[0].norm() <= w[1].norm() * (1.0 + 1e-12));
    }
    // the same set as closed_loop_poles finds
    let (_, err) = closed_loop_poles(&m, &d.gain, &d.requested).expect("poles");
    assert!(err <= POLE_TOLERANCE, "{err}");
    // not the default rule's design
    let default = design(&m, &PoleSpec::DEFAULT, Placement::Modal).expect("default");
    assert!((default.gain - d.gain).norm() > 0.1 * default.gain.norm());
}
