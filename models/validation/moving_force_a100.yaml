# Moving constant force over a simply supported beam, undamped, speed
# parameter alpha = v/v_cr = 1.0 (Fryba 1972, "Vibration of solids and
# structures under moving loads", ch. 1; the Biggs beam). A force P moves at
# constant speed v from s = 0 (the left support) to s = L; the midspan
# deflection (output point 'mid' of structure 'biggs_beam') follows the
# closed-form series
#   w(x,t) = w0 sum_j [sin(j w t) - (alpha/j) sin(w_j t)] / [j^2 (j^2 - alpha^2)] sin(j pi x/L),
#   w0 = 2 P L^3/(pi^4 E I), w = pi v/L, w_j = j^2 (pi/L)^2 sqrt(E I/m),
# followed by free vibration until t = 2 L/v.
#
# Runnable model: the "vehicle" is one body without free DOF carrying a
# spring_damper magnet with kp = cp = 0, i.e. the constant force F0 = P on the
# guideway at the body's point, starting at chainage 0 (structure_origin 0).
# The structure section alone is also read by tests/guideway/test_struct_yaml.c
# (parameters evaluated in order, then track.structure). The modal span uses
# 20 sine modes; an equivalent FE girder is given in the comment at the end.
parameters:
  L: 25.0              # m, span
  E: 2.87e9            # Pa
  I: 2.9               # m^4
  m: 2303.0            # kg/m
  P: 5750*9.81         # N, moving force (down)
  alpha: 1.0
  v_cr: (pi/L)*sqrt(E*I/m)   # m/s, = 238.9
  v: alpha*v_cr        # m/s
  t_end: 2*L/v         # s

track:
  structure:
    type: modal_spans
    name: biggs_beam
    spans: [L]
    EI: E*I
    mass: m
    zeta: 0
    modes: 20
    lines:
      - {name: main, ey: 0, ez: 0}
    outputs:
      - {name: mid, line: main, s: L/2}
    newmark: {gamma: 0.5, beta: 0.25}
  structure_origin: 0
  lines: [{name: main}]

scenario:
  duration: t_end
  rate: 4000           # Hz
  speed: {v: v}
  x0: 0                # the force point (vehicle origin) at the left support

bodies:
  - {name: carrier, mass: 5750, dof: none}

magnets:
  - name: force
    model: spring_damper
    body: carrier
    point: [0, 0, 0]
    S0: 0.01
    F0: P              # constant: kp = cp = 0
    kp: 0
    cp: 0

solver:
  method: auto         # exp: the modes exactly, the step follows the load (docs/performance.md)
  coupling: monolithic
  rtol: 1e-8
  atol: 1e-12

# FE alternative (same closed form within 0.05 % with 24 elements):
#   structure:
#     type: fe_girder
#     spans: [L]
#     element_length: L/24
#     section: {A: 1, Iy: I, Iz: I, J: 1, E: E, G: 0.4*E, rho: m}
#     supports: auto
#     damping: {alpha: 0, beta: 0}
#     outputs: [{name: mid, s: L/2}]
