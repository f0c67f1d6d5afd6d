scenario: {duration: 1}
solver: {coupling_tol: -1e-8}
