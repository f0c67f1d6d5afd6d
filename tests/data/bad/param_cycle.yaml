parameters:
  a: 2*b
  b: c + 1
  c: a/3
scenario: {duration: 1}
