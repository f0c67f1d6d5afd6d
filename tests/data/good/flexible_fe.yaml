# flexible track: a two-line FE girder with expressions of parameters, lines
# with their own and with track-level irregularities, magnets on either rail,
# partitioned coupling options
parameters:
  Ls: 31.25
  E: 3.45e10
  nu: 0.2
  Iy0: 4.785
  b_h: 1.1
  h_rail: 1.35
  v: 97.5
track:
  type: flexible
  structure:
    type: fe_girder
    name: girder
    spans: [Ls, 1.5*Ls]
    element_length: Ls/10
    section: {A: 6.2, Iy: Iy0, Iz: 7.5*Iy0, J: 2*Iy0, E: E, G: E/(2*(1 + nu)), rho: 2500, mass_extra: 3.4e3}
    supports: auto
    damping: {zeta: [0.02, 0.035], freqs: [2.5, 11.75]}
    lines:
      - {name: left, ey: -b_h, ez: -h_rail}
      - {name: right, ey: b_h, ez: -h_rail}
    outputs:
      - {name: P1, line: right, s: 0.4*Ls}
  lines:
    - name: left
      y: b_h
      irregularities:
        seed: 77
        line: 5
        length: 2.5*Ls + 40
        vertical: {model: fryba_vertical}
    - {name: right, y: -b_h}
  irregularities:
    seed: 4242
    length: 2.5*Ls + 40
    combine: levels
    lev_left: {model: maglev_a_omega2, parameters: {A: 2.5e-7}}
    lev_right: {model: maglev_a_omega2, parameters: {A: 3.5e-7}}
scenario: {duration: 0.75, rate: 2000, speed: v, x0: -20}
vehicles:
  - {name: up, line: left}
  - {name: down, line: right}
solver:
  coupling: partitioned
  vehicle_integrator: pim
  dt: 2.5e-4
  coupling_tol: 3.75e-9
  coupling_maxit: 35
  relaxation: fixed
  omega: 0.35
  on_noconverge: warn
bodies:
  - {name: a, mass: 2.1e4, dof: [z], vehicle: up}
  - {name: b, mass: 2.3e4, dof: [z], vehicle: down}
magnets:
  - {name: ml, model: spring_damper, body: a, point: [0, 0, -0.5], S0: 0.01, F0: 2.1e4*g, kp: 5e6, line: left, rail: left}
  - {name: mr, model: spring_damper, body: b, point: [0, 0, -0.5], S0: 0.01, F0: 2.3e4*g, kp: 5e6, line: right, rail: right}
  - {name: ma, model: spring_damper, body: b, point: [1, 0, -0.5], S0: 0.01, F0: 0, kp: 5e6, line: right}
