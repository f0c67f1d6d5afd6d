# A rigid body of mass m on one spring-damper magnet (seed 004 §29.6.1):
# F = F0 + kp (S - S0) + cp dS/dt. With F0 = 0 the static deflection is m g / kp;
# the free vibration has the natural frequency sqrt(kp/m) and damping ratio
# cp / (2 sqrt(kp m)). Used by the foundation tests against these closed forms.
parameters:
  m: 2385.0          # kg
  kp: 3.7e6          # N/m
  zeta: 0.05         # damping ratio
  cp: 2*zeta*sqrt(kp*m)
  F0: m*g            # N: carries the weight at the nominal gap
  z0: 0.0012         # m, initial offset

bodies:
  - name: mass
    mass: m
    inertia: [10, 10, 10]
    dof: [z]
    initial: {z: z0}

magnets:
  - name: spring
    model: spring_damper
    body: mass
    point: [0, 0, 0]
    axis: z
    S0: 0.010
    F0: F0
    kp: kp
    cp: cp

scenario:
  duration: 1.0
  rate: 2000
  speed: {mode: zero}

solver:
  rtol: 1e-9
  atol: 1e-13
