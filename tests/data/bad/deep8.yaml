include: [deep9.yaml]
