# The UM Bogie_6DOF (models/um/bogie_6dof.yaml, seed 004 §29.4.1, §29.10)
# running at 100 m/s through the designed alignment of
# models/track/curved_track.yaml: straight, clothoid with a superelevation
# ramp 0 -> 0.12 rad, left curve R = 4000 m, clothoid back, with a sag and a
# crest in the vertical profile (docs/track-format.md, "Track frame in the
# dynamics"). In the curve the uncompensated lateral acceleration is
# v^2/R cos(phi) - g sin(phi) = 1.308 m/s^2 (frame.ay_uncomp): the guidance
# magnets carry m * 1.308 N; frame.ay_comp is the acceleration relative to the
# track frame (TSC, seed 004 §29.8.7). The guidance accelerometers are
# uncompensated (seed 004 Fig. 29.45 options off): their steady offset
# v^2/R cos(phi) - g sin(phi) shifts the guidance gaps. Parameters, bodies,
# magnets and contacts as in bogie_6dof.yaml (copied; see its comments).
description: >
  UM Bogie_6DOF at 100 m/s through a superelevated R = 4000 m left curve
  with clothoid transitions (models/track/curved_track.yaml).

parameters:
  # --- levitation magnet control (identifiers Ul_*, manual Fig. 29.27/29.72)
  s0_l: 0.010            # m, nominal levitation gap
  Fz0: 9319.5            # N, nominal levitation force (950 kg * 9.81)
  kappa_l: 0.01          # N m^2/A^2
  R_l: 1.0               # Ohm
  Ul_0: R_l*s0_l*sqrt(Fz0/kappa_l)   # V, nominal stationary voltage (9.65376 V)
  Ul_s: 2000             # V/m
  Ul_v: 235              # V s/m (stability bound Uv* = 226.656 for Ua = 4)
  Ul_is: 0               # V/(m s)
  Ul_a: 4                # V s^2/m
  # --- guidance magnets (assumption: Fy0 = 5 kN as in manual Fig. 29.47;
  # kappa_g = 0.0025 reproduces the nominal current 14.142 A of Fig. 29.50)
  s0_g: 0.010
  Fy0: 5000
  kappa_g: 0.0025
  R_g: 1.0
  Ug_0: R_g*s0_g*sqrt(Fy0/kappa_g)
  Ug_s: 4000
  Ug_v: 1000
  Ug_is: 0
  Ug_a: 2
  magnets_on: 1          # 0: all magnets disabled (equilibrium on the skids)
  contacts_on: 1         # 0: skids disabled (free levitation tests)
  # --- geometry (assumptions): magnets at x = +-a_x; levitation magnets at
  # y = +-b_l, guidance magnets at y = +-b_g, all at the height of the CG
  a_x: 1.25
  b_l: 1.0
  b_g: 1.2
  m_frame: 3600          # kg; frame + holders = 3800 kg = 4 x 950 kg
  m_holder: 50           # kg per magnet holder (4 holders)
  i_h: 0.01              # kg m^2, holders' own (negligible) inertia
  m_total: m_frame + 4*m_holder
  # Remark 1 of manual §29.10.3: roll and pitch inertias such that the roll
  # and pitch modes have the eigenvalues of the vertical mode:
  # I_x = m b_l^2, I_y = m a_x^2 (each magnet carries m/4 at its point);
  # yaw likewise from the guidance magnets at x = +-a_x: I_z = m a_x^2.
  # The holders' own inertia about their CGs is negligible, so the frame
  # carries the remainder (the holders' offsets add m_holder r^2 each).
  i_x: m_total*b_l^2 - 2*m_holder*(b_l^2) - 2*m_holder*(b_g^2)
  i_y: m_total*a_x^2
  i_z: m_total*a_x^2 - 2*m_holder*(b_l^2) - 2*m_holder*(b_g^2)
  # --- skids (manual §29.4.1.7): clearance s0_contact to the track surface
  s0_contact: 0.004
  k_contact: 2e7
  c_contact: 2e5
  f_contact: 0.3
  z0: 0                  # m, initial vertical offset of the frame
  roll0: 0               # rad, initial roll of the frame
  pitch0: 0              # rad, initial pitch of the frame

