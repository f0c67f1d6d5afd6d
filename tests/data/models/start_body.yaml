# The body of psd_body.yaml (heave 1.6 Hz, pitch 2.3 Hz, 12 % damping) on the
# same vertical Fryba irregularity, for the start in the static equilibrium on
# the irregular track (tests/analysis/test_start_equilibrium.c): the
# irregularity covers a 30 s lead-in before the chainage 0.
parameters:
  m: 2385
  Iy: 1450
  a: 1.37
  fz: 1.6
  k: m*(2*pi*fz)^2 / 2       # N/m per magnet
  c: 2*0.12*sqrt(k*m/2)      # N s/m per magnet
  v: 23.85
  t_end: 3
bodies:
  - {name: frame, mass: m, inertia: [100, Iy, 100], dof: [z, pitch]}
magnets:
  - name: "mag{i}"
    repeat: {count: 2, index: i}
    model: spring_damper
    body: frame
    point: [(3 - 2*i)*a, 0.5, 0]
    axis: z
    S0: 0.010
    F0: m*g/2
    kp: k
    cp: c
comfort_points:
  - {name: floor, body: frame, point: [1.1, 0, 0.4]}
track:
  irregularities:
    combine: components
    seed: 4711
    x0: -900
    dx: 0.05
    length: 1200
    vertical: {model: fryba_vertical, lambda_min: 2, lambda_max: 80, harmonics: 4000}
scenario:
  duration: t_end
  rate: 100
  speed: {v: v}
solver: {rtol: 1e-8, atol: 1e-12}
