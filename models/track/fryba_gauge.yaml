# Gauge, seed 000 eq. (51): S4(W) = C3 W1^2 W^2 / ((W^2 + W1^2)(W^2 + W2^2)(W^2 + W3^2))
model: fryba_gauge
parameters:
  C3: 14e-8
  Omega1: 0.8246
  Omega2: 0.0206
  Omega3: 0.438
lambda_min: 1
lambda_max: 100
harmonics: 3000
dx: 0.1
