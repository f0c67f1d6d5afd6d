# A five-DOF body (y, z, roll, pitch, yaw) on eight spring-damper magnets
# (four vertical, four lateral pairs), started 1e-4 rad off: the exact and
# the small-angle rotations must agree to second order
# (tests/vehicle/test_exact_rotations.c). The points lie in the CG plane and
# the lateral magnets carry no preload: a preload F0 at an arm below the CG
# turns with the body by a first-order moment (its geometric stiffness) that
# the small-angle point maps do not have (docs/sc-validation.md).
parameters:
  m: 3185.0
  kp: 2.13e6
  kl: 1.37e6
  cp: 4.1e3
  a: 1.0e-4          # rad, amplitude of the initial angles
  vy: 0.0021         # m/s, initial lateral velocity
  x_m: 1.385
  y_v: 0.72
  y_l: 0.91
bodies:
  - name: box
    mass: m
    inertia: [1230, 4170, 4560]
    dof: [y, z, roll, pitch, yaw]
    initial: {y: 0.43*a, z: -0.61*a, roll: a, pitch: -0.8*a, yaw: 0.9*a}
    initial_velocity: {y: vy, roll: 37*a, pitch: 21*a, yaw: -29*a}
magnets:
  - name: "v{i}_{s}"
    repeat: [{count: 2, index: i}, {count: 2, index: s}]
    model: spring_damper
    body: box
    point: [(3 - 2*i)*x_m, (3 - 2*s)*y_v, 0]
    axis: z
    S0: 0.040
    F0: m*g/4
    kp: kp
    cp: cp
  - name: "l{i}_{s}"
    repeat: [{count: 2, index: i}, {count: 2, index: s}]
    model: spring_damper
    body: box
    point: [(3 - 2*i)*x_m, (3 - 2*s)*y_l, 0]
    axis: [0, 3 - 2*s, 0]
    S0: 0.040
    F0: 0
    kp: kl
    cp: cp
scenario:
  duration: 0.3
  rate: 2000
  speed: {mode: constant, v: 134}
solver:
  rtol: 1e-11
  atol: 1e-15
