# reliability trial (../../../shared/reports/reliability-trial.md) case geom_clothoid_huge: clothoid length 1e12 m
bodies: [{name: b, mass: 1, dof: none}]
track:
  geometry:
    start: {chainage: 0, x: 0, y: 0, z: 0, heading: 0, grade: 0}
    horizontal:
      - {type: clothoid, length: 1e12, radius_end: 4000, direction: left}
scenario: {duration: 1, speed: {v: 10}}
