scenario: {duration: 1}
bodies:
  - {name: car, mass: 5, dof: [z]}
  - {name: bogie, mass: 2, dof: [z]}
connections:
  - name: spring
    body1: car
    body2: bogie
    stiffness: [0, -5, 1e4]
