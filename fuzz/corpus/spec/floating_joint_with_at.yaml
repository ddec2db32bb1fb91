# expect: 8:52 'at' does not apply to a planar_floating joint
# element: body 'a'
# hint: reference_q
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: base, type: planar_floating, at: [0, 1]}
