# TR08 levitation magnets, COARSE, under the PID baseline (ctrl_pid.c: PID +
# acceleration per half magnet, gains by pole placement at omega), otherwise
# identical to magnets_coarse.yaml (MPC). One
# force per half magnet (2 per standard magnet, 3 per bow magnet: 48), model
# tr08_coarse (reduced circuit, include/maglev/tr08_magnet.h), each point at
# its group's face-area centre (mg_tr08_group_x; tests/tr08/test_tr08_model.c
# checks these positions), which is also where the half magnet's gap
# measurement unit (GMU) measures. Included by the models in this folder;
# the bodies are vehicle.yaml's.
parameters:
  m_unit: 3.096          # m, standard magnet length
  tau: 0.258             # m, pole pitch
  w_pole: 0.120          # m, pole-face width (tr08_params.c)
  c: 0.25*w_pole         # m, end half-pole: centre of its inner half (end_width 0.5)
  d_bow: 0.258           # m, bow magnet centre outboard of the standard position
  S0: 0.010              # m, nominal gap
  F_pole: 6658           # N, nominal force per equivalent full pole, both sides
  # group centres (face-area weighted), standard magnet and bow magnet (groups 5 + 5 + 4)
  xs: (15.25*tau - 0.5*c)/5.5
  xb0: (19.25*tau - 0.5*c)/4.5
  xb1: 0.5*tau
  xb2: (16.75*tau - 0.5*c)/3.5
  # controller (docs/tr08-validation.md §3)
  omega: 40              # rad/s, fourfold closed-loop pole of the placement
  u_max: 440             # V
  u_min: -440            # V
  T_eddy: 0.020          # s

magnets:
  # standard magnets 1..21
  - name: "mg{k}"
    repeat: {count: 21, index: k, from: 1}
    model: tr08_coarse
    body: "mg{k}"
    points: [[-xs, 0, 0], [xs, 0, 0]]
    point_names: ["mg{k}.1", "mg{k}.2"]
    axis: z
    S0: S0
    F0: F_pole
    T_eddy: T_eddy
    # B-H curve of the magnet iron, also the stator's (docs/tr08-parameters.md
    # §5, A: a 1010-type low-carbon steel), rows [H (A/m), B (T)]
    bh: [[0, 0], [100, 0.30], [200, 0.65], [300, 0.90], [400, 1.05], [500, 1.15],
         [700, 1.27], [1000, 1.37], [1500, 1.46], [2000, 1.52], [3000, 1.59], [5000, 1.67],
         [8000, 1.74], [12000, 1.80], [20000, 1.88], [40000, 1.98], [80000, 2.08], [160000, 2.20]]
    controller: {type: pid, omega: omega, u_max: u_max, u_min: u_min}
  # bow magnets: the 4-pole group outboard (rear magnet mirrored)
  - name: mg0
    model: tr08_coarse
    body: mg0
    points:
      - [xb0, 0, 0]
      - [-xb1, 0, 0]
      - [-xb2, 0, 0]
    axis: z
    S0: S0
    F0: F_pole
    T_eddy: T_eddy
    # B-H curve of the magnet iron, also the stator's (docs/tr08-parameters.md
    # §5, A: a 1010-type low-carbon steel), rows [H (A/m), B (T)]
    bh: [[0, 0], [100, 0.30], [200, 0.65], [300, 0.90], [400, 1.05], [500, 1.15],
         [700, 1.27], [1000, 1.37], [1500, 1.46], [2000, 1.52], [3000, 1.59], [5000, 1.67],
         [8000, 1.74], [12000, 1.80], [20000, 1.88], [40000, 1.98], [80000, 2.08], [160000, 2.20]]
    controller: {type: pid, omega: omega, u_max: u_max, u_min: u_min, no_integral: 2}
  - name: mg22
    model: tr08_coarse
    body: mg22
    points:
      - [-xb0, 0, 0]
      - [xb1, 0, 0]
      - [xb2, 0, 0]
    axis: z
    S0: S0
    F0: F_pole
    T_eddy: T_eddy
    # B-H curve of the magnet iron, also the stator's (docs/tr08-parameters.md
    # §5, A: a 1010-type low-carbon steel), rows [H (A/m), B (T)]
    bh: [[0, 0], [100, 0.30], [200, 0.65], [300, 0.90], [400, 1.05], [500, 1.15],
         [700, 1.27], [1000, 1.37], [1500, 1.46], [2000, 1.52], [3000, 1.59], [5000, 1.67],
         [8000, 1.74], [12000, 1.80], [20000, 1.88], [40000, 1.98], [80000, 2.08], [160000, 2.20]]
    controller: {type: pid, omega: omega, u_max: u_max, u_min: u_min, no_integral: 2}
