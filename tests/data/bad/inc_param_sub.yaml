parameters: {mass: 1}
bodies:
  - {name: frame, mass: mass, dof: [z]}
