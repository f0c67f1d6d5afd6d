scenario: {duration: 1}
solver:
  on_noconverge: ignore
