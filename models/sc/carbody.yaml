# Seed 001 (Grumman superconducting EMS concept, Part I): the carbody and the
# module data shared by the controller variants vehicle.yaml (PD baseline) and
# vehicle_lqr.yaml (optimal preview control): the five-DOF carbody (lateral,
# vertical, roll, pitch, yaw) with exact rotations (eqs 1-19) at constant
# speed, N_m canted SC hybrid modules per side (Fig. 2). Parameters the seed
# does not give are assumptions listed in docs/sc-validation.md. On its own
# the carbody has no support: use vehicle.yaml or vehicle_lqr.yaml.
parameters:
  v: 134                 # m/s, Grumman's 300 mph design speed
  Nm: 12                 # modules per side (Grumman baseline, Proise et al. 1993)
  nm: 2                  # magnets per module (Grumman baseline)
  l_m: 2.4               # m, module length (assumption)
  w_c: 1.05              # m, module half-spacing from the CG (assumption)
  h_c: 1.15              # m, module depth below the CG (assumption)
  h0: 0.040              # m, nominal gap (Grumman)
  beta: atan(w_c/h_c)    # rad, forces through the vehicle axis (seed 001 §2.1)
  M_v: 36300             # kg, carbody (assumption, docs/sc-validation.md)
  L_v: Nm*l_m + 1.2      # m, vehicle length
  H_v: 3.5               # m
  W_v: 3.4               # m
  Ix: M_v*(W_v^2 + H_v^2)/12   # kg m^2, uniform box (assumption)
  Iy: M_v*(L_v^2 + H_v^2)/12
  Iz: M_v*(L_v^2 + W_v^2)/12
  f0: M_v*g/(2*Nm*cos(beta))   # N, module force carrying the weight
  # SC hybrid magnet (eqs 20-24), assumptions: B = 0.4 T at h0
  B0: 0.4                # T, nominal gap flux density
  mu0: 4*pi*1e-7
  Am: f0/nm*mu0/B0^2     # m^2, pole face area (eq. 20 for one magnet)
  Nsc: 250               # SC coil turns
  Nn: 100                # normal (trim) coil turns
  Rc: 0.5                # ohm, normal coil resistance of one magnet
  i_nom: 5               # A, nominal trim current (assumption: a small bias)
  Isc: (NI0 - Nn*i_nom)/Nsc  # A, constant SC current
  # baseline pd_ia gains: 1-DOF module of mass f0/g, closed-loop poles
  # -p_c and the pair (w_c0, zeta_c) (docs/magnets.md, sc_hybrid)
  p_c: 60                # 1/s
  w_c0: 40               # rad/s
  zeta_c: 0.7
  M1: f0/g               # kg
  NI0: 2*h0*sqrt(f0/(mu0*Am*nm))  # A-turns, nominal Nsc Isc
  Ls: mu0*Am*Nn^2/(2*h0)           # H
  ki: 2*f0*Nn/NI0                  # N/A
  kh: 2*f0/h0                      # N/m
  Ua: (M1*Ls*(p_c + 2*zeta_c*w_c0) - M1*Rc)/ki
  Uv: M1*Ls*(w_c0^2 + 2*zeta_c*w_c0*p_c)/ki
  Us: (M1*Ls*p_c*w_c0^2 + kh*Rc)/ki
bodies:
  - name: car
    mass: M_v
    inertia: [Ix, Iy, Iz]
    dof: [y, z, roll, pitch, yaw]
    rotations: exact
scenario:
  duration: 1.0
  rate: 500
  speed: {mode: constant, v: v}
solver:
  rtol: 1e-7
  atol: 1e-10
