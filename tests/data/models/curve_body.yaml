# A body on lateral and vertical spring-dampers to the track, run at constant
# speed through a circular left curve of radius R with superelevation phi
# (tests/vehicle/test_track_frame.c). The alignment is one curve element, the
# superelevation a step at its start, so the vehicle starts in the steady
# curve; the springs take up the steady uncompensated lateral force
# m (v^2/R cos(phi) - g sin(phi)). Values chosen for high entropy.
parameters:
  m: 2385.7          # kg
  R: 2385.0          # m
  phi: 0.0873        # rad (5.0 deg)
  v: 83.3            # m/s
  ky: 3.71e6         # N/m
  kz: 5.13e6         # N/m
  cy: 2*0.4*sqrt(ky*m)
  cz: 2*0.4*sqrt(kz*m)

bodies:
  - name: body
    mass: m
    inertia: [1210, 2340, 2560]
    dof: [y, z]

connections:
  - {name: susp, body1: track, body2: body, point: [0, 0, 0],
     stiffness: [0, ky, kz], damping: [0, cy, cz], preload: [0, 0, m*g]}

track:
  geometry:
    start: {chainage: 0, heading: 0.3}
    horizontal:
      - {type: curve, length: 3000, radius: R, direction: left}
    superelevation:
      - {start: 0, length: 0, from: phi, to: phi}

scenario:
  duration: 2.0
  rate: 200
  speed: v
  x0: 400

solver:
  rtol: 1e-10
  atol: 1e-13
