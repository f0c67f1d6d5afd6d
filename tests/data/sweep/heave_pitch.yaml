# A 2-DOF heave-pitch car on two single-pole magnets over a rigid guideway
# with Fryba's vertical irregularity (seed 000 eq. 48), its seed a parameter:
# the model of the Monte-Carlo sweep tests (tests/cli/test_sweep_*.sh) and
# of docs/python.md "A sweep over irregularity seeds". `fail_at` > 0 makes
# the runs with seed == fail_at lose levitation (an impossible gain), so a
# test has a failing point on purpose.
parameters:
  m_car: 3000           # kg
  a: 1.25               # m, magnet half-spacing
  J: m_car*a^2          # kg m^2
  v_kmh: 200
  seed: 1
  fail_at: 0            # seed whose run fails (0: none)
  Us: 4000 - 8000*(seed == fail_at)   # V/m, gap feedback of the magnets (negative: unstable)
bodies:
  - {name: car, mass: m_car, inertia: [J, J, J], dof: [z, pitch]}
magnets:
  - name: "mag{k}"
    repeat: {count: 2, index: k}
    model: single_pole
    body: car
    point: [(3 - 2*k)*a, 0, 0]
    S0: 0.010
    F0: m_car*g/2
    kappa: 0.01
    R: 1.0
    Us: Us
    Uv: 1600
    Ua: 4
track:
  irregularities:
    seed: seed
    x0: -10
    length: 200
    vertical: {model: fryba_vertical}
scenario:
  duration: 1.5
  rate: 500
  speed: {v_kmh: v_kmh}
  output: ["car.*", "mag*.gap"]
