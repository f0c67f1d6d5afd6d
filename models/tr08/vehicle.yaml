# Transrapid TR08 heave-pitch vehicle of seed 003 (Schneider et al., ENOC
# 2022, Fig. 2): three sections (rear, mid, front), each a car body on four
# levitation chassis; 23 levitation magnets (21 standard, 2 bow), each
# bridging chassis as in docs/tr08-parameters.md §2; every body z + pitch:
# 3 + 12 + 23 = 38 bodies, 76 DOF. Left and right are summed (masses of both
# sides). Secondary air springs (2 per chassis), primary elastomers (2 per
# magnet, at its half-magnet centres, each to the chassis under that half),
# stiff elastomer couplers between the car bodies: linear spring-dampers.
# The magnets themselves are in magnets_coarse.yaml / magnets_fine.yaml.
#
# Vehicle frame: x from the rear end of the rear section's magnet grid,
# z up; magnets at the pole-face level z = 0. Every value: docs/tr08-parameters.md
# (§2 layout, §3 masses, §3a static balance, §4 suspension); status F/D/A there.
parameters:
  m_unit: 3.096          # m, standard magnet length (12 poles x 0.258 m), D
  tau: m_unit/12         # m, pole pitch
  L_sec: 8*m_unit        # m, section length = girder span 24.768 m
  L_ch: 2*m_unit         # m, chassis length
  m_mag: 1500            # kg, standard magnet (both sides), A
  J_mag: m_mag*m_unit^2/12
  m_bow: 1750            # kg, bow magnet, A
  J_bow: m_bow*(14*tau)^2/12
  d_bow: tau             # m, bow magnet centre (= CG) outboard of the standard position, D
  a_bow: 3.5*tau         # m, bow primary points from its centre: its 7-pole half centres, A
  m_ch: 3000             # kg, levitation chassis, A
  J_ch: m_ch*L_ch^2/12
  m_cbm: 32870           # kg, car body of the mid section, A (section masses by length)
  z_ch: 0.40             # m, chassis CG above the pole faces, A
  z_cb: 1.80             # m, car-body CG, A
  z_floor: 1.20          # m, passenger floor above the pole faces (comfort points), A
  z_as: 0.60             # m, air-spring level, A
  z_pr: 0.15             # m, primary elastomer level, A
  k_as: 1.7e5            # N/m, air spring (both sides), A
  c_as: 1.1e4            # N s/m
  k_pr: 1.85e7           # N/m, primary elastomer per point, A
  c_pr: 2.4e4            # N s/m
  k_cp: 1.0e7            # N/m, car-body coupler, A
  c_cp: 1.0e5            # N s/m
  kr_cp: 2.0e7           # N m/rad, coupler bending, A
  cr_cp: 1.0e5           # N m s/rad
  F_pole: 6658           # N, nominal force per equivalent full pole (both sides)
  # Static balance at the nominal state (all gaps S0, every coil group
  # carrying F_pole per equivalent full pole: 11 per standard magnet, 13 per
  # bow magnet, end half-poles counted 1/2; docs/tr08-parameters.md §3a):
  # each preload is the force in its element there, so that every body is in
  # equilibrium at zero deflection.
  # primary point: the magnet's force less its weight, shared by its two
  # points (both magnet kinds symmetric about their CG and force centre)
  P_std: (11*F_pole - m_mag*g)/2
  P_bow: (13*F_pole - m_bow*g)/2
  # air springs of an inner chassis: its 4 primary points are symmetric
  # (+-0.774, +-2.322 m), so each spring carries half the net load
  A_int: (4*P_std - m_ch*g)/2
  # end chassis (C0; C11 mirrored): the bow points at -d_bow -+ a_bow and the
  # neighbour magnet's half at +3/4 m_unit from the chassis centre, springs
  # at -+L_ch/4: force and moment balance give the outboard and inboard spring
  A_sum: 2*P_bow + P_std - m_ch*g
  A_dif: (3*m_unit/4*P_std - 2*d_bow*P_bow)/(L_ch/4)
  A_out: (A_sum - A_dif)/2
  A_in: (A_sum + A_dif)/2
  # the mid car body's 8 springs carry more than its weight: the couplers
  # pass the rest to the end car bodies (force on each end body, up)
  Q_cp: (8*A_int - m_cbm*g)/2
  # end car body: mass and CG x from its springs and the coupler (D)
  m_cbe: (A_sum + 6*A_int + Q_cp)/g
  x_cbe: (A_out*L_ch/4 + A_in*3*L_ch/4 + 15*A_int*L_ch + Q_cp*L_sec)/(m_cbe*g)
  J_cbe: m_cbe*26.616^2/12
  J_cbm: m_cbm*L_sec^2/12

