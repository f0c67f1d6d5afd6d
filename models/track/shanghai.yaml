# Shanghai rational spectrum of seed 004 sect. 29.5.2 (fitted to measurements in its paper [4]):
#   S(W) = A (W^2 + B W^3 + C) / (W^4 + D W^3 + E W^2 + F W + G)
# The seed does not print the fitted coefficients; the values below are ILLUSTRATIVE
# placeholders (see docs/assumptions.md) -- replace them by the published ones.
model: shanghai
parameters: {A: 2.0e-7, B: 0.0, C: 0.01, D: 0.5, E: 0.3, F: 0.02, G: 5.0e-4}
lambda_min: 1
lambda_max: 100
harmonics: 3000
dx: 0.1
