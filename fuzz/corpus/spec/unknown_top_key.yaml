# expect: 5:1 unknown key 'bodys'
# element: 
# hint: did you mean 'bodies'?
model: m
bodys:
  - name: a
