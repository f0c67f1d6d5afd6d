scenario: {duration: 1}
bodies:
  - name: "b{e}"
    repeat: {count: 2, index: e}
    mass: 1
    dof: [z]
