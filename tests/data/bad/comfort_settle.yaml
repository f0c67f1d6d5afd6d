scenario:
  duration: 1
  comfort: {settle: -2}
bodies:
  - {name: cabin, mass: 5, dof: [z]}
