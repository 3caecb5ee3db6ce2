"""The PolePlacementController FMU against docs/controller.md and an independent numpy/scipy reference.

References: the numbers printed in the project spec docs/controller.md (copied below) and numpy/scipy
computations on python/src/seatvib/data/reference.json's A, Bu, Bw, M, K, C (reference_lti.py); nothing
is taken from the project's Rust code. The bars B1, B2, B3, B8 of docs/controller.md section 6 are
computed from the gain the FMU reports, with the closed loop
    u = -Kp (q - T ub) - Kv q' = -K x + Kp T ub,
    x' = (A - Bu K) x + (Bw + Bu Kp T [I 0]) w,   w = [ub; ub'].
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import scipy.signal

import fmpy.validation
from seatvib import lti as rl
from closed_loop import fmus, make_controller, start_quiet  # noqa: F401 - fixtures
from support import assert_logged, expect_refusal
from seatvib.cosim import controller_gain, controller_poles

pytestmark = pytest.mark.timeout(120)

# ---- docs/controller.md section 5 (default model, scale 1.2, zeta 0.75), copied as printed ----------
K_DOC = np.array(
    [
        [5015.9, 7496.3, -479.3, -263.89, 2267.9, 746.72, 185.28, 113.71, -38.578, 66.327],
        [2974.2, 1.1722e5, -1844.8, 666.55, -49170, 47.104, 5307.9, -62.276, 32.835, 1482],
        [1565.3, -3297.5, 414.28, -231.98, 2684.8, 305.49, -123.4, 118.8, -4.7442, 9.9529],
    ]
)
K_DOC_FROBENIUS = 1.277e5
# upper-half-plane poles, printed to 4 decimals; natural frequency (Hz) to 4 decimals; zeta 0.75
POLES_DOC = [
    (-5.3556, 4.7232, 1.1365),
    (-14.3734, 12.6761, 3.0501),
    (-21.5073, 18.9676, 4.5640),
    (-35.0339, 30.8970, 7.4344),
    (-48.2065, 42.5141, 10.2297),
]
# (output, seat input, frequency Hz, open loop, closed loop): |T| at the printed frequency
TRANSMISSIBILITY_DOC = [
    ("theta2", "xs", 2.40, 8.353, 3.170),
    ("head_ax", "xs", 0.94, 3.868, 0.896),
    ("z1", "zs", 4.81, 1.387, 0.716),
    ("theta2", "zs", 4.44, 4.544, 2.140),
    ("head_az", "zs", 5.00, 1.354, 0.678),
    ("theta2", "thetas", 0.92, 5.144, 1.893),
    ("theta1", "thetas", 0.87, 2.478, 0.971),
]
YT_DOC_NORM = 1.05e5
YT_DOC_WORST_DB = 18.1

PLACEMENT_ROBUST = 2
POLE_MODE_EXPLICIT = 2


@pytest.fixture(scope="module")
def lti() -> rl.Lti:
    return rl.load()


@pytest.fixture
def default_ctrl(make_controller):
    return start_quiet(make_controller())


def channel_report(change_db) -> str:
    rows = []
    for i, out in enumerate(rl.OUTPUTS7):
        rows.append(f"{out:>8}: " + "  ".join(f"{rl.SEAT[j]} {change_db[i, j]:+6.2f} dB"
                                          for j in range(3)))
    return "\n".join(rows)


# ---- 1. validation ------------------------------------------------------------------------------


def test_controller_fmu_validates_clean(fmus):
    problems = fmpy.validation.validate_fmu(str(fmus.ctrl_path))
    assert problems == [], f"fmpy.validation.validate_fmu: {problems}"


# ---- 2. the default gain and poles ------------------------------------------------------------------


def test_default_gain_equals_controller_md(default_ctrl):
    K = controller_gain(default_ctrl)
    rel = np.abs(K - K_DOC) / np.abs(K_DOC)
    print("reported K:\n", np.array2string(K, precision=6, max_line_width=200))
    print(f"max relative deviation from the printed matrix: {rel.max():.2e}")
    bad = np.argwhere(rel > 1e-4)
    assert bad.size == 0, "entries off by more than 1e-4 relative: " + ", ".join(
        f"K[{r + 1},{c + 1}] = {K[r, c]:.6g} (docs/controller.md {K_DOC[r, c]:.5g})" for r, c in bad
    )
    assert np.linalg.norm(K) == pytest.approx(K_DOC_FROBENIUS, rel=5e-4)


def test_default_gain_equals_numpy_modal_recipe(default_ctrl, lti):
    """Beyond the printed 5 digits: docs/controller.md section 4 re-implemented in numpy."""
    K = controller_gain(default_ctrl)
    K_np = lti.modal_gain(lti.rule_poles(1.2, 0.75)[0::2])
    err = np.linalg.norm(K - K_np) / np.linalg.norm(K_np)
    print(f"|K_fmu - K_numpy| / |K_numpy| = {err:.2e}")
    assert err < 1e-8


def test_reported_poles_equal_controller_md_and_eig(default_ctrl, lti):
    poles = controller_poles(default_ctrl)
    # to the printed digits (4 decimals): round-half error 5e-5, plus float slack
    upper = np.sort_complex(poles[poles.imag > 0])
    upper = upper[np.argsort(np.abs(upper))]
    assert len(upper) == 5 and np.sum(poles.imag < 0) == 5, f"not five conjugate pairs: {poles}"
    for p, (re, im, fn) in zip(upper, POLES_DOC):
        assert abs(p.real - re) <= 5e-5 + 1e-9 and abs(p.imag - im) <= 5e-5 + 1e-9, (p, re, im)
        assert abs(abs(p) / (2 * np.pi) - fn) <= 5e-5 + 1e-9
        assert -p.real / abs(p) == pytest.approx(0.75, abs=1e-9)
    assert np.allclose(np.sort_complex(poles[poles.imag < 0]), np.sort_complex(upper.conj()),
                       rtol=1e-12)
    # eig(A - Bu K) from scipy on reference.json with the reported K equals the reported poles
    K = controller_gain(default_ctrl)
    eig = np.linalg.eigvals(lti.A - lti.Bu @ K)
    err = rl.match_poles(eig, poles)
    print(f"max relative |eig(A - Bu K) - reported pole|: {err.max():.2e}")
    assert err.max() <= 1e-9
    # and they are the rule's poles computed from reference.json's open loop
    assert rl.match_poles(poles, lti.rule_poles(1.2, 0.75)).max() <= 1e-9


# ---- 3. the bars of docs/controller.md section 6 from the reported gain -----------------------------------


def test_bars_b1_b2_b3_b8(default_ctrl, lti):
    K = controller_gain(default_ctrl)
    f = rl.band()
    change, ol_peak, cl_peak = rl.peak_changes_db(lti, K, f)
    print("peak transmissibility change, closed vs open loop, 0.2-20 Hz:\n" + channel_report(change))
    # B1: every one of the 21 channels reduced by >= 2 dB
    assert change.shape == (7, 3)
    worst = np.unravel_index(np.argmax(change), change.shape)
    assert change.max() <= -2.0, (
        f"B1: {rl.OUTPUTS7[worst[0]]}/{rl.SEAT[worst[1]]} changes by {change.max():+.2f} dB"
    )
    # B2: head pitch peaks reduced by >= 6 dB for each seat input
    theta2 = change[rl.OUTPUTS7.index("theta2")]
    assert np.all(theta2 <= -6.0), f"B2: theta2 peak changes {theta2} dB"
    # B3: max |z1/zs| <= 1.01 over the band; at the open-loop peak 4.81 Hz >= 5 dB lower
    iz, jz = rl.OUTPUTS7.index("z1"), rl.SEAT.index("zs")
    assert cl_peak[iz, jz] <= 1.01, f"B3: max |z1/zs| = {cl_peak[iz, jz]:.4f}"
    ol_481 = lti.transmissibility(None, [4.81])[0, iz, jz]
    cl_481 = lti.transmissibility(K, [4.81])[0, iz, jz]
    db_481 = 20 * np.log10(cl_481 / ol_481)
    print(f"B3: max |z1/zs| = {cl_peak[iz, jz]:.5f}; at 4.81 Hz {ol_481:.4f} -> {cl_481:.4f} "
          f"({db_481:+.2f} dB)")
    assert db_481 <= -5.0
    # B8: the static seat-to-body gain of the xs and zs columns is T
    G0 = lti.static_gain(K)
    err = np.abs(G0[:, :2] - rl.T[:, :2]).max()
    print(f"B8: max |G(0)[:, xs zs] - T| = {err:.2e}")
    assert err < 1e-9


def test_b8_fails_for_absolute_state_feedback(default_ctrl, lti):
    """The bar is not vacuous: u = -K x (absolute displacements) moves the body off the seat."""
    K = controller_gain(default_ctrl)
    Acl = lti.A - lti.Bu @ K
    G0 = np.linalg.solve(-Acl, lti.Bw[:, :3])[:5]
    assert np.abs(G0[:, :2] - rl.T[:, :2]).max() > 1e-2


def test_controller_md_transmissibilities(default_ctrl, lti):
    K = controller_gain(default_ctrl)
    for out, seat, f, ol_doc, cl_doc in TRANSMISSIBILITY_DOC:
        i, j = rl.OUTPUTS7.index(out), rl.SEAT.index(seat)
        ol = lti.transmissibility(None, [f])[0, i, j]
        cl = lti.transmissibility(K, [f])[0, i, j]
        print(f"{out}/{seat} at {f} Hz: {ol:.4f} -> {cl:.4f} (docs/controller.md {ol_doc} -> {cl_doc})")
        assert ol == pytest.approx(ol_doc, rel=5e-3), f"open loop {out}/{seat} at {f} Hz"
        assert cl == pytest.approx(cl_doc, rel=5e-3), f"closed loop {out}/{seat} at {f} Hz"


# ---- 4. the textbook robust assignment (scipy) fails B1 ---------------------------------------------


def test_scipy_place_poles_yt_places_the_poles_and_fails_b1(default_ctrl, lti):
    poles = controller_poles(default_ctrl)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # YT reports non-convergence of its conditioning goal
        res = scipy.signal.place_poles(lti.A, lti.Bu, poles, method="YT")
    Ky = res.gain_matrix
    err = rl.match_poles(np.linalg.eigvals(lti.A - lti.Bu @ Ky), poles)
    change, _, _ = rl.peak_changes_db(lti, Ky)
    worst = np.unravel_index(np.argmax(change), change.shape)
    print(f"scipy YT: |K| = {np.linalg.norm(Ky):.4g}, pole error {err.max():.1e}, worst channel "
          f"{rl.OUTPUTS7[worst[0]]}/{rl.SEAT[worst[1]]} {change.max():+.2f} dB\n"
          + channel_report(change))
    assert err.max() <= 1e-6, "place_poles did not reproduce the poles"
    assert np.linalg.norm(Ky) == pytest.approx(YT_DOC_NORM, rel=0.02)
    assert change.max() > 0.0, "YT should amplify some channel (B1 fails)"
    assert change.max() == pytest.approx(YT_DOC_WORST_DB, abs=1.0)


# ---- 5. the FMU's alternative placement and explicit poles ------------------------------------------


def test_robust_placement_places_the_poles_with_another_gain(make_controller, lti):
    modal = start_quiet(make_controller("modal"))
    robust = start_quiet(make_controller("robust"), {"placement": PLACEMENT_ROBUST})
    K_m, K_r = controller_gain(modal), controller_gain(robust)
    p_req = controller_poles(modal)
    p_rob = controller_poles(robust)
    assert rl.match_poles(p_rob, p_req).max() <= 1e-9, "robust: reported poles != requested"
    err = rl.match_poles(np.linalg.eigvals(lti.A - lti.Bu @ K_r), p_req)
    assert err.max() <= 1e-9, f"robust: eig(A - Bu K) misses the poles by {err.max():.1e}"
    diff = np.linalg.norm(K_r - K_m) / np.linalg.norm(K_m)
    change, _, _ = rl.peak_changes_db(lti, K_r)
    print(f"robust: |K| = {np.linalg.norm(K_r):.4g}, |K_r - K_modal|/|K_modal| = {diff:.3f}, "
          f"worst channel change {change.max():+.2f} dB")
    assert diff > 1e-2, "robust placement gave the modal gain"
    # docs/controller.md section 1: the best-conditioned eigenvectors amplify cross-axis channels
    assert change.max() > 0.0, "robust placement is documented to fail B1"


def test_explicit_default_poles_give_the_rule_gain(make_controller, lti):
    rule = start_quiet(make_controller("rule"))
    explicit = start_quiet(make_controller("explicit"), {"pole_mode": POLE_MODE_EXPLICIT})
    K_rule, K_exp = controller_gain(rule), controller_gain(explicit)
    err = np.linalg.norm(K_exp - K_rule) / np.linalg.norm(K_rule)
    print(f"explicit (start-value poles) vs rule: relative gain difference {err:.1e}")
    assert err < 1e-9


def test_explicit_other_poles_are_placed(make_controller, lti):
    """A different valid set (the rule's at scale 1.1, zeta 0.7, in shuffled order)."""
    target = lti.rule_poles(1.1, 0.7)
    order = [3, 0, 7, 9, 1, 4, 2, 6, 5, 8]
    params = {"pole_mode": POLE_MODE_EXPLICIT}
    for k, i in enumerate(order):
        params[f"pole_re[{k + 1}]"] = target[i].real
        params[f"pole_im[{k + 1}]"] = target[i].imag
    ctrl = start_quiet(make_controller(), params)
    K = controller_gain(ctrl)
    assert rl.match_poles(controller_poles(ctrl), target).max() <= 1e-9
    assert rl.match_poles(np.linalg.eigvals(lti.A - lti.Bu @ K), target).max() <= 1e-9
    K_np = lti.modal_gain(target[0::2])
    assert np.linalg.norm(K - K_np) / np.linalg.norm(K_np) < 1e-8


# ---- 6. refusals --------------------------------------------------------------------------------------


def _refused_at_exit(inst, params: dict, *words: str):
    inst.instantiate()
    inst.fmu.setupExperiment(startTime=0.0)
    inst.fmu.enterInitializationMode()
    inst.set_values(params)
    mark = inst.mark()
    expect_refusal(inst.fmu.exitInitializationMode)
    assert_logged(inst, mark, *words)
    print("refused:", inst.messages(mark)[-1])
    return inst


def _explicit(lti, changes: dict) -> dict:
    p = lti.rule_poles(1.2, 0.75)
    params = {"pole_mode": POLE_MODE_EXPLICIT}
    for i in range(10):
        params[f"pole_re[{i + 1}]"] = p[i].real
        params[f"pole_im[{i + 1}]"] = p[i].imag
    params.update(changes)
    return params


def test_refuses_unstable_explicit_pole(make_controller, lti):
    p = lti.rule_poles(1.2, 0.75)
    params = _explicit(lti, {"pole_re[1]": 0.0, "pole_re[2]": 0.0})  # a conjugate pair at re 0
    inst = _refused_at_exit(make_controller(), params, "not stable")
    # a master can correct the value and initialise
    inst.set_values({"pole_re[1]": p[0].real, "pole_re[2]": p[1].real})
    inst.fmu.exitInitializationMode()
    assert rl.match_poles(controller_poles(inst), p).max() <= 1e-9
    # an unstable pair (re > 0) elsewhere in the set
    _refused_at_exit(make_controller("c2"), _explicit(lti, {"pole_re[3]": 2.0, "pole_re[4]": 2.0}),
                     "not stable")


def test_refuses_non_conjugate_set(make_controller, lti):
    p = lti.rule_poles(1.2, 0.75)
    params = _explicit(lti, {"pole_im[2]": -1.01 * p[0].imag})
    _refused_at_exit(make_controller(), params, "conjugate")


def test_refuses_duplicate_poles(make_controller, lti):
    p = lti.rule_poles(1.2, 0.75)
    params = _explicit(lti, {"pole_re[3]": p[0].real, "pole_im[3]": p[0].imag,
                             "pole_re[4]": p[1].real, "pole_im[4]": p[1].imag})
    _refused_at_exit(make_controller(), params, "duplicate")


@pytest.mark.parametrize("zeta", [0.0, 1.0])
def test_refuses_pole_damping_on_the_bounds(make_controller, zeta):
    _refused_at_exit(make_controller(), {"pole_damping": zeta}, "damping")


@pytest.mark.parametrize("zeta", [-0.1, 1.5])
def test_refuses_pole_damping_outside_its_range(make_controller, zeta):
    inst = make_controller()
    inst.instantiate()
    inst.fmu.setupExperiment(startTime=0.0)
    inst.fmu.enterInitializationMode()
    mark = inst.mark()
    # refused either when set (declared range [0, 1]) or at the design
    try:
        inst.set_values({"pole_damping": zeta})
    except Exception as e:  # noqa: BLE001 - FMICallException with fmi2Error
        assert getattr(e, "status", None) == 3, e
        assert_logged(inst, mark, "pole_damping")
        return
    expect_refusal(inst.fmu.exitInitializationMode)
    assert_logged(inst, mark, "damping")


def test_refuses_plant_parameters_with_unstable_design_model(make_controller):
    # kh must exceed g m2 hz = 6.2 N m/rad (head tips over on the neck)
    _refused_at_exit(make_controller(), {"kh": 5.0}, "unstable")
    # ktheta + kh must exceed g Sx
    _refused_at_exit(make_controller("c2"), {"ktheta": 100.0}, "unstable")
