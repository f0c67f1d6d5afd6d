scenario:
  duration: 1
  comfort: {windw: 2}
bodies:
  - {name: cabin, mass: 5, dof: [z]}
