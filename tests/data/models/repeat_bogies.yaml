# Three bogies with two spring-damper magnets each under a cabin, written with
# nested repeat; tests/data/models/repeat_bogies_full.yaml is the same model
# written out element by element. Their outputs must be identical.
parameters:
  pitch: 2.5
  m_b: 800
  k_m: 2.0e6
bodies:
  - name: cabin
    mass: 6000
    inertia: [5000, 20000, 20000]
    position: [0, 0, 1.0]
    dof: [z, pitch]
    initial: {z: 0.001}
  - name: bogie{q}
    repeat: {count: 3, index: q}
    mass: m_b + 10*q
    inertia: [300, 400, 400]
    position: [(q-2)*pitch, 0, 0]
    dof: [z, pitch]
connections:
  - name: susp{q}
    repeat: {count: 3, index: q}
    body1: bogie{q}
    body2: cabin
    point: [(q-2)*pitch, 0, 0.5]
    stiffness: [0, 0, 3e5]
    damping: [0, 0, 2e4]
    preload: [0, 0, 6000*g/3]
magnets:
  - name: mag{q}_{j}
    repeat: [{count: 3, index: q}, {count: 2, index: j}]
    model: spring_damper
    body: bogie{q}
    point: [(2*j-3)*0.6, 0, 0]
    axis: z
    S0: 0.01
    F0: (m_b + 10*q)*g/2 + 6000*g/6
    kp: k_m
    cp: 1e4
scenario:
  duration: 0.5
  rate: 200
  speed: {mode: zero}
