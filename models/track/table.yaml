# A user-tabulated PSD: two columns Omega [rad/m], S [m^2/(rad/m)] (one-sided in Omega),
# interpolated linearly in log-log coordinates; the band must lie inside the table.
model: table
parameters:
  file: table_psd.csv   # relative to this file
lambda_min: 1
lambda_max: 100
harmonics: 3000
dx: 0.1
