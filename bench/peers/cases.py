"""The benchmark cases of bench/peers: the maglev command line of each, its
solver settings (the model file's `solver:` section), output rate and
duration, and the channels compared (maglev column -> peer channel key).

`tol` lists the (rtol, atol) a peer solver runs at when the model's own
tolerances do not reach the agreement criterion; every entry is reported
in the README's agreement table."""

import math

ROOT_MODELS = "models"  # relative to the repository root

L_BIGGS, EI_BIGGS, M_BIGGS = 25.0, 2.87e9 * 2.9, 2303.0
V_MF = 0.5 * (math.pi / L_BIGGS) * math.sqrt(EI_BIGGS / M_BIGGS)

CASES = {
    "bogie4": dict(
        model="um/bogie_6dof.yaml", set=[], duration=4.0, rate=500, rtol=1e-8, atol=1e-11,
        max_step=0.0, quick=True,
        channels={"frame.z": "frame.z", "LMagnet_L1.gap": "LMagnet_L1.gap",
                  "LMagnet_L1.current": "LMagnet_L1.current"}),
    "bogie40": dict(
        model="um/bogie_6dof.yaml", set=[], duration=40.0, rate=500, rtol=1e-8, atol=1e-11,
        max_step=0.0, quick=False,
        channels={"frame.z": "frame.z", "LMagnet_L1.gap": "LMagnet_L1.gap",
                  "LMagnet_L1.current": "LMagnet_L1.current"}),
    "sprung10": dict(
        model="validation/sprung_mass_biggs.yaml", set=["modes=10"],
        duration=1.5 * L_BIGGS / (100 / 3.6), rate=2000, rtol=1e-9, atol=1e-13, max_step=0.0,
        quick=True, channels={"beam.mid.z": "mid.z", "mass.z": "mass.z"}),
    "sprung50": dict(
        model="validation/sprung_mass_biggs.yaml", set=["modes=50"],
        duration=1.5 * L_BIGGS / (100 / 3.6), rate=2000, rtol=1e-9, atol=1e-13, max_step=0.0,
        quick=False, channels={"beam.mid.z": "mid.z", "mass.z": "mass.z"}),
    "moving20": dict(
        model="validation/moving_force_a050.yaml", set=[], duration=2 * L_BIGGS / V_MF,
        rate=4000, rtol=1e-8, atol=1e-12, max_step=0.0, quick=True,
        channels={"biggs_beam.mid.z": "mid.z", "biggs_beam.mid.vz": "mid.vz"}),
    "car_rigid": dict(
        model="cme/car.yaml", set=["z0_c=0.001"], duration=2.0, rate=200, rtol=1e-7, atol=1e-9,
        max_step=0.0, quick=True,
        channels={"cabin.z": "cabin.z", "ems1_1_1.1.gap": "ems1_1_1.1.gap",
                  "ems1_1_1.current": "ems1_1_1.current"}),
    "car_flex": dict(
        model="cme/single_line_1car_smooth_mono.yaml", set=[], duration=1.0, rate=200,
        rtol=1e-7, atol=1e-10, max_step=0.002, quick=False, structure=True,
        channels={"bridge.P3.z": "P3.z", "bridge.M1.z": "M1.z",
                  "left.car1.cabin.z": "cabin.z"}),
}

# peer solvers in timing order
SCIPY = ["BDF", "LSODA", "RK45", "DOP853"]
OCTAVE = ["ode15s", "ode45"]

# tightened (rtol, atol) per (case, solver), where the model's tolerances
# do not reach the agreement criterion (found with run.py --calibrate).
# None needed at 6ad8352 (run.py --calibrate, 2026-12-15): every peer
# agrees with maglev at the model file's tolerances (README.md).
TOL = {}


def sample_times(duration, rate):
    """maglev's output samples: t_k = k / rate for t_k <= duration (1 + 1e-14)."""
    dt = 1.0 / rate
    ts, k = [], 0
    while k * dt <= duration * (1 + 1e-14):
        ts.append(min(k * dt, duration))
        k += 1
    return ts


def build(name, structure_dir=None):
    """The peer model of a case (python/models.py)."""
    import models
    if name.startswith("bogie"):
        return models.bogie_6dof()
    if name.startswith("sprung"):
        return models.sprung_mass_biggs(int(name[6:]))
    if name == "moving20":
        return models.moving_force(0.5, 20)
    if name == "car_rigid":
        return models.cme_car(z0_c=0.001, v=27.78)
    if name == "car_flex":
        st = models.load_structure(structure_dir, "left", ["P3", "M1"])
        return models.cme_car(z0_c=0.0, v=100 / 3.6, x0=-41 / 6, structure=st)
    raise KeyError(name)
