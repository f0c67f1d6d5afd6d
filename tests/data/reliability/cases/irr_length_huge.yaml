# reliability trial (../../../shared/reports/reliability-trial.md) case irr_length_huge: irregularity length 1e12 m (1e13 samples)
bodies: [{name: b, mass: 1, dof: none}]
track:
  irregularities: {seed: 1, dx: 0.1, length: 1e12, vertical: {model: fryba_vertical}}
scenario: {duration: 1, speed: {v: 10}}
