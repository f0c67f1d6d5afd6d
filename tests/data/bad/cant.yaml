scenario: {duration: 1}
bodies:
  - {name: frame, mass: 5, dof: [z]}
magnets:
  - name: guide
    model: spring_damper
    body: frame
    point: [0, 0, 0]
    axis: y
    cant: 90
    S0: 0.01
    kp: 1e5
