# A rigid mass on one sc_hybrid module (seed 001 §2.2) carrying F0, with the
# PD + acceleration trim-voltage law placed at a 30 rad/s, zeta = 0.7 pair and
# a 50 1/s real pole (tests/magnet/test_sc_hybrid.c); 0.5 mm below nominal.
parameters:
  F0: 41370.0
  m: F0/9.81
  z0: -0.0005
bodies:
  - name: mass
    mass: m
    inertia: [10, 10, 10]
    dof: [z]
    initial: {z: z0}
magnets:
  - name: sc
    model: sc_hybrid
    body: mass
    point: [0, 0, 0]
    axis: z
    S0: 0.0253
    F0: F0
    Am: 0.0817
    nm: 2
    Nsc: 1210
    Nn: 97
    Rc: 0.43
    Us: 14232.1
    Uv: 683.499
    Ua: 15.8289
scenario:
  duration: 1.0
  rate: 1000
  speed: {mode: zero}
solver:
  rtol: 1e-8
  atol: 1e-12
