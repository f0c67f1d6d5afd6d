# One car of the Changsha Maglev Express (CME), seed 000 §2 and Table 1:
# a cabin on 10 levitation bogies (5 bogie modules, each a left and a right
# bogie joined by anti-roll beams), 5 DOF per body (y, z, roll, pitch, yaw;
# no longitudinal DOF): 55 DOF. 40 linearised EMS magnets, two adjacent ones
# sharing one current and one controller with a state observer (20
# `linear_ems` units of 2 points, eqs 2-7, 24-30): 20 currents + 40 estimated
# gaps + 40 estimated gap rates, so 55 + 55 + 100 = 210 states (eq. 31).
#
# Coordinates. Seed 000 uses x along the track, y VERTICAL, z LATERAL; ours
# are x along the track, y lateral (to the left), z up. So the seed's
# k_cy/c_cy (vertical secondary) are our z entries, k_cz/c_cz (lateral) our
# y entries; the seed's k_by/c_by (vertical, 4e8 / 1e6) between the bogie
# halves are our z, k_bz/c_bz (lateral, 4300 / 2100) our y; the seed's
# pitch about its z (lateral) axis is our pitch about y, its yaw about its y
# (vertical) axis our yaw about z, and its lateral air gap Δz_e our y shift.
# Origin of the vehicle frame: the car centre at the nominal level of the
# magnet pole faces; j = 1 is the front module (x > 0), side s = 1 is left
# (y > 0), s = 2 right.
#
# Checks (tests/cli/test_cme_car.sh): `maglev check` 55 DOF, 210 states,
# static load G0 = 7787.18 N on every magnet at zero displacement (the
# preloaded nominal state is the static equilibrium); `maglev linear`: all
# 210 eigenvalues Re <= -0.228 1/s, zeta >= 0.03 (lateral passive modes),
# >= 0.70 (vertical/controller modes); from `--set z0_c=0.001` the cabin
# returns at the cabin-bounce eigenvalue -2.07 1/s.
#
# Every geometric quantity below is an ASSUMPTION (the seed gives only the
# masses, inertias, stiffnesses, dampings, magnet data and the cabin size);
# see docs/assumptions.md, "CME car (seed 000)".
description: >
  Changsha Maglev Express car (seed 000 Table 1): cabin + 10 bogies, 55 DOF,
  20 two-magnet linear_ems units with observers, 210 states. Smooth rigid
  guideway, constant speed.

