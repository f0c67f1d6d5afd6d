track:
  type: elastic
scenario: {duration: 1}
