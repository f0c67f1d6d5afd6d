parameters: {m: 1234.5, k: 1187000, c: 6660.7043181633571, v: 41.299999999999997}
bodies:
  - {name: body, mass: m, inertia: [100, 100, 100], dof: [z]}
magnets:
  - {name: mag, model: spring_damper, body: body, point: [0.3, 0, 0], axis: z, S0: 0.1, F0: m*g, kp: k, cp: c}
track:
  irregularities: {combine: levels, lev_left: {file: irr_sine.csv}, lev_right: {file: irr_sine.csv}, x0: -20, length: 400}
scenario: {duration: 7, rate: 400, speed: v, x0: 3.1}
solver: {rtol: 1e-10, atol: 1e-13}
