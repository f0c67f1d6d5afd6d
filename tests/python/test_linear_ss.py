"""Model.linear(inputs=, outputs=) (tests/data/models/psd_body.yaml: a body in
heave and pitch on two spring-damper magnets at x = +-a): B, C, D against the
closed form of the 2-DOF equations (K + j w C - w^2 M) q = (k + j w c)[1, -a] r:
the frequency response C (j w I - A)^-1 B + D computed here with numpy from
the returned matrices, for a profile r(t) under mag1 (lev + j w lev_rate)."""
import math
import os

import numpy as np

import maglev
from mgcheck import SRC, check_abs, check_rel, check_true

MODEL = os.path.join(SRC, "tests", "data", "models", "psd_body.yaml")


def test_state_space_matrices():
    m = maglev.load(MODEL)
    lin = m.linear(inputs=["mag1.lev", "mag1.lev_rate", "frame.fz"], outputs=["frame.az", "mag1.gap"])
    check_true(f"inputs named ({lin.inputs})", lin.inputs == ["mag1.lev", "mag1.lev_rate", "frame.fz"])
    check_true(f"outputs named ({lin.outputs})", lin.outputs == ["frame.az", "mag1.gap"])
    check_true("shapes B (4 x 3), C (2 x 4), D (2 x 3)",
               lin.B.shape == (4, 3) and lin.C.shape == (2, 4) and lin.D.shape == (2, 3))
    p = m.parameters
    mass, Iy, k, c, a = p["m"], p["Iy"], p["k"], p["c"], p["a"]
    check_rel("D(frame.az, mag1.lev) = k/m", lin.D[0, 0], k / mass, 1e-6)
    check_abs("D(mag1.gap, mag1.lev) = 1", lin.D[1, 0], 1.0, 1e-6)
    n = lin.A.shape[0]
    for f in (0.83, 2.385):
        w = 2 * math.pi * f
        H = lin.C @ np.linalg.solve(1j * w * np.eye(n) - lin.A, lin.B) + lin.D
        kc = k + 1j * w * c
        K = np.array([[2 * kc - w * w * mass, 0.0], [0.0, 2 * kc * a * a - w * w * Iy]], dtype=complex)
        q = np.linalg.solve(K, np.array([kc, -kc * a]))
        az_ref = -w * w * q[0]
        h = H[0, 0] + 1j * w * H[0, 1]
        check_abs(f"H(mag1 profile -> frame.az) at {f} Hz vs closed form (rel.)", abs(h - az_ref) / abs(az_ref), 0, 1e-5)
        hf = H[0, 2]
        qf = np.linalg.solve(K, np.array([1.0, 0.0]))
        check_abs(f"H(frame.fz -> frame.az) at {f} Hz vs closed form (rel.)", abs(hf + w * w * qf[0]) / abs(w * w * qf[0]), 0, 1e-5)
    try:
        m.linear(inputs=["nothing*"])
        check_true("unknown input pattern raises", False)
    except maglev.Error as e:
        check_true(f"unknown input pattern raises ({e})", "matches no input" in str(e))
