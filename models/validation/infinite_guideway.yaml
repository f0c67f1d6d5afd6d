# The infinite elastic guideway by moving system boundaries (seed 003 Fig. 4):
# a damped sprung mass (the Biggs / Yang & Yau vehicle, with a suspension
# damper so that its response becomes span-periodic) runs at 300 km/h over
# an endless chain of identical simply supported spans, modelled by a ring of
# three spans (`ring: true`): the span the vehicle has left is reset (its
# modal states zeroed) and placed ahead. The channels beam.under.* give the
# physical span carrying the vehicle and its midspan motion.
# tests/guideway/test_infinite_guideway.c compares 50 spans crossed on this
# ring with 50 explicit spans (the same model with `ring: false` and 50
# spans), partitioned (Newmark + precise integration) and monolithic.
parameters:
  L: 25.0            # m, span
  E: 2.87e9
  I: 2.9
  m: 2303.0          # kg/m
  Mv: 5750.0         # kg
  kv: 1595e3         # N/m
  cv: 0.1*2*sqrt(kv*Mv)   # N s/m, suspension damping (10 %)
  v: 300/3.6         # m/s
  modes: 4
  nspans: 50         # spans crossed
  t_end: nspans*L/v

track:
  structure:
    type: modal_spans
    name: beam
    ring: true
    spans: [L, L, L]
    EI: E*I
    mass: m
    zeta: 0.02
    modes: modes
    lines: [{name: main, ey: 0, ez: 0}]
  lines: [{name: main}]

bodies:
  - {name: mass, mass: Mv, inertia: [1, 1, 1], dof: [z]}

magnets:
  - name: spring
    model: spring_damper
    body: mass
    point: [0, 0, 0]
    S0: 0.5
    F0: Mv*g
    kp: kv
    cp: cv

scenario:
  duration: t_end
  rate: 500
  speed: {v: v}
  x0: 0
  output: ["beam.under.*", "mass.*", "spring.*"]

solver:
  coupling: partitioned
  vehicle_integrator: pim
  dt: 0.001
  coupling_tol: 1e-10
  relaxation: aitken
