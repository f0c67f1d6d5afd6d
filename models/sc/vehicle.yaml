# Seed 001 (Grumman superconducting EMS concept, Part I): the five-DOF carbody
# (lateral, vertical, roll, pitch, yaw) with exact rotations (eqs 1-19) at
# constant speed on N_m canted SC hybrid magnet modules per side (Fig. 2): each
# module at r_a = [l_m((N_m+1)/2 - j), -/+ w_c, -h_c] (eq. 3), inclined at
# beta = atan(w_c/h_c) from vertical so that the forces pass through the
# vehicle's longitudinal axis, the gap vector of eq. (7), the SC force of
# eq. (23) with a constant SC current and the trim-current voltage equation
# (24); nominal gap 40 mm (Grumman). Each module has its own trim-voltage
# controller: the PD + acceleration baseline (pd_ia), poles placed for the
# module's share of the mass (docs/sc-validation.md). The carbody and module
# data: carbody.yaml.
extends: carbody.yaml
magnets:
  # mod{j}_{s}: module j (1 front .. Nm rear) on side s (1: right, y = -w_c,
  # j of eq. 3; 2: left, y = +w_c, N_m + j)
  - name: "mod{j}_{s}"
    repeat: [{count: Nm, index: j}, {count: 2, index: s}]
    model: sc_hybrid
    gap: vector
    body: car
    point: [l_m*((Nm + 1)/2 - j), (2*s - 3)*w_c, -h_c]
    axis: z
    cant: (2*s - 3)*beta*180/pi
    length: l_m
    S0: h0
    F0: f0
    mu0: mu0
    Am: Am
    nm: nm
    Nsc: Nsc
    Nn: Nn
    Isc: Isc
    Rc: Rc
    Us: Us
    Uv: Uv
    Ua: Ua
scenario:
  output: ["car.*", "mod1_1.*", "mod12_2.*"]