bodies:
  - name: frame
    mass: m_frame
    inertia: [i_x - 4*i_h, i_y - 4*i_h, i_z - 4*i_h]
    dof: all
    initial: {z: z0, roll: roll0, pitch: pitch0}
  # magnet holders: separate rigid bodies merged with the frame (0-DOF joints)
  - {name: LMagnet_L, mass: m_holder, inertia: [i_h, i_h, i_h], position: [0, b_l, 0]}
  - {name: LMagnet_R, mass: m_holder, inertia: [i_h, i_h, i_h], position: [0, -b_l, 0]}
  - {name: GMagnet_L, mass: m_holder, inertia: [i_h, i_h, i_h], position: [0, b_g, 0]}
  - {name: GMagnet_R, mass: m_holder, inertia: [i_h, i_h, i_h], position: [0, -b_g, 0]}

connections:
  - {name: jLMagnet_L, type: rigid, body1: frame, body2: LMagnet_L}
  - {name: jLMagnet_R, type: rigid, body1: frame, body2: LMagnet_R}
  - {name: jGMagnet_L, type: rigid, body1: frame, body2: GMagnet_L}
  - {name: jGMagnet_R, type: rigid, body1: frame, body2: GMagnet_R}

magnets:
  # Levitation magnets (seed 004 §29.4.1.5), attracted up to the rail (axis +z):
  # LMagnet_L1/_L2 front/rear on the left holder, LMagnet_R1/_R2 on the right.
  - name: LMagnet_L{k}
    repeat: {count: 2, index: k}
    model: single_pole
    body: LMagnet_L
    point: [(3-2*k)*a_x, 0, 0]
    axis: z
    S0: s0_l
    F0: Fz0
    kappa: kappa_l
    R: R_l
    U0: Ul_0
    Us: Ul_s
    Uv: Ul_v
    Uis: Ul_is
    Ua: Ul_a
    enabled: magnets_on
  - name: LMagnet_R{k}
    repeat: {count: 2, index: k}
    model: single_pole
    body: LMagnet_R
    point: [(3-2*k)*a_x, 0, 0]
    axis: z
    S0: s0_l
    F0: Fz0
    kappa: kappa_l
    R: R_l
    U0: Ul_0
    Us: Ul_s
    Uv: Ul_v
    Uis: Ul_is
    Ua: Ul_a
    enabled: magnets_on
  # Guidance magnets: the left ones pull towards the left rail (+y), the right
  # ones towards the right rail (-y); preloaded against each other by Fy0.
  - name: GMagnet_L{k}
    repeat: {count: 2, index: k}
    model: single_pole
    body: GMagnet_L
    point: [(3-2*k)*a_x, 0, 0]
    axis: y
    S0: s0_g
    F0: Fy0
    kappa: kappa_g
    R: R_g
    U0: Ug_0
    Us: Ug_s
    Uv: Ug_v
    Uis: Ug_is
    Ua: Ug_a
    mass: m_total/4      # lateral mass per guidance magnet, for the estimates
    enabled: magnets_on
  - name: GMagnet_R{k}
    repeat: {count: 2, index: k}
    model: single_pole
    body: GMagnet_R
    point: [(3-2*k)*a_x, 0, 0]
    axis: -y
    S0: s0_g
    F0: Fy0
    kappa: kappa_g
    R: R_g
    U0: Ug_0
    Us: Ug_s
    Uv: Ug_v
    Uis: Ug_is
    Ua: Ug_a
    mass: m_total/4      # lateral mass per guidance magnet, for the estimates
    enabled: magnets_on

contacts:
  # "Upper contact" (seed 004 §29.4.1.7): four skid points that land on the
  # track surface when the frame drops by s0_contact
  - name: upper_contact
    body: frame
    points: [[a_x, b_l, 0], [a_x, -b_l, 0], [-a_x, b_l, 0], [-a_x, -b_l, 0]]
    normal: z
    gap: s0_contact
    stiffness: k_contact
    damping: c_contact
    friction: f_contact
    enabled: contacts_on

track:
  geometry: {file: curved_track.yaml}

scenario:
  duration: 16
  rate: 100
  speed: 100             # m/s
  x0: 350                # m: 1.5 s of straight before the transition
  output: ["vehicle.*", "frame.*", "GMagnet_*.gap", "LMagnet_*.gap", "GMagnet_*.force", "upper_contact.*"]

solver:
  method: bdf
  rtol: 1e-8
  atol: 1e-11
