# expect: 6:6 is nested too deeply (70 levels of brackets, at most 64)
# element: parameter 'a'
# hint: define parts of it as parameters
model: m
parameters:
  a: ((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((1))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))
bodies:
  - name: a
    parent: ground
    joint: {name: q1}
