-- expect: memory limit of 64 MB exceeded (raise it with --max-memory)
-- args: --max-memory 64
-- 10^7 nodes, each a table of its own: the memory cap stops the script
-- long before it returns.
return function(seed, rng)
  local nodes = {}
  for i = 1, 1e7 do
    nodes[i] = { name = "n" .. i, origin = { i, 0, 0 }, u = { 1, 0, 0 }, v = { 0, 1, 0 }, size = { 1, 1 } }
  end
  return { nodes = nodes }
end
