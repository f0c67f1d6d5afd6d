scenario: {duration: 1}
vehicles:
  - {name: train, direction: 2}
