geometry:
  horizontal:
    - {type: straight, length: 100}
    - {type: curve, length: 200, radius: 1500, direction: right, start: 80}
