include: [deep7.yaml]
