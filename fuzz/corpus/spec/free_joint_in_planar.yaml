# expect: 8:31 joint type 'free' is only for spatial models
# element: body 'a'
# hint: planar_floating
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: base, type: free}
