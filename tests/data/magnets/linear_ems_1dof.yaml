# A rigid mass on one 2-point linear_ems unit (seed 000 §2, Table 1 magnet),
# carrying 2 G0 = 2 (mc/40 + mb/4) g, with the proposed gains of
# docs/assumptions.md; started 0.5 mm below the nominal gap.
parameters:
  g0: (23292/40 + 846/4)*9.81   # N per magnet, seed 000 eq. (3)
  m: 2*g0/9.81
  z0: -0.0005
  ka: 240
  kv: 1.02e4
  kd: 1.98e5
bodies:
  - name: mass
    mass: m
    inertia: [10, 10, 10]
    dof: [z]
    initial: {z: z0}
magnets:
  - name: ems
    model: linear_ems
    body: mass
    points: [[1, 0, 0], [-1, 0, 0]]
    axis: z
    S0: 0.010
    F0: g0
    A0: 0.383
    N0: 660
    R0: 1.6
    ka: ka
    kv: kv
    kd: kd
    L1: 280
    L2: 4e4
    d0: 0.164
scenario:
  duration: 1.0
  rate: 1000
  speed: {mode: zero}
solver:
  rtol: 1e-8
  atol: 1e-12
