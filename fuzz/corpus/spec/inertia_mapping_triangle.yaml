# expect: 10:14 violates the triangle inequality
# element: body 'a'
model: m
planar: false
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
    mass: 1
    inertia: {ixx: 1, iyy: 1, izz: 3}
