scenario: {duration: 1}
bodies:
  - {name: frame, mass: 5, dof: [z]}
magnets:
  - name: lev
    model: single_pole
    body: frame
    point: [0, 0, 0]
    S0: 0.01
    F0: 10
    kapa: 2e-4
    R: 1
