scenario: {duration: 1}
solver: {coupling: partitioned, vehicle_integrator: euler}
