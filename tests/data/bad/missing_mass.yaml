scenario: {duration: 1}
bodies:
  - name: frame
    dof: [z]
