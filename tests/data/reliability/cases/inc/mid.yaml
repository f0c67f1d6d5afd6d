include:
  - {file: leaf.yaml, prefix: "m{j}.", repeat: {count: 1000, index: j}}
