# reliability trial (../../../shared/reports/reliability-trial.md) case modes_ovf3: 3 spans x modes 1e9 (int sum overflow)
track:
  structure:
    type: modal_spans
    spans: [{length: 1, modes: 1e9}, {length: 1, modes: 1e9}, {length: 1, modes: 1e9}]
    EI: 1
    mass: 1
bodies: [{name: b, mass: 1, dof: none}]
scenario: {duration: 1}
