# expect: 9:5 missing 'stiffness'
# element: spring 's'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
springs:
  - {name: s, from: {body: ground}, to: {body: a}}
