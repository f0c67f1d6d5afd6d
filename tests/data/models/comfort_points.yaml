# A rigid frame on two vertical springs at +-a (tests/analysis/test_comfort_points.c):
# heave and pitch decouple, omega_z^2 = k/m, omega_p^2 = k a^2 / Iy, no
# damping, no gravity (no static deflection). The comfort point `floor`
# sits off the CG in x, y and z.
parameters:
  m: 1187
  Iy: 613
  f_z: 1.31               # Hz, heave frequency
  k: m*(2*pi*f_z)^2       # N/m, both springs together
  a: 1.135                # m, springs at +-a
  z0: 0.00217             # m, initial heave
  p0: 0.00131             # rad, initial pitch
  t_end: 40
bodies:
  - {name: frame, mass: m, inertia: [300, Iy, 700], position: [0, 0, 0.25], dof: [z, pitch],
     initial: {z: z0, pitch: p0}}
connections:
  - {name: front, body1: track, body2: frame, point: [a, 0, 0.1], stiffness: [0, 0, k/2]}
  - {name: rear, body1: track, body2: frame, point: [-a, 0, 0.1], stiffness: [0, 0, k/2]}
comfort_points:
  - {name: floor, body: frame, point: [2.385, 0.31, -0.2]}
  - {name: centre, body: frame, point: [0, 0, 0]}
scenario:
  duration: t_end
  rate: 500
  gravity: 0
  comfort: {settle: 5, window: 2}
solver: {rtol: 1e-10, atol: 1e-14}
