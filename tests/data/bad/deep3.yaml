include: [deep4.yaml]
