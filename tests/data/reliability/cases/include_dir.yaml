# reliability trial (../../../shared/reports/reliability-trial.md) case include_dir: include of a directory
include: [inc]  # a directory
bodies: [{name: b, mass: 1, dof: none}]
scenario: {duration: 1}
