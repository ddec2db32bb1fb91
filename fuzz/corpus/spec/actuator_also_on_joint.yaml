# expect: 9:13 coordinate 'q1' is already actuated by its joint's 'actuated' (line 8)
# element: 
# hint: declare each actuator once
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1, actuated: true}
actuators: [q1]
