# expect: 3:1 missing 'bodies'
# element: 
model: m
parameters: {a: 1}
