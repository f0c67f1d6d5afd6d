scenario: {duration: 1}
bodies:
  - name: frame
    mass: 5
    dof: [z]
    position: [1, 2]
