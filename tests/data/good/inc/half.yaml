parameters: {w: 1}
include:
  - {file: quarter.yaml, prefix: "Q.", offset: [10, 0, 0]}
bodies:
  - {name: arm, mass: w, dof: [x, y, z]}
connections:
  - name: hold
    body1: track
    body2: Q.base
    point: [0, 0, 0]
    stiffness: [1, 2, 3]
