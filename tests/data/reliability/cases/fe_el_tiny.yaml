# reliability trial (../../../shared/reports/reliability-trial.md) case fe_el_tiny: FE element_length 1e-300 (float->int overflow)
track:
  structure:
    type: fe_girder
    spans: [85, 85, 85]
    element_length: 1e-300
    section: {A: 1, Iy: 1, Iz: 1, J: 1, E: 1, G: 1, rho: 1}
    supports: [{x: 0, type: pinned}, {x: 255, type: roller}]
bodies: [{name: b, mass: 1, dof: none}]
scenario: {duration: 1}
