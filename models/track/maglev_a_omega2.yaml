# Maglev roughness spectrum of seed 004 sect. 29.5.2: S(W) = A / W^m, W = 2 pi / lambda,
# A = 1.5e-7 m for a very smooth guideway, m = 2; UM's defaults Lmin 1 m, Lmax 100 m,
# 3000 harmonics (Fig. 29.29).
model: maglev_a_omega2
parameters:
  A: 1.5e-7         # m
  m: 2
lambda_min: 1
lambda_max: 100
harmonics: 3000
dx: 0.1
