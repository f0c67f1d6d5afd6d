# A controlled single-pole EMS magnet (seed 004 §29.6.2) carrying 950 kg
# across the Biggs beam at 40 m/s: the magnet pulls the rail down while it
# passes, and the gap controller follows the deflecting span. Used to compare
# the monolithic and partitioned coupling (tests/guideway/test_coupling.c).
parameters:
  L: 25.0
  E: 2.87e9
  I: 2.9
  m: 2303.0
  v: 40
track:
  structure:
    type: modal_spans
    name: beam
    spans: [L]
    EI: E*I
    mass: m
    zeta: 0.02
    modes: 8
    lines: [{name: main, ey: 0, ez: 0}]
    outputs: [{name: mid, line: main, s: L/2}]
  lines: [{name: main}]
bodies:
  - {name: magnet, mass: 950, dof: [z]}
magnets:
  - {name: lev, model: single_pole, body: magnet, point: [0, 0, 0], axis: z, S0: 0.01,
     F0: 950*g, kappa: 0.01, R: 1, Us: 4000, Uv: 800, Ua: 4}
scenario:
  duration: 1.5*L/v
  rate: 2000
  speed: {v: v}
  output: ["lev.gap", "beam.mid.z"]
solver:
  rtol: 1e-9
  atol: 1e-12
