# expect: 4:9 'bodies' must be a sequence
# element: 
model: m
bodies: {name: a}
