scenario: {duration: 1}
bodies:
  - name: frame
    mass: 12 kg
    dof: [z]