parameters:
  # --- Table 1 masses and inertias
  m_c: 23292             # kg, cabin body
  m_b: 846               # kg, one bogie (one side of a bogie module)
  J_cx: 66800            # kg m^2, cabin roll
  J_cy: 210000           # kg m^2, cabin pitch
  J_cz: 193000           # kg m^2, cabin yaw
  J_bx: 963              # kg m^2, bogie roll
  J_by: 1800             # kg m^2, bogie pitch
  J_bz: 268              # kg m^2, bogie yaw
  # --- Table 1 secondary suspension (per spring-damper; seed axes -> ours)
  k_cx: 9.0e5            # N/m, longitudinal (our x)
  k_cy: 1.4e5            # N/m, vertical (seed y -> our z)
  k_cz: 6000             # N/m, lateral (seed z -> our y)
  c_cx: 5.0e4            # N s/m
  c_cy: 7.0e4            # N s/m
  c_cz: 4000             # N s/m
  # --- Table 1 spring-dampers between left and right bogie (anti-roll beams)
  k_by: 4.0e8            # N/m, vertical (seed y -> our z)
  k_bz: 4300             # N/m, lateral (seed z -> our y)
  c_by: 1.0e6            # N s/m
  c_bz: 2100             # N s/m
  # --- Table 1 magnets
  mu0: 4*pi*1e-7         # H/m
  A0: 0.383              # m^2, pole face area
  N0: 660                # coil turns
  R0: 1.6                # Ohm
  h0: 0.010              # m, nominal air gap
  d0: 0.164              # m, magnet width (guide force ke = 2 G0/(pi d0), eq. 7)
  G0: (m_c/40 + m_b/4)*g # N, static force per magnet, eq. (3): 7787.18 N
  # --- control and observer gains (not in seed 000; chosen by the linear
  # analysis of this car, `maglev linear models/cme/car.yaml --sort damping`;
  # docs/assumptions.md "CME car (seed 000)"). The 1-DOF proposal (ka = 240,
  # kv = 1.02e4, kd = 1.98e5: each magnet carrying G0/g = 794 kg rigidly) is
  # stable on the full car, but its least-damped controlled modes are the
  # bogie-module pitch modes at 2.9 Hz, zeta = 0.46: a module pitches on its
  # front and rear unit (lever 0.65 m) against J_by = 1800 kg m^2, i.e.
  # ~2100 kg per unit, while the bogie bounce sees only ~420 kg per unit
  # (the cabin is decoupled above the air-spring frequency). More rate gain
  # and less gap gain: kv 1.02e4 -> 1.3e4, kd 1.98e5 -> 1.6e5 gives every
  # vertical/controller mode zeta >= 0.70 (module pitch 2.14-2.17 Hz, zeta
  # 0.70-0.71; observer error pairs 22.7 Hz, zeta = L1/(2 sqrt(L2)) = 0.70).
  # The lateral modes do not depend on these gains (no lateral control):
  # least damped 1.98 Hz, zeta = 0.031 (bogies of modules 2 and 4 without
  # a fixed table). Bound for all 210 eigenvalues: zeta >= 0.03, Re < -0.2.
  ka: 240                # V s^2/m, acceleration gain
  kv: 1.3e4              # V s/m, gap-rate gain (1-DOF proposal: 1.02e4)
  kd: 1.6e5              # V/m, gap gain (1-DOF proposal: 1.98e5)
  L1: 280                # 1/s, observer gain (gap)
  L2: 4.0e4              # 1/s^2, observer gain (gap rate)
  guide: 1               # 1: lateral guide force -ke*dy at every magnet
  # --- geometry (assumptions, CME / Chinese medium-low-speed maglev)
  L_car: 16              # m, cabin length (Table 1; informational)
  # p_mod: outer magnets at +-(2 p_mod + x_mag2) = +-41/6 m = +-6.833 m, a
  # magnet span of 13.667 m per car as seed 000's timings imply (sec. 5.1:
  # 27.778 m/s x 5.286 s = 140 + 6.833 m); was 2.8 m (span 13.15 m).
  p_mod: (41/6 - x_mag2)/2  # m, pitch of the 5 bogie modules: 2.9292 m
  b_rail: 1.0            # m, half the F-rail gauge (2.0 m): bogie and magnet y
  l_mag: 2.6             # m, magnet module length per bogie (4 magnets of l_mag/4)
  x_mag1: l_mag/8        # m, inner magnets at +-0.325 m from the bogie centre
  x_mag2: 3*l_mag/8      # m, outer magnets at +-0.975 m
  z_b: -0.10             # m, bogie CG below the pole-face level
  z_c: 1.30              # m, cabin CG above the pole-face level
  a_as: 1.1              # m, air springs at +-a_as from the module centre
  z_as: 0.35             # m, height of the air springs / sliding tables
  a_arb: 0.65            # m, anti-roll beams at +-a_arb from the module centre
  c_arb: 0.5             # m, the two links of each beam at y = +-c_arb
  z_arb: -0.15           # m, height of the anti-roll beam links
  z_floor: 0.9           # m, cabin floor above the pole-face level (comfort points)
  # --- initial state and scenario
  z0_c: 0                # m, initial vertical offset of the cabin (test: 0.001)
  v: 27.78               # m/s, speed (100 km/h)
  t_end: 2               # s

bodies:
  - name: cabin
    mass: m_c
    inertia: [J_cx, J_cy, J_cz]
    position: [0, 0, z_c]
    dof: [y, z, roll, pitch, yaw]
    initial: {z: z0_c}
  # bogie{j}_{s}: module j (1 front .. 5 rear), side s (1 left, 2 right)
  - name: "bogie{j}_{s}"
    repeat: [{count: 5, index: j}, {count: 2, index: s}]
    mass: m_b
    inertia: [J_bx, J_by, J_bz]
    position: [(3 - j)*p_mod, (3 - 2*s)*b_rail, z_b]
    dof: [y, z, roll, pitch, yaw]

# Ride comfort (docs/comfort.md, "Comfort points"): the cabin floor above
# the front and rear bogie modules (where EN 12299 places the floor
# accelerometers, over the running gear at the car ends) and at mid-car.
comfort_points:
  - {name: floor_front, body: cabin, point: [2*p_mod, 0, z_floor - z_c]}
  - {name: floor_mid, body: cabin, point: [0, 0, z_floor - z_c]}
  - {name: floor_rear, body: cabin, point: [-2*p_mod, 0, z_floor - z_c]}

