scenario: {duration: 1}
include:
  - file: inc_param_sub.yaml
    parameters: {mas: 3}
