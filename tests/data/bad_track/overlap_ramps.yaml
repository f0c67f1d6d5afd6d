geometry:
  horizontal:
    - {type: straight, length: 1000}
  superelevation:
    - {start: 100, length: 200, from: 0, to: 0.1}
    - {start: 250, length: 100, from: 0.1, to: 0}
