scenario: {duration: 1}
bodies:
  - {name: cabin, mass: 5, dof: [z]}
comfort_points:
  - {name: floor, body: cabin, pont: [1, 0, 0]}
