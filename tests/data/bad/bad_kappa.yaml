scenario: {duration: 1}
bodies:
  - {name: frame, mass: 5, dof: [z]}
magnets:
  - name: lev
    model: single_pole
    body: frame
    point: [0, 0, 0]
    S0: 0.01
    F0: 12.26
    kappa: 0
    R: 1
