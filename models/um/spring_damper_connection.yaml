# The spring-damper magnet model (seed 004 §29.6.1: F = F0 + kp (S - S0) +
# cp dS/dt along the magnet axis) and the same force written as a
# spring-damper connection to the track (body1: track, body2: the body,
# stiffness kp and damping cp along z only, preload F0, point at the magnet
# point): F2 = f0 - k d - c d' with d = the point's displacement = S0 - S.
# use_magnet = 1 uses two magnets, 0 two connections; both give the same time
# history (tests/magnet/test_spring_damper_connection.c). A body with vertical
# and pitch freedom so that the points' rotation terms are exercised;
# the two points carry different stiffnesses and preloads (assumption: values
# chosen for high entropy, no physical vehicle behind them).
parameters:
  use_magnet: 1
  m: 1873.5              # kg
  kp1: 2.385e6           # N/m, front
  kp2: 3.117e6           # N/m, rear
  cp1: 1.93e4            # N s/m
  cp2: 2.71e4            # N s/m
  a1: 1.37               # m, front point ahead of the CG
  a2: 1.12               # m, rear point behind the CG
  b: 0.213               # m, lateral offset of both points
  F1: m*g*a2/(a1+a2)     # N, static shares of the weight
  F2: m*g*a1/(a1+a2)
  z0: 0.0023             # m
  pitch0: 0.0017         # rad

bodies:
  - name: body
    mass: m
    inertia: [612, 1420, 1510]
    dof: [z, pitch]
    initial: {z: z0, pitch: pitch0}

magnets:
  - {name: front, model: spring_damper, body: body, point: [a1, b, 0], axis: z, S0: 0.012,
     F0: F1, kp: kp1, cp: cp1, enabled: use_magnet}
  - {name: rear, model: spring_damper, body: body, point: [-a2, b, 0], axis: z, S0: 0.012,
     F0: F2, kp: kp2, cp: cp2, enabled: use_magnet}

connections:
  - {name: front_c, body1: track, body2: body, point: [a1, b, 0],
     stiffness: [0, 0, (1-use_magnet)*kp1], damping: [0, 0, (1-use_magnet)*cp1],
     preload: [0, 0, (1-use_magnet)*F1]}
  - {name: rear_c, body1: track, body2: body, point: [-a2, b, 0],
     stiffness: [0, 0, (1-use_magnet)*kp2], damping: [0, 0, (1-use_magnet)*cp2],
     preload: [0, 0, (1-use_magnet)*F2]}

scenario:
  duration: 1.5
  rate: 1000
  speed: {mode: zero}

solver:
  rtol: 1e-11
  atol: 1e-15
