scenario: {duration: 1}
bodies:
  - name: frame
    mass: 5
    inertia: [1.5, 0, 2]
