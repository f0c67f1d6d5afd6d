scenario: {duration: 1}
bodies:
  - {name: frame, mass: 5, dof: [z]}
  - {name: frame, mass: 6, dof: [z]}