bodies:
  - name: "cb{s}"        # car bodies: 0 rear, 1 mid, 2 front (end bodies: CG at x_cbe, mirrored)
    repeat: {count: 3, index: s, from: 0}
    mass: m_cbe + (1 - abs(s - 1))*(m_cbm - m_cbe)
    inertia: [J_cbe + (1 - abs(s - 1))*(J_cbm - J_cbe), J_cbe + (1 - abs(s - 1))*(J_cbm - J_cbe),
              J_cbe + (1 - abs(s - 1))*(J_cbm - J_cbe)]
    position: [abs(s - 1)*(x_cbe + s/2*(3*L_sec - 2*x_cbe)) + (1 - abs(s - 1))*1.5*L_sec, 0, z_cb]
    dof: [z, pitch]
  - name: "ch{j}"        # levitation chassis 0..11, four per section
    repeat: {count: 12, index: j, from: 0}
    mass: m_ch
    inertia: [J_ch, J_ch, J_ch]
    position: [(j + 0.5)*L_ch, 0, z_ch]
    dof: [z, pitch]
  - name: "mg{k}"        # standard magnets 1..21, centred on the chassis grid and its joints
    repeat: {count: 21, index: k, from: 1}
    mass: m_mag
    inertia: [J_mag, J_mag, J_mag]
    position: [(k + 1)*m_unit, 0, 0]
    dof: [z, pitch]
  - name: "mg{22*b}"     # bow magnets 0 (rear) and 22 (front), one pole pitch outboard
    repeat: {count: 2, index: b, from: 0}
    mass: m_bow
    inertia: [J_bow, J_bow, J_bow]
    position: [(1 + 22*b)*m_unit + (2*b - 1)*d_bow, 0, 0]
    dof: [z, pitch]

connections:
  # secondary: two air springs per chassis at its quarter points, to its
  # section's car body; an end chassis' outboard spring (j = 0: a = 0;
  # j = 11: a = 1) carries A_out, its inboard one A_in, all others A_int
  - name: "as{j}_{a}"
    repeat: [{count: 12, index: j, from: 0}, {count: 2, index: a, from: 0}]
    body1: "ch{j}"
    body2: "cb{floor(j/4)}"
    point: [(j + 0.25 + 0.5*a)*L_ch, 0, z_as]
    stiffness: [0, 0, k_as]
    damping: [0, 0, c_as]
    preload: [0, 0, A_int + (step(-j)*(1 - a) + step(j - 11)*a)*(A_out - A_int)
                          + (step(-j)*a + step(j - 11)*(1 - a))*(A_in - A_int)]
  # primary: two points per standard magnet k at its half-magnet centres
  # (k + 1) m_unit -+ 3 tau = -+ 0.774 m, each on the chassis under it
  - name: "pr{k}_{h}"
    repeat: [{count: 21, index: k, from: 1}, {count: 2, index: h, from: 0}]
    body1: "ch{floor(((k + 1)*m_unit + (h - 0.5)*m_unit/2)/L_ch)}"
    body2: "mg{k}"
    point: [(k + 1)*m_unit + (h - 0.5)*m_unit/2, 0, z_pr]
    stiffness: [0, 0, k_pr]
    damping: [0, 0, c_pr]
    preload: [0, 0, -P_std]
  # bow magnets 0 and 22 (b = 0, 1): two points at -+a_bow from the magnet
  # centre (1 + 22 b) m_unit -+ d_bow, both on the end chassis
  - name: "pr{22*b}_{h}"
    repeat: [{count: 2, index: b, from: 0}, {count: 2, index: h, from: 0}]
    body1: "ch{11*b}"
    body2: "mg{22*b}"
    point: [(1 + 22*b)*m_unit + (2*b - 1)*d_bow + (2*h - 1)*a_bow, 0, z_pr]
    stiffness: [0, 0, k_pr]
    damping: [0, 0, c_pr]
    preload: [0, 0, -P_bow]
  # couplers between neighbouring car bodies at the section joints; the
  # preload (on body2) is down on the mid body (s = 1), up on the front one
  - name: "cp{s}"
    repeat: {count: 2, index: s, from: 1}
    body1: "cb{s - 1}"
    body2: "cb{s}"
    point: [s*L_sec, 0, z_cb]
    stiffness: [0, 0, k_cp]
    damping: [0, 0, c_cp]
    preload: [0, 0, (2*s - 3)*Q_cp]
    rot_stiffness: [0, kr_cp, 0]
    rot_damping: [0, cr_cp, 0]

# Ride comfort (docs/comfort.md, "Comfort points"): the floor of every
# section at its centre and above its rear and front chassis pair (the ends
# over the running gear, EN 12299's floor positions).
comfort_points:
  - name: "cb{s}_floor"
    repeat: {count: 3, index: s, from: 0}
    body: "cb{s}"
    point: [0, 0, z_floor - z_cb]
  - name: "cb{s}_floor_end{k}"
    repeat: [{count: 3, index: s, from: 0}, {count: 2, index: k, from: 0}]
    body: "cb{s}"
    point: [(k - 0.5)*(L_sec - L_ch), 0, z_floor - z_cb]

# on its own (maglev check / run of this part): the mechanics without magnets,
# i.e. in free fall; ignored when included
scenario:
  duration: 0.2
  rate: 100
