scenario: {duration: 1}
bodies:
  - {name: frame, mass: 5, dof: [z]}
magnets:
  - name: lev
    model: spring_damper
    body: frame
    point: [0, 0, 0]
    axis: [0, 0, 0]
    S0: 0.01
    kp: 1e5
