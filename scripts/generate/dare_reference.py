"""Writes tests/data/dare_reference.json: reference solutions of the discrete algebraic Riccati
equation from scipy.linalg.solve_discrete_are, for the Rust tests of seatvib-control's
`solve_discrete_are` / `kalman_predictor` / `observer::kalman_problem`.

Cases (all deterministic):
- two random control problems (numpy default_rng seeds 1 and 2; A with eigenvalues outside the
  unit circle, Q = C^T C positive semidefinite, R positive definite);
- the observer problem of the PolePlacementController (default model, default noise levels
  and sensors, h = 1 ms), its F, H, Q, R built here in numpy from seatvib/data/reference.json's
  A, Bw, Bu and parameters by the formulas of crates/control/src/observer.rs's module doc
  (the continuous model exactly discretised with a and u held),
  independently of the Rust code; P = solve_discrete_are(F^T, H^T, Q, R) and the predictor
  gain L = F P H^T (H P H^T + R)^-1.

Run: .venv/bin/python scripts/generate/dare_reference.py   (prints the scipy version it used)
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import scipy
import scipy.linalg as sl

# the exact discretisation with the inputs held (scipy's expm of the augmented matrix)
from seatvib.observer import expm_hold

ROOT = Path(__file__).resolve().parents[2]
OUT = ROOT / "tests" / "data" / "dare_reference.json"
H_REF = 1e-3

# the documented defaults (crates/control/src/observer.rs, NoiseLevels::DEFAULT)
NOISE = dict(load_force=0.5, load_moment=0.05, gyro=1e-3, acc=0.02, pitch_acc=0.02, seat_travel=0.2,
             seat_tilt=0.05, body_force=1.0, body_moment=0.1, bias_drift=1e-3, pitch_bias_drift=1e-3)
SENSORS = (True, True, True, False)  # seat_Fx, seat_Fz, seat_My, theta1_dot


def random_case(seed: int, n: int, m: int) -> dict:
    rng = np.random.default_rng(seed)
    a = rng.standard_normal((n, n))
    a *= 1.3 / max(abs(np.linalg.eigvals(a)))  # spectral radius 1.3: unstable open loop
    b = rng.standard_normal((n, m))
    c = rng.standard_normal((m, n))
    q = c.T @ c
    r0 = rng.standard_normal((m, m))
    r = r0 @ r0.T + m * np.eye(m)
    x = sl.solve_discrete_are(a, b, q, r)
    return {"a": a.tolist(), "b": b.tolist(), "q": q.tolist(), "r": r.tolist(), "x": x.tolist()}


def observer_problem(ref: dict, h: float, noise: dict = NOISE, sensors=SENSORS) -> dict:
    """F, Ga, Gu, H, Q, R of the observer (crates/control/src/observer.rs module doc)."""
    A, Bw, Bu = (np.array(ref[k], dtype=float) for k in ("A", "Bw", "Bu"))
    p = ref["parameters"]
    p = {k: (v["value"] if isinstance(v, dict) else v) for k, v in p.items()}
    n = 19
    i3 = np.eye(3)
    # continuous model: x' = A x + Bw [ub; vb] + Bu u, ub' = vb, vb' = a - b, b' = 0
    Ac = np.zeros((n, n))
    Ac[:10, :10] = A
    Ac[:10, 10:16] = Bw
    Ac[10:13, 13:16] = i3
    Ac[13:16, 16:19] = -i3
    Bc = np.zeros((n, 6))  # inputs [a; u]
    Bc[13:16, :3] = i3
    Bc[:10, 3:] = Bu
    F, G = expm_hold(Ac, Bc, h)
    Ga, Gu = G[:, :3], G[:, 3:]
    H = np.zeros((7, n))
    for i, (k, c) in enumerate([(p["kx"], p["cx"]), (p["kz"], p["cz"]), (p["ktheta"], p["ctheta"])]):
        if sensors[i]:
            H[i, i], H[i, 10 + i], H[i, 5 + i], H[i, 13 + i] = k, -k, c, -c
    if sensors[3]:
        H[3, 7] = 1.0
    H[4:7, 10:13] = i3
    s = H_REF / h
    nz = noise
    levels = [nz["load_force"], nz["load_force"], nz["load_moment"], nz["gyro"],
              nz["seat_travel"], nz["seat_travel"], nz["seat_tilt"]]
    used = list(sensors) + [True] * 3
    R = np.diag([lv * lv * s if u else 1.0 for lv, u in zip(levels, used)])
    acc = np.diag([nz["acc"] ** 2, nz["acc"] ** 2, nz["pitch_acc"] ** 2]) * s
    load = np.diag([nz["body_force"] ** 2, nz["body_force"] ** 2, nz["body_moment"] ** 2]) * s
    Q = Ga @ acc @ Ga.T + Gu @ load @ Gu.T
    Q[16:19, 16:19] += np.diag([nz["bias_drift"] ** 2, nz["bias_drift"] ** 2,
                                nz["pitch_bias_drift"] ** 2]) * h
    return {"F": F, "Ga": Ga, "Gu": Gu, "H": H, "Q": Q, "R": R}


def kalman(F, H, Q, R):
    P = sl.solve_discrete_are(F.T, H.T, Q, R)
    L = F @ P @ H.T @ np.linalg.inv(H @ P @ H.T + R)
    return P, L


def main():
    ref = json.loads((ROOT / "python" / "src" / "seatvib" / "data" / "reference.json").read_text())
    prob = observer_problem(ref, H_REF)
    P, L = kalman(prob["F"], prob["H"], prob["Q"], prob["R"])
    out = {
        "provenance": (f"scripts/generate/dare_reference.py with numpy {np.__version__}, scipy "
                       f"{scipy.__version__} (scipy.linalg.solve_discrete_are); observer problem "
                       "from seatvib/data/reference.json"),
        "random_4x2": random_case(1, 4, 2),
        "random_6x3": random_case(2, 6, 3),
        "observer_default_h1ms": {
            "h": H_REF,
            **{k: v.tolist() for k, v in prob.items()},
            "P": P.tolist(),
            "L": L.tolist(),
            "poles_abs_sorted": sorted(np.abs(np.linalg.eigvals(prob["F"] - L @ prob["H"])).tolist(),
                                       reverse=True),
        },
    }
    OUT.write_text(json.dumps(out, indent=1) + "\n")
    print(f"wrote {OUT} ({out['provenance']})")


if __name__ == "__main__":
    main()
