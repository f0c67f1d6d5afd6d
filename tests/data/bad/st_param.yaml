parameters: {E: 2.87e9, I: 2.9}
track:
  structure: {type: modal_spans, spans: [25], EI: E*Iy, mass: 2303}
scenario: {duration: 1}
