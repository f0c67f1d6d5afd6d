# Free bodies under disturbance loads (seed 001 §2.1.3): a 1 - cosine gust,
# a ramped step, a table from a file and an inline table, and a cosine yaw
# moment on a body with exact rotations (tests/vehicle/test_disturbance.c).
parameters:
  m_b: 2385.0
  Fw: 3.17e4
  Mw: 2.21e5
  Tg: 0.731
  t_g: 0.137
bodies:
  - {name: a, mass: m_b, dof: [y]}
  - {name: b, mass: m_b, dof: [y]}
  - {name: c, mass: m_b, dof: [y]}
  - {name: d, mass: m_b, dof: [y]}
  - {name: e, mass: m_b, inertia: [1230, 3410, 4120], dof: [roll, pitch, yaw], rotations: exact}
disturbances:
  - {name: gust, body: a, shape: cosine, t0: t_g, T: Tg, force: [0, Fw, 0]}
  - {name: stepped, body: b, shape: step, t0: t_g, T: 0.25, force: [0, Fw, 0]}
  - {name: tabled, body: c, shape: table, file: gust_table.csv, force: [0, Fw, 0]}
  - name: inline
    body: d
    shape: table
    table: [[0, 0], [0.2, 1.3], [0.5, 0.4], [0.8, 0]]
    force: [0, Fw, 0]
  - {name: yawgust, body: e, shape: cosine, t0: t_g, T: Tg, moment: [0, 0, Mw]}
scenario:
  duration: 1.0
  rate: 1000
  speed: {mode: zero}
solver:
  rtol: 1e-10
  atol: 1e-13
