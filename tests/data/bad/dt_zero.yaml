parameters: {h: 0}
scenario: {duration: 1}
solver:
  coupling: partitioned
  dt: h
