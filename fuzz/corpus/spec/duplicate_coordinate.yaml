# expect: 10:19 duplicate coordinate name 'base_x' (also a coordinate of body 'a')
# element: body 'b'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: base, type: planar_floating}
  - name: b
    parent: a
    joint: {name: base_x}
