track:
  lines:
    - name: main
      irregularities: {vertical: {model: fryba_verticl}}
scenario: {duration: 1}
