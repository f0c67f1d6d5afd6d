# one bogie: a frame with four single-pole lift magnets (included by train*.yaml)
description: bogie module
parameters:
  m_bogie: 1200.5
  F_mag: m_bogie*g/4
  kappa: 2.15e-4
scenario:
  duration: 99       # ignored in included files
bodies:
  - name: frame
    mass: m_bogie
    inertia: [310.5, 620.25, 700.125]
    position: [0, 0, 0.25]
magnets:
  - name: "m{s}{k}"
    repeat: [{count: 2, index: s}, {count: 2, index: k}]
    model: single_pole
    body: frame
    point: [(2*k-3)*1.25, (2*s-3)*0.9, -0.1]
    S0: 0.01
    F0: F_mag
    kappa: kappa
    R: 0.95
    Us: 1500
    Umax: 400
