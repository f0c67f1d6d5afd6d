scenario: {duration: 1}
bodies:
  - name: frame
    mass: [12]
    dof: [z]
