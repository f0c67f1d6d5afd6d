track:
  lines:
    - name: main
      irregularities: {seed: 3, vertcal: {model: fryba_vertical}}
scenario: {duration: 1}
