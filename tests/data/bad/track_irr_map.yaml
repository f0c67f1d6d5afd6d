track:
  irregularities: fryba_vertical
scenario: {duration: 1}
