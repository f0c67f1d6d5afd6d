track:
  type: flexible
  lines: [{name: main}]
scenario: {duration: 1}
