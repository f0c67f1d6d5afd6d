# reliability trial (../../../shared/reports/reliability-trial.md) case geom_devzero: track geometry from /dev/zero (endless file)
bodies: [{name: b, mass: 1, dof: none}]
track:
  geometry: {file: /dev/zero}
scenario: {duration: 1, speed: {v: 10}}
