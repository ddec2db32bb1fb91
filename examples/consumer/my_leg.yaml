# The spec of the outside project in examples/consumer/: a planar two-segment leg (hip and
# knee), a point mass on each segment and one elastic cable from the pelvis over a knee pulley
# to the shank. Small on purpose: the test that builds this project compiles it every run.
model: my_leg
planar: true
gravity: [0, -g]
reference_q: [0.3, -0.6]

parameters:
  l_t: {value: 0.2, unit: m, doc: "thigh length"}
  l_s: {value: 0.22, unit: m, doc: "shank length"}
  m_t: {value: 1.5, unit: kg, doc: "thigh mass"}
  m_s: {value: 0.8, unit: kg, doc: "shank mass"}
  r_k: {value: 0.02, unit: m, symbolic: true, doc: "knee pulley radius"}
  K: {value: 3000, unit: N/m, symbolic: true, doc: "cable stiffness"}
  l_0: {value: 0.2, unit: m, symbolic: true, doc: "cable rest length"}
  g: {value: 9.81, unit: m/s^2}

ground:
  points:
    pelvis_anchor: [0.03, 0.02]

bodies:
  - name: thigh
    parent: ground
    joint: {name: q_hip, type: revolute, at: [0, 0]}
    mass: m_t
    com: [0, -l_t/2]
  - name: shank
    parent: thigh
    joint: {name: q_knee, type: revolute, at: [0, -l_t]}
    mass: m_s
    com: [0, -l_s/2]
    points: {shank_insert: [0.0, -0.05]}

pulleys:
  - {name: knee_pulley, body: thigh, center: [0, -l_t], radius: r_k}

cables:
  - name: extensor
    path:
      - {point: pelvis_anchor}
      - {pulley: knee_pulley, side: right, wrap: always}
      - {point: shank_insert}
    model: {elastic: {stiffness: K, rest_length: l_0, tension_only: true}}
