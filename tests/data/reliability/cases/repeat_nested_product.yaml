# nested repeat levels each within the limit of 10^5 instances (10^3 x 10^3):
# their product, 10^6 bodies, exceeds the total budget MG_LIMIT_INSTANCES
bodies:
  - {name: "b{i}_{j}", repeat: [{count: 1000, index: i}, {count: 1000, index: j}], mass: 1, dof: none}
scenario: {duration: 1}
