bodies:
  - name: base
    mass: 3.25
    inertia: [1, 2, 3]
    position: [0.5, 0, 0]
