scenario: {duration: 1}
bodies:
  - {name: frame, mass: 1200, dof: [z]}
magnets:
  - name: lev
    model: spring_damper
    body: frame
    point: [0, 0.9, -0.1]
    S0: 0.01
    kp: 1e6
    rail: centre
