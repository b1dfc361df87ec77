-- expect: math.randomseed is disabled
math.randomseed(42)
return {}
