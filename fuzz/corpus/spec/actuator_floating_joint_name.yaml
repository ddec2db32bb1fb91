# expect: 9:13 actuator 'base' is not a coordinate
# element: 
# hint: base_x, base_y, base_theta
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: base, type: planar_floating}
actuators: [base]
