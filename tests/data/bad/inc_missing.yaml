scenario: {duration: 1}
include:
  - file: nothere.yaml
    prefix: a.
