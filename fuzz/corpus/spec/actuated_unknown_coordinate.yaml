# expect: 8:62 joint 'base' has no coordinate 'phi'
# element: body 'a'
# hint: x, y, theta, base_x, base_y, base_theta
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: base, type: planar_floating, actuated: [x, phi]}
