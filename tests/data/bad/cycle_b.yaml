include:
  - file: cycle_a.yaml
bodies:
  - {name: frame, mass: 5, dof: [z]}
