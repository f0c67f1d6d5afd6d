# The preview-controlled variant of irregular_gust.yaml (the same guideway and
# gust; the two files differ only in the line `extends:`).
# Seed 001 §2.4: the SC vehicle (vehicle_lqr.yaml, rigid guideway) at 134 m/s over
# lateral and vertical guideway irregularities (eqs 40-41: Fryba's vertical
# and alignment spectra on both rails, seed 000 eqs 48-56) under a 1 - cosine
# cross-wind gust F_w, M_w (eqs 12, 16). The gust data are assumptions
# (docs/sc-validation.md): a 20 m/s gust on the 30 m x 3.5 m side,
# 0.5 rho v^2 A c_y with c_y = 1, its centre of pressure 3 m ahead of the CG.
extends: vehicle_lqr.yaml
parameters:
  rho_air: 1.225         # kg/m^3
  v_gust: 20             # m/s, cross-wind gust speed
  c_y: 1.0               # side-force coefficient
  Fw: 0.5*rho_air*v_gust^2*L_v*H_v*c_y   # N
  e_w: 3.0               # m, centre of pressure ahead of the CG
  Mw: Fw*e_w             # N m
  t_gust: 0.5            # s, start of the gust
  T_gust: 1.0            # s, gust length
  irr_factor: 1          # scales the irregularities (0: smooth)
  irr_seed: 2385
track:
  irregularities:
    seed: irr_seed
    length: 700
    dx: 0.1
    half_gauge: w_c
    factor: 1/irr_factor
    vertical: {model: fryba_vertical}
    alignment: {model: fryba_alignment}
disturbances:
  - {name: gust, body: car, shape: cosine, t0: t_gust, T: T_gust, force: [0, Fw, 0],
     moment: [0, 0, Mw]}
scenario:
  duration: 3.0
  rate: 1000
  x0: 50
  output: ["car.*", "mod*.gap", "mod*.force", "mod1_1.*"]
