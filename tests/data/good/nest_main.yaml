# nested includes, floor() in names, disabled magnets, cant, axis names
parameters: {a: 2, gap0: 0.012}
scenario: {duration: 1}
include:
  - file: inc/half.yaml
    prefix: "L."
    offset: [1, 2, 3]
    parameters: {w: a*3}
  - inc/quarter.yaml
bodies:
  - name: "p{q}"
    repeat: {count: 4, index: q}
    mass: q*1.5
    dof: none
    position: [q, 0, 0]
magnets:
  - name: "s{q}"
    repeat: {count: 4, index: q}
    model: spring_damper
    body: "p{floor((q+1)/2)}"
    points: [[0, 0, 0], [1, 0, 0]]
    axis: -z
    cant: 30
    S0: gap0
    kp: 1e6
    enabled: "q - 2"
    accel: sensor
    sensor: {frequency: 250}
