scenario: {duration: 1}
vehicles:
  - {name: maglev1}
bodies:
  - {name: frame, mass: 1, dof: [z], vehicle: maglev2}
