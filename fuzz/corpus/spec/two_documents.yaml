# expect: 6:1 more than one YAML document
# element: 
model: m
bodies: [{name: a, parent: ground, joint: {name: q1}}]
---
model: n
