# reliability trial case mass_tiny_run: a mass of 1e-300 kg on a spring: the
# acceleration overflows at once (status nonfinite_state)
bodies:
  - {name: mass, mass: 1e-300, inertia: [10, 10, 10], dof: [z], initial: {z: 0.001}}
magnets:
  - {name: spring, model: spring_damper, body: mass, point: [0, 0, 0], axis: z, S0: 0.01, F0: 0, kp: 3.7e6, cp: 100}
scenario: {duration: 0.01}
