track:
  lines:
    - {name: main, irregularities: [fryba_vertical]}
scenario: {duration: 1}
