# Two bodies in a vertical chain (tests/analysis/test_modes_named.c): track
# -- k1 -- lower -- k2 -- upper, undamped, no gravity; a free longitudinal
# coordinate of `upper` (no stiffness: a double zero eigenvalue).
parameters:
  m1: 813
  m2: 2385
  k1: 3.17e6
  k2: 4.41e5
bodies:
  - {name: lower, mass: m1, inertia: [10, 10, 10], dof: [z]}
  - {name: upper, mass: m2, inertia: [10, 10, 10], position: [0, 0, 1], dof: [x, z]}
connections:
  - {name: primary, body1: track, body2: lower, point: [0, 0, 0], stiffness: [0, 0, k1]}
  - {name: secondary, body1: lower, body2: upper, point: [0, 0, 0.5], stiffness: [0, 0, k2]}
scenario: {duration: 1, gravity: 0}
