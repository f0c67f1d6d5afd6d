track:
  lines: [{name: main}]
  structure_origin: 12.5
scenario: {duration: 1}
