# reliability trial (../../../shared/reports/reliability-trial.md) case irr_discrete_tiny: discrete pillar span 1e-300
bodies: [{name: b, mass: 1, dof: none}]
track:
  irregularities: {combine: levels, seed: 1, dx: 0.1, length: 100, discrete: {span: 1e-300, pillar_sigma: 0.5e-3, stator_length: 1.032, stator_tolerance: 0.2e-3}}
scenario: {duration: 1, speed: {v: 10}}
