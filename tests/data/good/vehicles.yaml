# vehicles, speed profiles, lines, booleans, solver and scenario options
parameters: {v1: 27.5}
track:
  lines: [{name: up, y: -2.5}, {name: down, y: 2.5, z: 0.01}]
scenario:
  duration: 4
  gravity: 9.80665
  speed: {mode: profile, profile: [[0, 0], [2, v1], [4, v1]]}
  stop_kinetic_energy: 1.5
  stop_min_time: 0.5
  output: "*"
vehicles:
  - name: "train{n}"
    repeat: {count: 2, index: n}
    line: up
  - name: back
    line: down
    direction: -1
    x0: 150
    speed: 33.3
solver:
  method: adams
  linear_solver: band
  atol: 1e-8
  max_step: 1e-3
  init_step: 1e-5
bodies:
  - {name: a, mass: 1, dof: [z], vehicle: back}
  - {name: b, mass: 1, dof: [z]}
contacts:
  - name: stop
    body: a
    point: [0, 0, -0.5]
    normal: -y
    stiffness: 5e5
    enabled: off
