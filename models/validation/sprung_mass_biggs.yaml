# A sprung mass (one-DOF vehicle: a mass on a spring whose foot moves on the
# beam) crossing a simply supported beam: the classic Biggs / Yang & Yau case
# (Yang, Yau & Wu, "Vehicle-Bridge Interaction Dynamics", 2004, §2): L = 25 m,
# E = 2.87 GPa, I = 2.9 m^4, m = 2303 kg/m, M_v = 5750 kg, k_v = 1595 kN/m,
# v = 100 km/h. The spring is a spring_damper magnet (F = F0 + kp (S - S0)):
# its gap S follows the beam under the moving foot. The vehicle starts in its
# static equilibrium at the left support (F0 = M_v g).
# Solve monolithic (default here) or partitioned: tests/guideway/test_sprung_mass.c
# compares both and checks their convergence in dt.
parameters:
  L: 25.0
  E: 2.87e9
  I: 2.9
  m: 2303.0
  Mv: 5750.0
  kv: 1595e3
  v: 100/3.6
  modes: 10
  t_end: 1.5*L/v

track:
  structure:
    type: modal_spans
    name: beam
    spans: [L]
    EI: E*I
    mass: m
    zeta: 0
    modes: modes
    lines: [{name: main, ey: 0, ez: 0}]
    outputs: [{name: mid, line: main, s: L/2}]
  lines: [{name: main}]

bodies:
  - {name: mass, mass: Mv, inertia: [1, 1, 1], dof: [z]}

magnets:
  - name: spring
    model: spring_damper
    body: mass
    point: [0, 0, 0]
    S0: 0.5
    F0: Mv*g
    kp: kv
    cp: 0

scenario:
  duration: t_end
  rate: 2000
  speed: {v: v}
  x0: 0
  output: ["beam.mid.*", "mass.*", "spring.*"]

solver:
  method: auto         # exp: the modes exactly, the step follows the load (docs/performance.md)
  coupling: monolithic
  rtol: 1e-9
  atol: 1e-13
  dt: 0.0005
