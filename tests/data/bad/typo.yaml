# unknown key with a suggestion
scenario: {duration: 1}
bodies:
  - name: frame
    mass: 10
    masss: 12
