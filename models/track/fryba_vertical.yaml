# Vertical profile irregularity, seed 000 eq. (48) (Fryba 1996):
#   S1(W) = C1 W1^2 / ((W^2 + W2^2)(W^2 + W1^2)),  one-sided in W [rad/m]
# synthesized by harmonic superposition, seed 000 eq. (52).
# maglev irregularity models/track/fryba_vertical.yaml --length 20000 --seed 7 --out f.csv
model: fryba_vertical
parameters:
  C1: 1.5e-7        # m^2/(rad/m)
  Omega1: 0.8246    # rad/m
  Omega2: 0.0206    # rad/m
lambda_min: 1       # m
lambda_max: 100     # m
harmonics: 3000
method: harmonic
dx: 0.1             # m, output and table spacing
length: 1000        # m (the CLI's --length overrides)
