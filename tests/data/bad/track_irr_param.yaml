parameters: {len: 500}
track:
  lines: [{name: up}, {name: down}]
  irregularities:
    length: 2*lenght
    vertical: {model: fryba_vertical}
scenario: {duration: 1}
