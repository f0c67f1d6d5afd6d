include: [deep8.yaml]
