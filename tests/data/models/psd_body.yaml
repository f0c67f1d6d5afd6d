# A rigid body (heave and pitch) on two spring-damper magnets at +-a, running
# at v over the vertical Fryba irregularity (seed 000 eq. 48) of one rail,
# for the output PSD of the linear model (spectral method) against the Welch
# PSD of a long run (tests/analysis/test_ss_psd.c). Every value is chosen
# for the test: heave 1.6 Hz, pitch 2.3 Hz, 12 % damping, wavelengths 2-80 m
# at 23.85 m/s, 0.3-12 Hz.
parameters:
  m: 2385
  Iy: 1450
  a: 1.37
  fz: 1.6
  k: m*(2*pi*fz)^2 / 2       # N/m per magnet
  c: 2*0.12*sqrt(k*m/2)      # N s/m per magnet
  v: 23.85
  t_end: 400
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
    x0: -50
    dx: 0.05
    length: v*t_end + 150
    vertical: {model: fryba_vertical, lambda_min: 2, lambda_max: 80, harmonics: 4000}
scenario:
  duration: t_end
  rate: 100
  speed: {v: v}
solver: {rtol: 1e-8, atol: 1e-12}
