# café: a Latin-1 byte in a comment (line 1, column 6)
bodies: [{name: b, mass: 1, dof: none}]
scenario: {duration: 1}
