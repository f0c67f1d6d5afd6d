scenario: {duration: 1}
solver:
  coupling_maxit: 0
