# expect: 5:5 a body must be a mapping
# element: body #1
model: m
bodies:
  - tibia
