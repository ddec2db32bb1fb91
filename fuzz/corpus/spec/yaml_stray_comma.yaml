# expect: 4:4 YAML syntax error: unexpected ','
# element: 
# hint: commas
   , bodies: [{name: a, parent: ground, joint: {name: q1}}]
model: m
