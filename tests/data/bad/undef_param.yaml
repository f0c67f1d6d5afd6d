parameters:
  m: 4
  k: kz*2
scenario: {duration: 1}