connections:
  # Secondary suspension: one air spring at each end n (1 front, 2 rear) of
  # each bogie (20), each under a sliding table; table{j}_{s}_{n} at
  # x = (3 - j) p_mod + (3 - 2n) a_as. Fixed sliding tables (x, y, z: the 8
  # longitudinal, 8 lateral and 8 of the 20 vertical spring-dampers):
  # diagonal pairs (left front, right rear) on modules 1, 3, 5, and one table
  # on modules 2 (left rear) and 4 (right front). The layout is symmetric
  # under a half turn about the vertical axis (a bidirectional car), and
  # every module has a lateral damper to the cabin at two different points
  # or on one bogie only, so that no bogie lateral/yaw mode has a node at
  # its lateral support (see docs/assumptions.md; a same-end layout leaves
  # undamped "pivot" modes, and 8 tables cannot serve all 10 bogies).
  - name: "fixed{2*o - 1}_{s}_{s}"
    repeat: [{count: 3, index: o}, {count: 2, index: s}]
    body1: "bogie{2*o - 1}_{s}"
    body2: cabin
    point: [(4 - 2*o)*p_mod + (3 - 2*s)*a_as, (3 - 2*s)*b_rail, z_as]
    stiffness: [k_cx, k_cz, k_cy]
    damping: [c_cx, c_cz, c_cy]
    preload: [0, 0, m_c*g/20]
  - name: "fixed{2*t}_{t}_{3 - t}"
    repeat: {count: 2, index: t}
    body1: "bogie{2*t}_{t}"
    body2: cabin
    point: [(3 - 2*t)*p_mod + (2*t - 3)*a_as, (3 - 2*t)*b_rail, z_as]
    stiffness: [k_cx, k_cz, k_cy]
    damping: [c_cx, c_cz, c_cy]
    preload: [0, 0, m_c*g/20]
  # Lateral sliding tables (z only: the other 12 vertical spring-dampers):
  # the other diagonal of modules 1, 3, 5 ...
  - name: "slide{2*o - 1}_{s}_{3 - s}"
    repeat: [{count: 3, index: o}, {count: 2, index: s}]
    body1: "bogie{2*o - 1}_{s}"
    body2: cabin
    point: [(4 - 2*o)*p_mod - (3 - 2*s)*a_as, (3 - 2*s)*b_rail, z_as]
    stiffness: [0, 0, k_cy]
    damping: [0, 0, c_cy]
    preload: [0, 0, m_c*g/20]
  # ... the other end of the bogie with the fixed table on modules 2 and 4 ...
  - name: "slide{2*t}_{t}_{t}"
    repeat: {count: 2, index: t}
    body1: "bogie{2*t}_{t}"
    body2: cabin
    point: [(3 - 2*t)*p_mod + (3 - 2*t)*a_as, (3 - 2*t)*b_rail, z_as]
    stiffness: [0, 0, k_cy]
    damping: [0, 0, c_cy]
    preload: [0, 0, m_c*g/20]
  # ... and both ends of the other bogie of modules 2 and 4.
  - name: "slide{2*t}_{3 - t}_{n}"
    repeat: [{count: 2, index: t}, {count: 2, index: n}]
    body1: "bogie{2*t}_{3 - t}"
    body2: cabin
    point: [(3 - 2*t)*p_mod + (3 - 2*n)*a_as, (2*t - 3)*b_rail, z_as]
    stiffness: [0, 0, k_cy]
    damping: [0, 0, c_cy]
    preload: [0, 0, m_c*g/20]
  # Anti-roll beams between the left and right bogie of each module: two
  # beams (k = 1 front, 2 rear) with two links each (c = 1 left, 2 right of
  # the centreline): 20 vertical + 20 lateral spring-dampers. The two links
  # at different y make the left and right bogie roll together.
  - name: "arb{j}_{k}_{c}"
    repeat: [{count: 5, index: j}, {count: 2, index: k}, {count: 2, index: c}]
    body1: "bogie{j}_1"
    body2: "bogie{j}_2"
    point: [(3 - j)*p_mod + (3 - 2*k)*a_arb, (3 - 2*c)*c_arb, z_arb]
    stiffness: [0, k_bz, k_by]
    damping: [0, c_bz, c_by]

magnets:
  # ems{j}_{s}_{u}: unit u (1 front, 2 rear) of bogie{j}_{s}: the two
  # adjacent magnets (outer, inner) sharing one current and controller;
  # points in the bogie frame from its CG, at the pole-face level.
  - name: "ems{j}_{s}_{u}"
    repeat: [{count: 5, index: j}, {count: 2, index: s}, {count: 2, index: u}]
    model: linear_ems
    body: "bogie{j}_{s}"
    points: [[(3 - 2*u)*x_mag2, 0, -z_b], [(3 - 2*u)*x_mag1, 0, -z_b]]
    axis: z
    S0: h0
    F0: G0
    mu0: mu0
    A0: A0
    N0: N0
    R0: R0
    ka: ka
    kv: kv
    kd: kd
    L1: L1
    L2: L2
    d0: d0
    guide: guide

scenario:
  duration: t_end
  rate: 200
  speed: {mode: constant, v: v}
  output: ["cabin.*", "bogie*.z", "bogie*.y", "ems*.1.gap", "ems*.current", "energy.*"]

solver:
  method: bdf
  rtol: 1e-7
  atol: 1e-9               # 1e-10 lets round-off noise at the exact equilibrium stall the Newton iteration (50x slower)
