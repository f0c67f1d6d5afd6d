# The four UM irregularity levels of one guideway line (levitation left/right,
# guidance left/right) from Fryba's four components, seed 000 eqs. (53)-(56):
#   levitation left/right = R1 +- b_h R2   (R1 vertical, R2 cross-level angle)
#   guidance   left/right = R3 -+ R4/2     (R3 alignment, R4 gauge; eq. 54 corrected)
# `maglev irregularity rails_fryba.yaml --out r.csv` writes r_lev_left.csv, r_lev_right.csv,
# r_gui_left.csv, r_gui_right.csv. Line 1 (the second line, eqs. 55-56) takes `line: 1`.
rails:
  combine: components
  half_gauge: 1.1        # m, b_h
  line: 0
  dx: 0.1
  length: 1000
  factor: 1              # seed 004 Fig. 29.43: levels are divided by the factor
  coherent: false        # true: right rail = left rail
  vertical:   {model: fryba_vertical}
  crosslevel: {model: fryba_crosslevel, parameters: {b_h: 1.1}}
  alignment:  {model: fryba_alignment}
  gauge:      {model: fryba_gauge}
  # seed 003: pillar heights per span and stator-pack steps, drawn statistically
  discrete: {span: 24.768, pillar_sigma: 0.5e-3, stator_length: 1.032, stator_tolerance: 0.2e-3}
