include: [deep3.yaml]
