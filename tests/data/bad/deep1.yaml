include: [deep2.yaml]
