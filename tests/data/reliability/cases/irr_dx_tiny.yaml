# reliability trial (../../../shared/reports/reliability-trial.md) case irr_dx_tiny: irregularity dx 1e-9 over 100 m
bodies: [{name: b, mass: 1, dof: none}]
track:
  irregularities: {seed: 1, dx: 1e-9, length: 100, vertical: {model: fryba_vertical}}
scenario: {duration: 1, speed: {v: 10}}
