track:
  structure:
    type: modal_spans
    spans: [25]
    EI: 8.3e9
    mass: 2303
    newmark: {gamma: 0.4, beta: 0.25}
scenario: {duration: 1}
