# expect: 15:12 'actuators' must be a sequence
# element: 
# hint: known: q1, q2
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
  - name: b
    parent: a
    joint: {name: q2, at: [0.1, 0]}
  - name: c
    parent: b
    joint: {type: fixed}
actuators: q1
