scenario: {duration: 1}
bodies:
  - {name: frame, mass: 5, dof: [z]}
contacts:
  - name: skid
    body: frame
    point: [0, 0, -0.1]
    stiffness: 1e6
    enabled: maybe
