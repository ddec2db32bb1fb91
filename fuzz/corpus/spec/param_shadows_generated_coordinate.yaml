# expect: 5:3 shadows the joint coordinate 'base_theta' of body 'a'
# element: parameter 'base_theta'
model: m
parameters:
  base_theta: 1
bodies:
  - name: a
    parent: ground
    joint: {name: base, type: planar_floating}
