# Four separate levels as UM takes them (seed 004 sect. 29.5.2, Fig. 29.31): each level
# its own spectrum (or `{file: measured.csv}`); coherent: right levels copy the left ones.
rails:
  combine: levels
  coherent: true
  dx: 0.1
  length: 1000
  lev_left: {model: maglev_a_omega2, parameters: {A: 1.5e-7}}
  gui_left: {model: maglev_a_omega2, parameters: {A: 0.8e-7}, lambda_min: 2}
