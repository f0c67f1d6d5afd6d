# The Transrapid TR08 on an infinite elastic TVE guideway at 300 km/h
# (seed 003, Schneider et al. ENOC 2022): 76-DOF heave-pitch vehicle
# (vehicle.yaml), FINE magnet forces (one per pole, 280;
# magnets_fine.yaml) under offset-free MPC per half magnet, on a ring of
# recycled simply supported girders (modal_spans, 3 modes each) with pillar
# heights and stator-pack offsets drawn statistically (seeded).
# The coarse variant is tr08_coarse_mpc.yaml (identical but for the magnets).
# Parameters and their status: docs/tr08-parameters.md; the validation
# against the paper's Figs 6-10: docs/tr08-validation.md.
parameters:
  v: 300/3.6             # m/s
  t_end: 62              # s, the paper's simulated time
  L: 24.768              # m, girder span (8 standard magnets)
  EI: 1.99e10            # N m^2, TVE girder (docs/tr08-parameters.md §7)
  mu: 7066               # kg/m
  modes: 3
  nring: 6               # spans in the ring (>= train length / L + 2)
  seed: 3                # irregularity draw
  pillar_sigma: 1.0e-3   # m
  stator_tol: 0.2e-3     # m, stator packs uniform in +-tol (docs/track-format.md)
  lead: 100              # m, smooth rigid lead-in before the girders and irregularities
  length: v*t_end + 100  # m of realised track
  rate: 500              # Hz, output
  period: 1e-3           # s, MPC sample period
  dt: period             # s, step of the fixed-step solver (at most the period)
  # MPC per half magnet (docs/tr08-validation.md §3)
  horizon: 10
  q_gap: 1e9             # 1/m^2
  q_rate: 1e2            # s^2/m^2
  r_volt: 1e-2           # 1/V^2
  v_gap: 1e-8            # m^2
  u_max: 440             # V, voltage bound +-u_max (docs/tr08-parameters.md §5)

include:
  - vehicle.yaml
  - file: magnets_fine.yaml
    parameters: {horizon: horizon, q_gap: q_gap, q_rate: q_rate, r_volt: r_volt, v_gap: v_gap,
                 period: period, u_max: u_max, u_min: -u_max}

track:
  structure_origin: lead
  structure:
    type: modal_spans
    name: gw
    ring: true
    spans: [L, L, L, L, L, L]
    EI: EI
    mass: mu
    zeta: 0.02
    modes: modes
    lines: [{name: main, ey: 0, ez: 0}]
    outputs: [{name: mid0, s: L/2}]   # midspan of ring span 0 (physical spans 0, 6, 12, ...)
  lines:
    - name: main
      irregularities:
        combine: levels
        coherent: true
        seed: seed
        x0: lead
        dx: 0.1
        length: length
        discrete: {span: L, pillar_sigma: pillar_sigma, stator_length: 4*0.258,
                   stator_tolerance: stator_tol}

scenario:
  duration: t_end
  rate: rate
  speed: {v: v}
  comfort: {settle: 2}   # s: the ride-comfort indices skip the rigid lead-in (docs/tr08-validation.md §5: t >= 2 s)
  x0: 0
  output: ["gw.*", "cb*", "ch0.*", "ch5.*", "ch8.*", "mg0.*", "mg11.*", "mg15.*"]

solver:
  coupling: monolithic
  method: rk3            # fixed step dt (src/solver/stepper_erk.c); rk4 is no more accurate
                         # here (first order at the stator steps: docs/tr08-validation.md §4)
  dt: dt
