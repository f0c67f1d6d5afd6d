scenario: {duration: 1}
bodies:
  - {name: "front bogie", mass: 5, dof: [z]}
