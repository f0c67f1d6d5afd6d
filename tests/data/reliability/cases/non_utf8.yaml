# a byte 0xFF (not UTF-8) in a value, line 5 column 8
bodies:
  - name: b
    mass: 1
    x: ÿ
scenario: {duration: 1}
