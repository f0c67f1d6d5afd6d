scenario: {duration: 1}
bodies:
  - name: frame
    mass: -3
