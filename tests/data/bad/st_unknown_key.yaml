parameters: {L: 25, EI: 8.3e9}
track:
  structure:
    type: modal_spans
    spans: [L]
    EI: EI
    mas: 2303
scenario: {duration: 1}
