parameters: {n: 0}
scenario: {duration: 1}
bodies:
  - name: "b{i}"
    repeat: {count: n}
    mass: 5
    dof: [z]
