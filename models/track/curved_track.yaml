# A curved track: straight - clothoid - left curve R = 4000 m - clothoid - straight,
# superelevation ramped on the clothoids, and a crest/sag vertical profile.
# Chainage s is the arc length of the horizontal projection; heading from x, counterclockwise.
geometry:
  start: {chainage: 0, x: 0, y: 0, z: 0, heading: 0, grade: 0}
  horizontal:
    - {type: straight, length: 500}
    - {type: clothoid, length: 250, radius_end: 4000, direction: left}  # curvature 0 -> 1/4000
    - {type: curve, length: 800, radius: 4000, direction: left, start: 750}
    - {type: clothoid, length: 250}                                     # back to a straight
    - {type: straight, length: 500}
  vertical:
    - {type: gradient, length: 600, grade: 0}
    - {type: vertical_curve, length: 400, grade_end: 0.02}   # sag, vertical radius 20000 m
    - {type: gradient, length: 500, grade: 0.02}
    - {type: vertical_curve, length: 400, grade_end: 0}      # crest
  superelevation:     # rad; held constant between ramps
    - {start: 500, length: 250, from: 0, to: 0.12}
    - {start: 1550, length: 250, from: 0.12, to: 0}
