# The model of repeat_bogies.yaml written out element by element.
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
  - name: bogie1
    mass: m_b + 10
    inertia: [300, 400, 400]
    position: [-1*pitch, 0, 0]
    dof: [z, pitch]
  - name: bogie2
    mass: m_b + 20
    inertia: [300, 400, 400]
    position: [0*pitch, 0, 0]
    dof: [z, pitch]
  - name: bogie3
    mass: m_b + 30
    inertia: [300, 400, 400]
    position: [1*pitch, 0, 0]
    dof: [z, pitch]
connections:
  - name: susp1
    body1: bogie1
    body2: cabin
    point: [-1*pitch, 0, 0.5]
    stiffness: [0, 0, 3e5]
    damping: [0, 0, 2e4]
    preload: [0, 0, 6000*g/3]
  - name: susp2
    body1: bogie2
    body2: cabin
    point: [0*pitch, 0, 0.5]
    stiffness: [0, 0, 3e5]
    damping: [0, 0, 2e4]
    preload: [0, 0, 6000*g/3]
  - name: susp3
    body1: bogie3
    body2: cabin
    point: [1*pitch, 0, 0.5]
    stiffness: [0, 0, 3e5]
    damping: [0, 0, 2e4]
    preload: [0, 0, 6000*g/3]
magnets:
  - name: mag1_1
    model: spring_damper
    body: bogie1
    point: [-1*0.6, 0, 0]
    axis: z
    S0: 0.01
    F0: (m_b + 10)*g/2 + 6000*g/6
    kp: k_m
    cp: 1e4
  - name: mag1_2
    model: spring_damper
    body: bogie1
    point: [1*0.6, 0, 0]
    axis: z
    S0: 0.01
    F0: (m_b + 10)*g/2 + 6000*g/6
    kp: k_m
    cp: 1e4
  - name: mag2_1
    model: spring_damper
    body: bogie2
    point: [-1*0.6, 0, 0]
    axis: z
    S0: 0.01
    F0: (m_b + 20)*g/2 + 6000*g/6
    kp: k_m
    cp: 1e4
  - name: mag2_2
    model: spring_damper
    body: bogie2
    point: [1*0.6, 0, 0]
    axis: z
    S0: 0.01
    F0: (m_b + 20)*g/2 + 6000*g/6
    kp: k_m
    cp: 1e4
  - name: mag3_1
    model: spring_damper
    body: bogie3
    point: [-1*0.6, 0, 0]
    axis: z
    S0: 0.01
    F0: (m_b + 30)*g/2 + 6000*g/6
    kp: k_m
    cp: 1e4
  - name: mag3_2
    model: spring_damper
    body: bogie3
    point: [1*0.6, 0, 0]
    axis: z
    S0: 0.01
    F0: (m_b + 30)*g/2 + 6000*g/6
    kp: k_m
    cp: 1e4
scenario:
  duration: 0.5
  rate: 200
  speed: {mode: zero}
