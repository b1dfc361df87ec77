-- expect: attempt to call a nil value (field 'execute')
os.execute("touch /tmp/nurnie-pwned")
return {}
