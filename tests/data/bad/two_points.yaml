scenario: {duration: 1}
bodies:
  - {name: frame, mass: 5, dof: [z]}
magnets:
  - name: lev
    model: single_pole
    body: frame
    points: [[0, 0, 0], [1, 0, 0]]
    S0: 0.01
    F0: 10
    kappa: 2e-4
    R: 1
