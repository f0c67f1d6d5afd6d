scenario: {duration: 1}
bodies:
  - {name: car, mass: 5, dof: [z]}
  - {name: bogie, mass: 2, dof: [z]}
connections:
  - name: spring
    stiffness: [0, 0, 1e4]
    body1: car
    body2: bogy
