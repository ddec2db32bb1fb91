# expect: 9:31 joint type 'planar_floating' is only for planar models
# element: body 'a'
# hint: type: free
model: m
planar: false
bodies:
  - name: a
    parent: ground
    joint: {name: base, type: planar_floating}
