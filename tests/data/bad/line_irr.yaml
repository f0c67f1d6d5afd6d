track:
  lines:
    - name: main
      irregularities:
        seed: 3
        vertical:
          model: fryba_vertical
          lamda_min: 2
scenario: {duration: 1}
