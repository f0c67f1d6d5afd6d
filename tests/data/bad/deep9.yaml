bodies: [{name: frame, mass: 1, dof: [z]}]
