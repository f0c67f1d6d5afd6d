# Bench of the partitioned coupling (bench/bench_coupling.c, bench/README.md):
# the seed-000 280 m continuous box girder (85 + 110 + 85 m, full FE model,
# 2 m elements, two lines at +-2.1 m, Rayleigh damping zeta = 0.03 at the
# first two vertical modes) crossed by one CME car (models/cme/car.yaml,
# 55 DOF, 40 magnets in 20 linear_ems units, 210 states) on the left line at
# 100 km/h for 12 s; partitioned, dt = 1 ms, precise integration of the car
# (bench_coupling also runs it with CVODE). Bridge data as
# models/cme/double_line_1car_smooth.yaml (docs/assumptions.md).
parameters:
  v: 100/3.6
  x_front: 41/6          # m, first magnet ahead of the car centre
  t_end: 12
  E_c: 3.45e10
  G_c: 1.44e10
  rho_c: 2600
  A_m: 8.6
  Iy_m: 61.2
  Iz_m: 75
  J_m: 30
  m_track: 9000
  h_pier: 6.5
  h_mid: 3.5
  p_I: 2.2
  e_line: 2.1
  z_rail: 2.0

track:
  structure:
    type: fe_girder
    name: bridge
    spans: [85, 110, 85]
    element_length: 2
    section: {A: A_m, Iy: Iy_m, Iz: Iz_m, J: J_m, E: E_c, G: G_c, rho: rho_c, mass_extra: m_track}
    depth_law: {type: parabolic, h_pier: h_pier, h_mid: h_mid, p: p_I}
    supports:
      - {x: 0, type: roller}
      - {x: 85, type: pinned}
      - {x: 195, type: roller}
      - {x: 280, type: roller}
    damping: {zeta: 0.03}
    lines:
      - {name: left, ey: -e_line, ez: -z_rail}
      - {name: right, ey: e_line, ez: -z_rail}
    outputs:
      - {name: M3, line: left, s: 140}
  lines:
    - name: left
    - name: right

vehicles:
  - name: car
    line: left
    direction: 1
    speed: {v: v}
    x0: -x_front

include:
  - file: ../../models/cme/car.yaml
    vehicle: car

scenario:
  duration: t_end
  rate: 100
  output: ["bridge.*", "cabin.*"]

solver:
  coupling: partitioned
  vehicle_integrator: pim
  dt: 0.001
  coupling_tol: 1e-9
  coupling_maxit: 20
  relaxation: aitken
