-- expect: step limit of 20000000 exceeded
-- args: --max-steps 20000000
-- A new table and a new string per turn: every new object is charged.
while true do local _ = tostring({}) end
