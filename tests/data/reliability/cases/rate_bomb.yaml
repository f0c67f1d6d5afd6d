# reliability trial (../../../shared/reports/reliability-trial.md) case rate_bomb: rate 1e9 for 1 s (1e9 rows)
bodies: [{name: b, mass: 1, dof: none}]
scenario: {duration: 1, rate: 1e9}
