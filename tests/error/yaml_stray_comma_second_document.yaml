# expect: 7:1 YAML syntax error: unexpected ','
# element: 
model: m
bodies: [{name: a, parent: ground, joint: {name: q1}}]
# a stray comma after the end of the mapping: yaml-cpp 0.7's LoadAll looped forever on it
---
, x
