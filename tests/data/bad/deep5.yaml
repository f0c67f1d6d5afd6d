include: [deep6.yaml]
