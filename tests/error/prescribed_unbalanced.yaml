# expect: 8:35 as many unactuated coordinates (equations: q1, q2) as free coordinates (unknowns: q2)
# element: model 'm'
# hint: 'actuated: true'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1, prescribed: 0.1*t}
    mass: 1
    com: [0.1, 0]
  - name: b
    parent: a
    joint: {name: q2, at: [0.1, 0]}
    mass: 1
    com: [0.1, 0]
