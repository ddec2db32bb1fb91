# expect: 8:14 negative inertia
# element: body 'a'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
    inertia: -0.1
