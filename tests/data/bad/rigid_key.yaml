scenario: {duration: 1}
bodies:
  - {name: car, mass: 5, dof: [z]}
connections:
  - name: fix
    type: rigid
    body1: track
    body2: car
    stiffness: [1, 1, 1]
