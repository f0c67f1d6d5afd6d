scenario: {duration: 1}
solver: {relaxation: aitkin}
