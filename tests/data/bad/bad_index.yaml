scenario: {duration: 1}
bodies:
  - name: "b{q}"
    repeat: {count: 2, index: q}
    mass: 5
    dof: [z]
connections:
  - name: "c{q}"
    repeat: {count: 2, index: q}
    body1: "b{q}"
    body2: "b{q/2}"
