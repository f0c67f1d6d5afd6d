# A 1-d.o.f. controlled single-pole magnet (seed 004 §29.6.2, §29.6.5, §29.8.2):
# a 950 kg body with only its vertical coordinate free, hanging under the rail
# on one single-pole EMS magnet with PD + acceleration gap control. It is the
# "quarter" of models/um/bogie_6dof.yaml (950 kg carried per levitation
# magnet) and the system for which the manual's stability estimates
# (Fig. 29.48) are exact: linearised about S0 the characteristic polynomial is
#   T^2 Ti lambda^3 + T^2 (1 + ka) lambda^2 + kv T lambda + ks - 1 = 0
# (include/maglev/magnet_theory.h), stable iff Uv > Uv* = 226.656 V s/m for
# Us = 2000 V/m and Ua = 4 V s^2/m. Assumptions: g = 9.81 m/s^2 (so
# F0 = 950 g = 9.3195 kN), the magnet point at the CG, ideal acceleration
# measurement (accel: ideal; tests switch to the sensor model in code),
# U0 the nominal R I0 (= 9.65376 V) unless set. With Uis = 0 the gap integral
# state is not fed back: it adds an exact zero eigenvalue to the linearised
# system (its column of A is zero). Started 0.5 mm below the nominal position.
description: >
  1-DOF single-pole magnet, 950 kg, S0 = 10 mm, F0 = 9.3195 kN, kappa = 0.01,
  R = 1 Ohm, Us = 2000, Ua = 4, Uv a parameter (stability bound 226.656).

parameters:
  m_body: 950            # kg
  S0: 0.010              # m, nominal gap
  F0: 9319.5             # N, nominal force (950 kg * 9.81)
  kappa: 0.01            # N m^2/A^2
  R: 1.0                 # Ohm
  U0: R*S0*sqrt(F0/kappa) # V, nominal stationary voltage R I0
  Us: 2000               # V/m
  Uv: 235                # V s/m
  Uis: 0                 # V/(m s)
  Ua: 4                  # V s^2/m
  z0: -0.0005            # m, initial vertical offset (the gap opens by 0.5 mm)

bodies:
  - name: body
    mass: m_body
    inertia: [10, 10, 10]
    dof: [z]
    initial: {z: z0}

magnets:
  - name: magnet
    model: single_pole
    body: body
    point: [0, 0, 0]
    axis: z
    S0: S0
    F0: F0
    kappa: kappa
    R: R
    U0: U0
    Us: Us
    Uv: Uv
    Uis: Uis
    Ua: Ua
    mass: m_body

scenario:
  duration: 4
  rate: 500
  speed: {mode: zero}

solver:
  method: bdf
  rtol: 1e-9
  atol: 1e-12
