include: [deep5.yaml]
