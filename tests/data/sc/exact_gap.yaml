# Two canted modules per side (seed 001 Fig. 2, eqs 3-4) on a body with exact
# rotations and the gap vector of eq. (7); constant module forces (spring
# constant 0) so that eqs (8)-(11) can be checked by hand
# (tests/vehicle/test_exact_rotations.c).
parameters:
  Nm: 2
  l_m: 2.385
  w_c: 1.137
  h_c: 0.813
  h0: 0.040
  beta: atan(w_c/h_c)        # rad: forces through the vehicle axis
  M_v: 20385.0
  f0: M_v*g/(2*Nm*cos(beta))
bodies:
  - name: car
    mass: M_v
    inertia: [31400, 512000, 527000]
    dof: [y, z, roll, pitch, yaw]
    rotations: exact
magnets:
  - name: "mod{j}_{s}"
    repeat: [{count: Nm, index: j}, {count: 2, index: s}]
    model: spring_damper
    gap: vector
    body: car
    point: [l_m*((Nm + 1)/2 - j), (2*s - 3)*w_c, -h_c]
    axis: z
    cant: (2*s - 3)*beta*180/pi
    S0: h0
    F0: f0
    kp: 0
scenario:
  duration: 0.1
  speed: {mode: constant, v: 134}
