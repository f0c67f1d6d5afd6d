# reliability trial (../../../shared/reports/reliability-trial.md) case dt_tiny: rk4 at dt 1e-12 for 0.01 s (1e10 steps)
bodies: [{name: b, mass: 1, dof: [z]}]
magnets: [{name: s, model: spring_damper, body: b, point: [0,0,0], axis: z, S0: 0.01, F0: 9.81, kp: 1e4, cp: 10}]
scenario: {duration: 0.01}
solver: {method: rk4, dt: 1e-12}
