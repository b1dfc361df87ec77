-- expect: step limit of 20000000 exceeded
-- args: --max-steps 20000000
-- Each failed protected call builds an error message: charged per call and
-- per object made.
while true do pcall(nil) end
