# the first line's rail set (with a table PSD) is freed when the second fails
track:
  lines:
    - name: up
      irregularities:
        vertical: {model: table, parameters: {points: [[0.01, 1e-4], [10, 1e-9]]}}
    - name: down
      irregularities:
        dx: 0.75
        vertical: {model: fryba_vertical}
scenario: {duration: 1}
