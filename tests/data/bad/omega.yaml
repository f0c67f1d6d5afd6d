scenario: {duration: 1}
solver:
  relaxation: fixed
  omega: 1.5
