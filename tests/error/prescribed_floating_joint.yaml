# expect: 7:60 'prescribed' does not apply to a planar_floating joint
# element: body 'a'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: base, type: planar_floating, prescribed: t}
    mass: 1
