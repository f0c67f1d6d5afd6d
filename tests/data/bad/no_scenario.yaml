bodies:
  - {name: frame, mass: 5, dof: [z]}
