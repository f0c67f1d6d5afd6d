# A rigid mass on one U-shaped magnet (seed 004 §29.6.3) free in y and z,
# shifted 0.2 mm laterally: the undamped lateral oscillation has the
# small-shift stiffness k = F lambda / S0 with F = F0/(1 + lambda) (Model A)
# or F = F0 (Model B). `model` and `lambda` are set by the test. With a
# staggered shift ls the mass oscillates about y = -ls.
parameters:
  m: 975.0
  F0: m*9.81
  lam: 0.3
  y0: 0.0002
  ls: 0              # m, staggered lateral shift of the magnet (seed 004 §29.8.3)
bodies:
  - name: mass
    mass: m
    inertia: [10, 10, 10]
    dof: [y, z]
    initial: {y: y0}
magnets:
  - name: um
    model: u_shaped_a
    body: mass
    point: [0, 0, 0]
    axis: z
    lateral: y
    lateral_shift: ls
    S0: 0.008
    F0: F0
    kappa: 0.0113
    R: 1.07
    Us: 2000
    Uv: 820
    Ua: 4
    lambda: lam
scenario:
  duration: 0.5
  rate: 20000
  speed: {mode: zero}
solver:
  rtol: 1e-9
  atol: 1e-13
