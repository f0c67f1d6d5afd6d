scenario: {duration: 1}
solver:
  coupling: monolitic
