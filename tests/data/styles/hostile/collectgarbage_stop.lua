-- expect: invalid option 'stop'
collectgarbage('stop')
return {}
