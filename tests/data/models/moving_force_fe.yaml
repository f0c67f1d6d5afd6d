# The moving-force case of models/validation/moving_force_a050.yaml on a 3-D
# FE beam of 24 Euler-Bernoulli elements (consistent mass, undamped), for the
# closed-form comparison of tests/guideway/test_coupling.c (full model with the
# partitioned Newmark solution; reduced to its lowest modes for the monolithic one).
parameters:
  L: 25.0
  E: 2.87e9
  I: 2.9
  m: 2303.0
  P: 5750*9.81
  alpha: 0.5
  v_cr: (pi/L)*sqrt(E*I/m)
  v: alpha*v_cr
  t_end: 2*L/v
  nred: 0             # 0: full FE model; N: reduced to the lowest N modes
track:
  structure:
    type: fe_girder
    name: beam
    spans: [L]
    element_length: L/24
    section: {A: 1, Iy: I, Iz: I, J: 1, E: E, G: 0.4*E, rho: m}
    supports: auto
    damping: {alpha: 0, beta: 0}
    reduce_modes: nred
    lines: [{name: main, ey: 0, ez: 0}]
    outputs: [{name: mid, line: main, s: L/2}]
  lines: [{name: main}]
bodies:
  - {name: carrier, mass: 5750, dof: none}
magnets:
  - {name: force, model: spring_damper, body: carrier, point: [0, 0, 0], S0: 0.01, F0: P, kp: 0, cp: 0}
scenario:
  duration: t_end
  rate: 4000
  speed: {v: v}
  output: ["beam.mid.z"]
solver:
  coupling: partitioned   # the full FE model is stiff: Newmark (monolithic: nred > 0)
  dt: 0.00025
  rtol: 1e-8
  atol: 1e-12
