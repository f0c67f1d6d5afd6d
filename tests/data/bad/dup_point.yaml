scenario: {duration: 1}
bodies:
  - {name: frame, mass: 5, dof: [z]}
magnets:
  - name: a
    model: spring_damper
    body: frame
    points: [[0, 0, 0], [1, 0, 0]]
    point_names: [p1, p2]
    S0: 0.01
    kp: 1e5
  - name: b
    model: spring_damper
    body: frame
    points: [[0, 1, 0], [1, 1, 0]]
    point_names: [p3, p1]
    S0: 0.01
    kp: 1e5
