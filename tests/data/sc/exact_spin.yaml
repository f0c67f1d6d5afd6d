# A torque-free body with exact rotations spinning near its minor axis from
# roll, pitch, yaw of 10 degrees: energy and angular momentum are constants
# (tests/vehicle/test_exact_rotations.c).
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
scenario:
  duration: 2.0
  rate: 200
  speed: {mode: zero}
solver:
  rtol: 1e-10
  atol: 1e-14
