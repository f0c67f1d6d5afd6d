# Three equal continuous spans of a uniform FE girder (tests/cli/test_modes.sh):
# vertical frequency parameters lambda = L (w^2 m / EI)^(1/4) = 3.1416,
# 3.5564, 4.2975 (Blevins, "Formulas for natural frequency and mode shape",
# table 8-4); Rayleigh damping 0.023 at the first two vertical modes.
parameters:
  L: 32.6
  E: 3.45e10
  Iy: 7.85
  m: 38150          # kg/m (rho A + mass_extra)
  A: 14.2
  rho: 2500
bodies:
  - {name: car, mass: 1000, dof: [z]}
magnets:
  - {name: s, model: spring_damper, body: car, point: [0, 0, 0], S0: 0.01, F0: 1000*g, kp: 1e6, cp: 1e3}
track:
  structure:
    type: fe_girder
    name: girder
    spans: [L, L, L]
    element_length: L/12
    section: {A: A, Iy: Iy, Iz: 21.3, J: 14.2, E: E, G: 1.44e10, rho: rho, mass_extra: m - rho*A}
    supports: auto
    damping: {zeta: 0.023}
scenario: {duration: 0.1, speed: {v: 10}}
