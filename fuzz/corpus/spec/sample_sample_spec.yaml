# a quail-like leg
model: quail_leg
planar: true
gravity: [0, -g]
reference_q: [0.1, -0.2, pi/4, 0]
support: [-0.02, l_toe]
parameters:
  g: 9.81
  l_p: 0.0329
  l_j: {value: 0.0511, unit: m, doc: "tibiotarsus length"}
  r_c: 0.0047
  r_a: 0.75*r_c
  m: {value: 1/g, unit: kg, doc: "mass so that m g = 1 N"}
  K: {value: 20000, symbolic: true, unit: N/m}
  l_v: {value: 0.1, symbolic: true}
  K2: 2*K
  l_toe: 0.03
ground:
  points: {heel: [-0.02, 0]}
bodies:
  - name: tibia
    parent: tarsus
    joint: {name: q2, at: [0, l_p], axis: -z}
    points: {knee: [0, l_j]}
  - name: tarsus
    parent: ground
    joint: {name: q1, type: revolute, at: [0, 0.002], offset: pi/2}
    mass: 0
  - name: trunk
    parent: femur
    joint: {name: q4, at: [0, 0.04]}
    mass: m
    com: [0.01, 0.02]
    inertia: 1e-5
  - name: femur
    parent: tibia
    joint: {name: q3, at: [0, l_j]}
  - name: sensor
    parent: trunk
    joint: {type: fixed, at: [0.01, 0]}
pulleys:
  - {name: ankle_pulley, body: tarsus, center: [0, l_p], radius: r_c}
  - {name: knee_pulley, body: tibia, center: [0, l_j], radius: r_a}
cables:
  - name: long
    path:
      - {attach: tarsus, at: [0.004, 0]}
      - {pulley: ankle_pulley, side: right}
      - {pulley: knee_pulley, side: left}
      - {attach: trunk, at: [-0.01, -l_p]}
    model: {elastic: {stiffness: K, rest_length: l_v, tension_only: false}}
  - name: short
    path: [{point: heel}, {point: knee}]
springs:
  - {name: s1, from: {point: heel}, to: {body: tibia, at: [0, 0.01]},
     stiffness: K2, rest_length: 0.02}
