# expect: 14:21 coordinate 'q2' is listed twice in 'actuators'
# element: 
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
actuators: [q2, q1, q2]
