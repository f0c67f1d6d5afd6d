# reliability trial (../../../shared/reports/reliability-trial.md) case floor_many: 40 floor() calls in a row (a valid expression)
bodies: [{name: b, mass: "floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)+floor(60)", dof: none}]
scenario: {duration: 1}
