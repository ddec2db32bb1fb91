# expect: 8:43 'axis' does not apply to a free joint
# element: body 'a'
model: m
planar: false
bodies:
  - name: a
    parent: ground
    joint: {name: base, type: free, axis: [0, 0, 1]}
