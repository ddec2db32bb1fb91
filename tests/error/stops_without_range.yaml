# expect: 8:30 'stops' needs a range: joint 'q1' has none
# element: body 'a'
# hint: give the joint range: [lo, hi]
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1, stops: plastic}
