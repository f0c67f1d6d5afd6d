# A torque-free body with exact rotations spinning near its minor axis from
# roll, pitch, yaw of 10 degrees: energy and angular momentum are constants
# (tests/vehicle/test_exact_rotations.c); the comfort point's acceleration
# against the finite differences of its position T r.
parameters:
  ang: 10*pi/180
bodies:
  - name: top
    mass: 2385.0
    inertia: [1230, 3410, 4120]
    dof: [roll, pitch, yaw]
    rotations: exact
    initial: {roll: ang, pitch: ang, yaw: ang}
    initial_velocity: {roll: 3.1, pitch: 0.42, yaw: -0.37}
comfort_points:
  - {name: tip, body: top, point: [1.37, -0.52, 0.81]}
scenario:
  duration: 2.0
  rate: 1000
  speed: {mode: zero}
solver:
  rtol: 1e-10
  atol: 1e-14
