track:
  type: rigid
  structure: {type: modal_spans, spans: [25], EI: 8.3e9, mass: 2303}
scenario: {duration: 1}
