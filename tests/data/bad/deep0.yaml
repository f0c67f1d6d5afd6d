scenario: {duration: 1}
include: [deep1.yaml]
