# a part that can run on its own: its track (structure, irregularities),
# scenario and solver are ignored when it is included
parameters: {k_part: 2.5e5}
track:
  structure: {type: modal_spans, name: own_span, spans: [10], EI: 1e9, mass: 500}
  irregularities: {vertical: {model: fryba_vertical}}
scenario: {duration: 1}
solver: {coupling: partitioned, omega: 0.5}
bodies:
  - {name: probe, mass: 12.5, dof: [z]}
connections:
  - {name: probe_spring, body1: track, body2: probe, stiffness: [0, 0, k_part]}
