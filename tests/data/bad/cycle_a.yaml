scenario: {duration: 1}
include:
  - file: cycle_b.yaml
