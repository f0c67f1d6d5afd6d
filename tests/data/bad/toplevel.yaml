scenario: {duration: 1}
bodys:
  - {name: frame, mass: 1}
