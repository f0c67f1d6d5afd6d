# Cross level (super-elevation angle, rad), seed 000 eq. (49):
#   S2(W) = C1 b_h^-2 W1^2 W^2 / ((W^2 + W1^2)(W^2 + W2^2)(W^2 + W3^2))
model: fryba_crosslevel
parameters:
  C1: 1.5e-7
  Omega1: 0.8246
  Omega2: 0.0206
  Omega3: 0.438
  b_h: 1.1          # m, half distance of the two rails
lambda_min: 1
lambda_max: 100
harmonics: 3000
dx: 0.1
