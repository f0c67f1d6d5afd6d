# tests/data/sweep/heave_pitch.yaml with what a run adds before and beside
# its record: the start in the static equilibrium on the irregular rail, a
# settle_time run unrecorded before t = 0 (the irregularity reaches back to
# x0 = -60 m, beyond the 21 m of 0.25 s at 300 km/h), and a comfort point on
# the car floor over the front magnet, its indices over windows of 0.2 s (no
# settle skip: settle_time did it). tests/cli/test_sweep_single.sh: a sweep's rows
# against `maglev run` of the same points.
parameters:
  m_car: 3000           # kg
  a: 1.25               # m, magnet half-spacing
  J: m_car*a^2          # kg m^2
  v_kmh: 200
  seed: 1
  fail_at: 0            # seed whose run fails (0: none)
  Us: 4000 - 8000*(seed == fail_at)   # V/m, gap feedback of the magnets (negative: unstable)
bodies:
  - {name: car, mass: m_car, inertia: [J, J, J], dof: [z, pitch]}
magnets:
  - name: "mag{k}"
    repeat: {count: 2, index: k}
    model: single_pole
    body: car
    point: [(3 - 2*k)*a, 0, 0]
    S0: 0.010
    F0: m_car*g/2
    kappa: 0.01
    R: 1.0
    Us: Us
    Uv: 1600
    Ua: 4
comfort_points:
  - {name: floor, body: car, point: [a, 0, 0.6]}   # m, floor over the front magnet
track:
  irregularities:
    seed: seed
    x0: -60
    length: 200
    vertical: {model: fryba_vertical}
scenario:
  duration: 1.5
  rate: 500
  speed: {v_kmh: v_kmh}
  output: ["car.*", "mag*.gap"]
  start: equilibrium
  settle_time: 0.25     # s
  comfort: {window: 0.2}
