# expect: 11:10 unknown key 'atach' in a path element
# element: cable 'c'
model: m
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
cables:
  - name: c
    path:
      - {atach: ground}
      - {attach: a}
