# planar 12-link pendulum chain for bench/compare (written by bench/compare/make_chains.py)
model: chain_12
planar: true
gravity: [0, -9.81]

parameters:
  m1: {value: 1.1, symbolic: true, unit: kg}
  l1: {value: 0.32, symbolic: true, unit: m}
  c1: {value: 0.144, symbolic: true, unit: m}
  I1: {value: 0.011, symbolic: true, unit: kg*m^2}
  m2: {value: 1.2, symbolic: true, unit: kg}
  l2: {value: 0.34, symbolic: true, unit: m}
  c2: {value: 0.153, symbolic: true, unit: m}
  I2: {value: 0.012, symbolic: true, unit: kg*m^2}
  m3: {value: 1.3, symbolic: true, unit: kg}
  l3: {value: 0.36, symbolic: true, unit: m}
  c3: {value: 0.162, symbolic: true, unit: m}
  I3: {value: 0.013, symbolic: true, unit: kg*m^2}
  m4: {value: 1.4, symbolic: true, unit: kg}
  l4: {value: 0.38, symbolic: true, unit: m}
  c4: {value: 0.171, symbolic: true, unit: m}
  I4: {value: 0.014, symbolic: true, unit: kg*m^2}
  m5: {value: 1.5, symbolic: true, unit: kg}
  l5: {value: 0.4, symbolic: true, unit: m}
  c5: {value: 0.18, symbolic: true, unit: m}
  I5: {value: 0.015, symbolic: true, unit: kg*m^2}
  m6: {value: 1.6, symbolic: true, unit: kg}
  l6: {value: 0.42, symbolic: true, unit: m}
  c6: {value: 0.189, symbolic: true, unit: m}
  I6: {value: 0.016, symbolic: true, unit: kg*m^2}
  m7: {value: 1.7, symbolic: true, unit: kg}
  l7: {value: 0.44, symbolic: true, unit: m}
  c7: {value: 0.198, symbolic: true, unit: m}
  I7: {value: 0.017, symbolic: true, unit: kg*m^2}
  m8: {value: 1.8, symbolic: true, unit: kg}
  l8: {value: 0.46, symbolic: true, unit: m}
  c8: {value: 0.207, symbolic: true, unit: m}
  I8: {value: 0.018, symbolic: true, unit: kg*m^2}
  m9: {value: 1.9, symbolic: true, unit: kg}
  l9: {value: 0.48, symbolic: true, unit: m}
  c9: {value: 0.216, symbolic: true, unit: m}
  I9: {value: 0.019, symbolic: true, unit: kg*m^2}
  m10: {value: 2, symbolic: true, unit: kg}
  l10: {value: 0.5, symbolic: true, unit: m}
  c10: {value: 0.225, symbolic: true, unit: m}
  I10: {value: 0.02, symbolic: true, unit: kg*m^2}
  m11: {value: 2.1, symbolic: true, unit: kg}
  l11: {value: 0.52, symbolic: true, unit: m}
  c11: {value: 0.234, symbolic: true, unit: m}
  I11: {value: 0.021, symbolic: true, unit: kg*m^2}
  m12: {value: 2.2, symbolic: true, unit: kg}
  l12: {value: 0.54, symbolic: true, unit: m}
  c12: {value: 0.243, symbolic: true, unit: m}
  I12: {value: 0.022, symbolic: true, unit: kg*m^2}

bodies:
  - name: link1
    parent: ground
    joint: {name: q1, at: [0, 0]}
    mass: m1
    com: [c1, 0]
    inertia: I1
  - name: link2
    parent: link1
    joint: {name: q2, at: [l1, 0]}
    mass: m2
    com: [c2, 0]
    inertia: I2
  - name: link3
    parent: link2
    joint: {name: q3, at: [l2, 0]}
    mass: m3
    com: [c3, 0]
    inertia: I3
  - name: link4
    parent: link3
    joint: {name: q4, at: [l3, 0]}
    mass: m4
    com: [c4, 0]
    inertia: I4
  - name: link5
    parent: link4
    joint: {name: q5, at: [l4, 0]}
    mass: m5
    com: [c5, 0]
    inertia: I5
  - name: link6
    parent: link5
    joint: {name: q6, at: [l5, 0]}
    mass: m6
    com: [c6, 0]
    inertia: I6
  - name: link7
    parent: link6
    joint: {name: q7, at: [l6, 0]}
    mass: m7
    com: [c7, 0]
    inertia: I7
  - name: link8
    parent: link7
    joint: {name: q8, at: [l7, 0]}
    mass: m8
    com: [c8, 0]
    inertia: I8
  - name: link9
    parent: link8
    joint: {name: q9, at: [l8, 0]}
    mass: m9
    com: [c9, 0]
    inertia: I9
  - name: link10
    parent: link9
    joint: {name: q10, at: [l9, 0]}
    mass: m10
    com: [c10, 0]
    inertia: I10
  - name: link11
    parent: link10
    joint: {name: q11, at: [l10, 0]}
    mass: m11
    com: [c11, 0]
    inertia: I11
  - name: link12
    parent: link11
    joint: {name: q12, at: [l11, 0]}
    mass: m12
    com: [c12, 0]
    inertia: I12
    points: {tip: [l12, 0]}
