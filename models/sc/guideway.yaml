# Seed 001 §2.3: the SC vehicle (vehicle.yaml) over simply supported
# Bernoulli-Euler spans (eq. 25) of n_s sine modes each (eqs 33-36), every
# module's force distributed uniformly over its length l_m (eqs 26-32) and the
# deflection it sees averaged over that length (eq. 38), the vertical load
# f_j cos(beta) (the vertical part of the gap-vector force). The vehicle
# (L_v = 30 m) is shorter than a span (L_s = 36 m, the seed's case); with
# --set L_s=24 it spans up to three spans (the general case). Span data are
# assumptions (docs/sc-validation.md): f1 = 5 Hz, 5 t/m.
extends: vehicle.yaml
parameters:
  L_s: 36                # m, span length
  nspan: 6
  gamma_s: 5000          # kg/m, span mass per length
  f1_s: 5.0              # Hz, first bending frequency
  EI_s: gamma_s*(2*L_s^2*f1_s/pi)^2   # N m^2, from f1 = (pi/(2 L^2)) sqrt(EI/gamma)
  zeta_s: 0.02
  n_s: 5                 # modes per span
  x_start: -(Nm*l_m/2 + 6)   # m, front module 6 m before the first span
track:
  structure:
    type: modal_spans
    name: gw
    spans: [L_s, L_s, L_s, L_s, L_s, L_s]
    EI: EI_s
    mass: gamma_s
    zeta: zeta_s
    modes: n_s
    outputs: [{name: mid2, s: 1.5*L_s}]
scenario:
  duration: (nspan*L_s - x_start + 6)/v
  rate: 1000
  x0: x_start
  output: ["car.*", "mod1_1.*", "mod12_2.*", "gw.*"]
solver:
  coupling: monolithic
  rtol: 1e-7
  atol: 1e-10
