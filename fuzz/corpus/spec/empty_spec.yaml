# expect: 1:1 the spec is empty
# element: 
# nothing here
