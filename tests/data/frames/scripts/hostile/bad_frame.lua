-- expect: node 0 'a': v: must be perpendicular to u
-- A table the checks pass whose frame the frame reader refuses: the reader's
-- message, naming the script.
return { nodes = { { name = "a", origin = { 0, 0, 0 }, u = { 1, 0, 0 }, v = { 1, 1, 0 }, size = { 1, 1 } } } }
