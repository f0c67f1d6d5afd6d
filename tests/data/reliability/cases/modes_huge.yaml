# reliability trial (../../../shared/reports/reliability-trial.md) case modes_huge: modes 1e9 on one span (memory bomb)
track:
  structure:
    type: modal_spans
    spans: [{length: 25, modes: 1e9}]
    EI: 8e9
    mass: 2303
bodies: [{name: b, mass: 1, dof: none}]
scenario: {duration: 1}
