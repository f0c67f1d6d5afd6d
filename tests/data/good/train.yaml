# 10 bogies x 4 magnets on a car body, written with repeat and include
description: |
  Test model for the loader: parameters, expressions, nested repeat,
  include with prefix, offset and parameters, --set.
parameters:
  nb: 10
  pitch_b: L_car/nb
  L_car: 24.75
  m_car: 20000*1.5
  k_sec: m_car/(2*nb)*(2*pi*1.2)^2
  c_sec: 0.1*k_sec/(2*pi*1.2)
track:
  type: rigid
  lines:
    - {name: left, y: -1.25, z: 0}
    - {name: right, y: 1.25, z: 0.003}
scenario:
  duration: 2.5
  rate: 500
  speed: {v_kmh: 360}
  x0: -12.5
  output: ["*.gap", car.z]
solver: {method: bdf, rtol: 1e-7, max_steps: 20000}
include:
  - file: bogie.yaml
    prefix: "b{c}."
    repeat: {count: nb, index: c}
    offset: [(c-0.5)*pitch_b - L_car/2, 0, 0]
    parameters: {m_bogie: 1000 + 10*c}
bodies:
  - name: car
    mass: m_car
    inertia: [45000, 1.2e6, 1.21e6]
    position: [0, 0, 1.2]
    dof: [z, pitch, roll]
    initial: {z: 0.002}
connections:
  - name: "sec{c}"
    repeat: {count: nb, index: c}
    body1: car
    body2: "b{c}.frame"
    point: [(c-0.5)*pitch_b - L_car/2, 0, 0.5]
    stiffness: [0, 0, k_sec]
    damping: [0, 0, c_sec]
  - name: anchor
    type: rigid
    body1: track
    body2: b1.frame
contacts:
  - name: "skid{c}"
    repeat: {count: 2, index: c, from: 0}
    body: car
    points: [[c*2 - 1, -1, -1.1], [c*2 - 1, 1, -1.1]]
    gap: 0.005
    stiffness: 1e7
    damping: 1e4
    friction: 0.3
