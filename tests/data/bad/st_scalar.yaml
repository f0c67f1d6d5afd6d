track:
  structure: biggs
scenario: {duration: 1}
