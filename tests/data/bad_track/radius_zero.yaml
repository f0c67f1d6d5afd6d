geometry:
  horizontal:
    - {type: straight, length: 100}
    - {type: curve, length: 200, radius: 0, direction: left}
