# One simply supported modal span (tests/cli/test_modes.sh): w_n = (n pi / L)^2
# sqrt(EI / m), modal mass m L / 2 for a unit largest deflection, participation
# int(phi) / int(phi^2) = 4 / (n pi) and effective mass 8 / (n pi)^2 for odd n
# (0 for even n), damping zeta of every mode.
parameters:
  L: 27.35
  EI: 3.1e10*2.385
  m: 2417.5
bodies:
  - {name: car, mass: 1000, dof: [z]}
magnets:
  - {name: s, model: spring_damper, body: car, point: [0, 0, 0], S0: 0.01, F0: 1000*g, kp: 1e6, cp: 1e3}
track:
  structure:
    type: modal_spans
    name: span
    spans: [L]
    EI: EI
    mass: m
    zeta: 0.0185
    modes: 6
scenario: {duration: 0.1, speed: {v: 10}}
