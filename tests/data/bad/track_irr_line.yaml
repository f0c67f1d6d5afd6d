track:
  lines: [{name: up}, {name: down}]
  irregularities:
    line: 1
    vertical: {model: fryba_vertical}
scenario: {duration: 1}
