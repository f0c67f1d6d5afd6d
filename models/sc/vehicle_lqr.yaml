# Seed 001 Part II: the SC vehicle of carbody.yaml with optimal preview control
# (controller preview_lqr, docs/controllers.md): per module a discrete-time
# LQR on the linearised module (trim current, gap, gap rate) with the guideway
# acceleration previewed t_prev ahead of the module in a shift register. The
# weights are assumptions (docs/sc-validation.md); --set t_prev=0 gives the
# plain LQR without preview.
extends: carbody.yaml
parameters:
  T_s: 1e-3              # s, sample period
  t_prev: 0.05           # s, preview time (0: plain LQR); length v t_prev = 6.7 m at 134 m/s
  q_gap: 1e6             # 1/m^2: 1 mm of gap deviation ...
  q_acc: 0.4             # s^4/m^2: ... weighs as 1.6 m/s^2 of module acceleration
  q_int: 0               # 1/(m s)^2: no integral state
  r_volt: 1e-3           # 1/V^2: ... and as 32 V of trim voltage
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
    controller:
      type: preview_lqr
      period: T_s
      preview: t_prev
      q_gap: q_gap
      q_acc: q_acc
      q_int: q_int
      r_volt: r_volt
scenario:
  output: ["car.*", "mod1_1.*", "mod12_2.*"]
