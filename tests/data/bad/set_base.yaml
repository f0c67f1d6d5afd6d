# valid model, loaded with bad --set arguments by test_spec_bad.c
parameters:
  m_car: 1000
  k: m_car*10
scenario: {duration: 1}
bodies:
  - {name: car, mass: m_car, dof: [z]}
