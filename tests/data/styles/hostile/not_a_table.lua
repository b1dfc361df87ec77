-- expect: a style must return a table
return 42
