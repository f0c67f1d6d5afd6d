scenario:
  duration: 1
  start: equilibrum
bodies:
  - {name: cabin, mass: 5, dof: [z]}
