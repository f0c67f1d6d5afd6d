bodies:
  - {name: "b{k}", repeat: {count: 1000, index: k}, mass: 1, dof: none}
