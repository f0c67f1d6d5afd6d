scenario: {duration: 1}
bodies:
  - name: frame
    mass: 5
    inertia: [1, 1, 1]
    dof: [z, rol]
