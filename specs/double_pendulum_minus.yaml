# Section 5 of Chevallereau & Abourachid 2021: an inverted double pendulum (ankle and knee)
# carrying a point mass at the hip, held by one elastic bi-articular ligament from the sole to
# the thigh. The ligament passes the ankle pulley on the left, opposite side to the knee, crossing between the joints (s_c = -1),
# and the knee pulley on the right. The sole (tarsometatarsus) is fixed: the paper's eq 59
# keeps a finger row with zero moment arm, which would leave that joint unbalanced, so the
# model is the 2-joint pendulum the text describes (docs/paper-errata.md). m g = 1 N.
model: double_pendulum_minus
planar: true
gravity: [0, -g]
reference_q: [-0.3, 0.6]

parameters:
  l_p: {value: 0.0329, unit: m, doc: "height of the ankle above the ground"}
  l_j: {value: 0.0511, unit: m, doc: "shank (tibiotarsus) length"}
  l_c: {value: 0.04, unit: m, doc: "thigh (femur) length"}
  r_c: {value: 0.0047, unit: m, symbolic: true, doc: "ankle pulley radius"}
  r_g: {value: 0.0074, unit: m, symbolic: true, doc: "knee pulley radius"}
  K: {value: 20000, unit: N/m, symbolic: true, doc: "ligament stiffness"}
  l_v: {value: 0.09, unit: m, symbolic: true, doc: "ligament rest length"}
  g: {value: 9.81, unit: m/s^2}
  m: {value: 1/g, unit: kg, doc: "so that m g = 1 N"}

ground:
  points:
    sole_anchor: [0.003, l_p - 0.012]

bodies:
  - name: shank
    parent: ground
    joint: {name: q_ankle, type: revolute, at: [0, l_p]}
  - name: thigh
    parent: shank
    joint: {name: q_knee, type: revolute, at: [0, l_j]}
    mass: m
    com: [0, l_c]
    points: {thigh_insert: [-0.003, 0.015]}

pulleys:
  - {name: ankle_pulley, body: ground, center: [0, l_p], radius: r_c}
  - {name: knee_pulley, body: shank, center: [0, l_j], radius: r_g}

cables:
  - name: ligament
    path:
      - {point: sole_anchor}
      - {pulley: ankle_pulley, side: left, wrap: always}
      - {pulley: knee_pulley, side: right, wrap: always}
      - {point: thigh_insert}
    model: {elastic: {stiffness: K, rest_length: l_v, tension_only: true}}
