# a tabulated PSD with a negative value
model: table
parameters:
  points:
    - [0.05, 1.0e-5]
    - [0.5, -2.0e-7]
    - [7.0, 1.0e-10]
lambda_min: 1
lambda_max: 100
