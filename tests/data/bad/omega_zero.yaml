scenario: {duration: 1}
solver: {relaxation: fixed, omega: 0}
