# flexible track: two modal spans with expressions of parameters, the
# structure placed by structure_origin, one line with irregularities,
# solver without coupling keys (defaults); an included part's own track and
# solver are ignored
parameters:
  L1: 24.768
  L2: 1.25*L1
  E_c: 3.1e10
  I_b: 2.385
  m_b: 2417.5
  x_s: -0.5*L1
track:
  structure:
    type: modal_spans
    name: viaduct
    spans: [L1, {length: L2, modes: 7, zeta: 0.0125}]
    EI: E_c*I_b
    mass: m_b
    zeta: 0.021
    modes: 12
    outputs:
      - {name: mid, s: L1/2}
      - {name: mid2, s: L1 + L2/2}
    newmark: {gamma: 0.6, beta: 0.31}
  structure_origin: x_s
  lines:
    - name: main
      irregularities:
        seed: 20261213
        x0: x_s - 10
        length: L1 + L2 + 20
        dx: 0.05
        half_gauge: 1.05
        vertical: {model: fryba_vertical, lambda_min: 0.5, lambda_max: 80}
        alignment: {model: fryba_alignment}
scenario: {duration: 0.5, speed: {v_kmh: 250}, x0: x_s}
solver: {rtol: 1e-7}
include:
  - {file: inc/span_part.yaml, prefix: "p."}
bodies:
  - {name: car, mass: 3.2e4, inertia: [4e4, 9e5, 9e5], dof: [z, pitch]}
magnets:
  - name: "s{k}"
    repeat: {count: 2, index: k}
    model: spring_damper
    body: car
    point: [(2*k - 3)*5.5, 0, -0.6]
    S0: 0.01
    F0: 3.2e4*g/2
    kp: 3.7e6
    cp: 2.9e4
