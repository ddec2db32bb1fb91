# planar 3-link pendulum chain for bench/compare (written by bench/compare/make_chains.py)
model: chain_3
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
    points: {tip: [l3, 0]}
