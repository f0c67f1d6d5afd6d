# Lateral alignment, seed 000 eq. (50): S3(W) = C2 W1^2 / ((W^2 + W2^2)(W^2 + W1^2))
model: fryba_alignment
parameters:
  C2: 0.6e-7
  Omega1: 0.8246
  Omega2: 0.0206
lambda_min: 1
lambda_max: 100
harmonics: 3000
dx: 0.1
