# expect: 15:13 actuator 'c_fixed' is not a coordinate
# element: 
# hint: 'c_fixed' is a fixed joint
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
actuators: [c_fixed]
